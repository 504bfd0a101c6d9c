// plans.h: small danceplans and songs made in memory for the viewer's tests.
#pragma once

#include "duet/danceplan.h"
#include "duet/song.h"

#include <string>

namespace duet::viewer::plans {

// `move_beat` is 1-based, as the plan file's MoveBeat.
inline PlanStep step(const char* move, int move_beat, int foot, double x, double z, double rot = 0,
                     IKHand hand = IKHand::None) {
    PlanStep s;
    s.move = move;
    s.beat_in_move = move_beat - 1;
    s.foot = foot;
    s.x = x;
    s.z = z;
    s.rot = rot;
    s.ik.hand = hand;
    return s;
}

// The appendix's Mambo for the leader (docs/formats.md's worked example), a mirrored one for the
// partner, `repeats` times 8 beats at 3 beats per second; hands joined (Both) throughout.
inline DancePlan mambo_plan(int repeats = 1) {
    DancePlan p;
    p.beats_per_second = 3;
    p.moves = repeats;
    int beat = 1;
    for (int r = 0; r < repeats; ++r) {
        const double lx[8] = {20, -20, 0, 0, -20, 20, 0, 0}, lz[8] = {-20, 20, -20, 0, 20, -20, 20, 0};
        const int lf[8] = {0, 1, 0, 2, 1, 0, 1, 2};
        for (int i = 0; i < 8; ++i, ++beat) {
            PlanBeat b;
            b.song_beat = beat - 1;
            b.leader = step("Mambo", i + 1, lf[i], lx[i], lz[i], 0, IKHand::Both);
            // The partner mirrors: her right foot steps back when his left steps forward.
            b.partner = step("Mambo_P", i + 1, lf[i] == 2 ? 2 : 1 - lf[i], -lx[i], -lz[i], 0, IKHand::Both);
            p.beats.push_back(b);
        }
    }
    return p;
}

// Planned steps that move a foot, both dancers.
inline int moving_steps(const DancePlan& p) {
    int n = 0;
    for (const auto& b : p.beats) {
        if (b.leader && b.leader->foot != kFootNone) ++n;
        if (b.partner && b.partner->foot != kFootNone) ++n;
    }
    return n;
}

// A steady 4/4 song of `beats` beats at `bpm` (no file behind it).
inline Song steady_song(int beats, double bpm) {
    Song s;
    s.ppq = 480;
    s.tempo_map = {TempoChange{0, 0, bpm, (long long)(60e6 / bpm), 0}};
    s.meters = {Meter{}};
    for (int i = 0; i < beats; ++i) {
        Beat b;
        b.time = i * 60.0 / bpm;
        b.tick = i * 480;
        b.bar = i / 4 + 1;
        b.beat = i % 4 + 1;
        b.quarter = i;
        s.beats.push_back(b);
        if (i % 4 == 0) s.bars.push_back(Bar{b.time, b.bar, 4});
    }
    s.duration = beats * 60.0 / bpm;
    return s;
}

} // namespace duet::viewer::plans
