// generate.h: automatic danceplan generation (thesis 4.1, docs/formats.md "Generation").
//
// 1. The song gives the beats (their count and times) and the tempo.
// 2. When the rules have an "Ending" category with a usable combination that fits the song, one
//    is drawn first and its length kept free at the end of the song.
// 3. The first move (option `first`, else the graph's first move) starts the plan.
// 4. At each next choice a uniform draw below `combination_chance` picks a combination from the
//    category of the current part of the song (parts.h), otherwise an independent move: a random
//    <Edge> of the previous leader move to an Active move. Only choices that still fit before the
//    kept ending are drawn from; when no independent move fits, a combination is tried; when
//    nothing fits, the choosing stops.
// 5. Every leader move gets a random <Match> as its partner move; the leader step and the
//    partner step of the same beat of the two moves are paired. A move's beat without a <Step>
//    is a null step (Foot 2). IK comes from the steps, switched off where the rules say IK="Off".
// 6. The ending combination closes the plan. When another usable ending that fits brings the
//    couple back nearer to where it started (the moves before left it one place change away,
//    move_end.h: danced_end), one of those nearest is drawn instead. Moves are never cut: the
//    beats after the last move are left still, and the plan says how many (StillBeats).
// Combinations that name unknown or inactive moves are skipped (lint warns). Errors from lint
// refuse generation. The sequence of draws uses duet::Random only, so same inputs and seed give
// the same plan on every platform.
#pragma once

#include <cstdint>
#include <string>

#include "duet/danceplan.h"
#include "duet/song.h"
#include "moves.h"
#include "parts.h"
#include "rules.h"

namespace duet::danceplan {

// Most song beats a plan is generated for (about 14 hours at 200 bpm).
constexpr int kMaxSongBeats = 10'000'000;

struct GenerateOptions {
    uint64_t seed = 0;
    std::string first;                 // "" = the move graph's first move
    double combination_chance = 0.5;   // chance that a choice is a combination, 0..1
    PartFractions parts;               // see parts.h; empty = equal parts
};

// A new plan for the whole song. Throws duet::Error listing every lint error, or for a song
// without beats or bad options. Warnings (lint's and the generator's) are in plan.warnings.
DancePlan generate(const Song& song, const Rules& rules, const MoveSet& moves, const GenerateOptions& options);

// Keeps the beats of `plan` before the move holding 0-based `song_beat` (a move is never cut,
// so the cut moves back to that move's first beat) and generates the rest of the song from
// there, continuing from the last kept move.
DancePlan regenerate_from_song_beat(const DancePlan& plan, int song_beat, const Song& song, const Rules& rules, const MoveSet& moves,
                          const GenerateOptions& options);

// The song's mean tempo in beats per second, rounded to 6 decimals (the plan's BeatsPerSecond).
double beats_per_second(const Song& song);

} // namespace duet::danceplan
