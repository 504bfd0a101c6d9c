// couple.cpp: the derived data of a Couple (clock, footprints, duration).
#include "couple.h"

#include <algorithm>

namespace duet::viewer {

void Couple::finish(const Footplan* footplan) {
    clock = BeatClock(song.get(), plan.get());
    // One body per skeleton: the partners usually share theirs.
    leader_body = leader ? std::make_shared<const BodyMesh>(make_body_mesh(leader->skeleton)) : nullptr;
    if (!partner) partner_body = nullptr;
    else if (leader && same_body(leader->skeleton, partner->skeleton)) partner_body = leader_body;
    else partner_body = std::make_shared<const BodyMesh>(make_body_mesh(partner->skeleton));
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
