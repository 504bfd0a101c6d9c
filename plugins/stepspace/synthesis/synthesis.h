// synthesis.h: StepSpace synthesis — a dancer's footplan becomes a motion made of example steps.
//
// For each planned step, in order:
//  1. Choose: the k example steps of the same foot nearest in normalized parameters (f0 and f1
//     relative to the support, the three timings; StepDatabase's spreads), then the one with the
//     smallest distance + `continuity` x the pose mismatch (sum over joints of squared angles,
//     radians) between the previous choice's stance after touch-down and this one's stance
//     before lift-off + `repetition` x the times that example was already used. Among choices
//     within `variety` (relative) of the best, the seed picks.
//  2. Align: the 2-D rigid fit of the example's support footprint (and, weighted by
//     `fit_weight`, its f0 and f1) onto the planned ones (step_warp.h).
//  3. Warp time: start, lift-off, touch-down (where the example's foot came to rest) and end map
//     onto the plan's by a monotone cubic, so the touch-down is exactly on the beat and the
//     playback rate never jumps (step_warp.h).
//  4. Blend: consecutive steps overlap in double support; in its middle the next step takes
//     over, inertialized: the offset between what was played and the new step (root position,
//     every joint's rotation) and its velocity decay to zero over `blend_time` (a quintic), so
//     position and velocity are continuous and no crossfade squeezes a lurch into the overlap.
//  5. Warp space and re-plant: the feet are put on the footprints and the legs solved with
//     two-bone IK after blending (leg_plant.h).
// The output uses the skeleton of the clip of the first step's nearest example; other clips are
// mapped onto it by joint name. Same inputs and seed give the same motion, bit for bit.
#pragma once

#include "leg_plant.h"
#include "step_database.h"

#include "duet/footplan.h"
#include "duet/motion.h"

#include <cstdint>
#include <string>
#include <vector>

namespace duet::stepspace {

struct SynthesisOptions {
    double fps = 60;
    uint64_t seed = 0;
    // Whose clips to use when the database has both kinds: "leader" (paths naming "leader") or
    // "partner" (paths naming "follower" or "partner"); "" = the footplan's dancer. A database
    // with only one kind (the built-in set) uses all its clips for both dancers.
    std::string role;
    int candidates = 8;          // k nearest examples considered
    double continuity = 0.3;     // weight of the pose mismatch
    double variety = 0.05;       // choices within this fraction of the best cost are drawn by seed
    double timing_weight = 2;    // weight of the three timings in the distance (placements: 1)
    double fit_weight = 0.25;    // weight of f0 and f1 in the alignment (support: 1)
    double max_stretch = 2.5;    // a stance is slowed down at most this much, then held
    double max_squeeze = 1;      // a stance is sped up at most this much, then trimmed (step_warp.h)
    double min_clearance = 4;    // cm a swinging foot rises at least (leg_plant.h)
    double repetition = 0.5;     // added cost per earlier use of the same example step
    double blend_time = 0.6;     // s over which a transition's offset decays (inertialized)

    // The one place the ranges are checked (synthesize() and the Lua binding call it): throws
    // duet::Error naming the first field out of range, its value and what was expected.
    void validate() const;
};

struct ChosenStep {
    int step = -1;             // index into StepDatabase::steps()
    double distance = 0;       // normalized parameter distance
    double mismatch = 0;       // pose mismatch with the previous choice
};

struct SynthesisReport {
    std::string role;                 // "leader", "partner" or "any"
    std::vector<ChosenStep> chosen;   // one per planned step
    PlantReport plant;
};

// Throws duet::Error for bad options, an empty database, or no example of a needed foot.
Motion synthesize(const DancerFootplan& plan, const StepDatabase& db, const SynthesisOptions& options = {},
                  SynthesisReport* report = nullptr);

} // namespace duet::stepspace
