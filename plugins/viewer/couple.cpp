// couple.cpp: the derived data of a Couple (beat times, footprints, duration).
#include "couple.h"

#include <algorithm>
#include <cmath>

namespace duet::viewer {

void Couple::finish(const Footplan* footplan) {
    beat_times.clear();
    if (plan) {
        int last = 0;
        for (const PlanBeat& b : plan->beats) last = std::max(last, b.beat);
        for (int beat = 1; beat <= last; ++beat) {
            if (song && !song->beats.empty()) beat_times.push_back(song->time_at_beat(beat - 1));
            else beat_times.push_back(plan->beats_per_second > 0 ? (beat - 1) / plan->beats_per_second : 0.0);
        }
        // A time written in the plan wins over the grid: it is what the plan was made against.
        for (const PlanBeat& b : plan->beats)
            if (b.time && b.beat >= 1) beat_times[size_t(b.beat - 1)] = *b.time;
    }
    if (footplan) prints = footprints_from_footplan(*footplan);
    else if (plan) prints = footprints_from_plan(*plan, beat_times);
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

double Couple::beat_time(int beat) const {
    if (beat >= 1 && size_t(beat) <= beat_times.size()) return beat_times[size_t(beat - 1)];
    if (song && !song->beats.empty()) return song->time_at_beat(beat - 1);
    double bps = plan && plan->beats_per_second > 0 ? plan->beats_per_second : 2.0;
    return (beat - 1) / bps;
}

double Couple::bpm_at(double t) const {
    if (song && !song->beats.empty()) {
        // The local beat length, so a meter whose beat is not a quarter note reads right.
        double b = std::floor(song->beat_at(t));
        double len = song->time_at_beat(b + 1) - song->time_at_beat(b);
        if (len > 0) return 60.0 / len;
    }
    if (song && !song->tempo_map.empty()) {
        double bpm = song->tempo_map.front().bpm;
        for (const TempoChange& c : song->tempo_map)
            if (c.time <= t) bpm = c.bpm;
        return bpm;
    }
    if (plan && plan->beats_per_second > 0) return plan->beats_per_second * 60.0;
    return 120.0;
}

} // namespace duet::viewer
