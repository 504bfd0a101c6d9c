// Hand-made danceplans for the synthesis tests: the moves of the appendix, written out.
#pragma once

#include "duet/danceplan.h"
#include "duet/song.h"

#include <string>
#include <vector>

namespace duet::test {

// One step as the moves file resolves it: foot, X, Z (direction x size), Rot.
struct S {
    int foot;
    double x = 0, z = 0, rot = 0;
};

// The leader moves of the appendix's moves file (sizes and overrides resolved) and the
// partner's Mambo_P; eight beats each, Foot 2 = the pause.
inline std::vector<S> mambo() { return {{0, 20, -20}, {1, -20, 20}, {0, 0, -20}, {2}, {1, -20, 20}, {0, 20, -20}, {1, 0, 20}, {2}}; }
inline std::vector<S> mambo_p() { return {{1, -20, 20}, {0, 20, -20}, {1, 0, 20}, {2}, {0, 20, -20}, {1, -20, 20}, {0, 0, -20}, {2}}; }
inline std::vector<S> turn_right() {
    return {{0, 20, -20}, {1, -20, 20, -179}, {0, 0, 20, -179}, {2}, {1, -20, 20}, {0, 20, -20}, {1, 0, 20}, {2}};
}
inline std::vector<S> pasito() {
    return {{0, 20, 10}, {0, 20, -30}, {0, 20, 10}, {0, 0, -20}, {1, 20, -10}, {1, 20, 30}, {1, 20, -10}, {1, 0, 20}};
}

struct MovePair {
    std::string leader;
    std::vector<S> leader_steps;
    std::string partner;
    std::vector<S> partner_steps;
};

// A plan dancing the pairs one after another from DanceBeat `first_beat` (1-based, as the file).
inline DancePlan make_plan(const std::vector<MovePair>& moves, int first_beat = 1) {
    DancePlan plan;
    plan.beats_per_second = 2;
    int beat = first_beat;
    for (const MovePair& m : moves) {
        ++plan.moves;
        for (size_t i = 0; i < m.leader_steps.size(); ++i, ++beat) {
            PlanBeat b;
            b.song_beat = beat - 1;
            auto step = [&](const std::string& move, const S& s) {
                PlanStep p;
                p.move = move, p.beat_in_move = int(i), p.foot = s.foot, p.x = s.x, p.z = s.z, p.rot = s.rot;
                return p;
            };
            b.leader = step(m.leader, m.leader_steps[i]);
            if (i < m.partner_steps.size()) b.partner = step(m.partner, m.partner_steps[i]);
            plan.beats.push_back(b);
        }
    }
    return plan;
}

// A song with a steady beat: `beats` beats at `bpm`, the first at time `first`.
inline Song steady(double bpm, int beats, double first = 0.5) {
    Song s;
    s.tempo_map.push_back({});
    s.tempo_map[0].bpm = bpm;
    s.meters.push_back({});
    for (int i = 0; i < beats; ++i) {
        Beat b;
        b.time = first + i * 60.0 / bpm;
        b.bar = 1 + i / 4, b.beat = 1 + i % 4;
        s.beats.push_back(b);
    }
    s.duration = first + beats * 60.0 / bpm;
    return s;
}

} // namespace duet::test
