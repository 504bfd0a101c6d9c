// couple.cpp: the derived data of a Couple (clock, footprints, duration).
#include "couple.h"

#include <algorithm>

namespace duet::viewer {

void Couple::finish(const Footplan* footplan) {
    clock = BeatClock(song.get(), plan.get());
    if (footplan) prints = footprints_from_footplan(*footplan);
    else if (plan) prints = footprints_of(*plan, song.get());
    else prints = {};
}

double Couple::duration() const {
    if (song && song->duration > 0) return song->duration;
    double d = 0;
    if (leader) d = std::max(d, leader->duration());
    if (partner) d = std::max(d, partner->duration());
    if (d > 0) return d;
    if (plan && plan->beats_per_second > 0) return plan->song_beats() / plan->beats_per_second;
    return 0;
}

} // namespace duet::viewer
