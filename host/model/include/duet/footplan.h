// duet/footplan.h: timed footprints per dancer — what StepSpace synthesizes motion from.
//
// Filled from a DancePlan and a Song by the stepspace plug-in (thesis 4.2); read by synthesis,
// evaluation and the viewer. Data only.
//
// Units and frames: placements are in the WORLD, x and z in centimetres on the floor (Y up),
// yaw in RADIANS about +Y, counter-clockwise seen from above positive, a yaw θ facing
// (cos θ, 0, -sin θ) — the conventions of duet/motion.h. A foot's own frame has +X forward and
// +Z to its right (docs/formats.md). Times in seconds from the start of the song.
#pragma once

#include <string>
#include <vector>

namespace duet {

enum class Foot : int { Left = 0, Right = 1 };

inline Foot other_foot(Foot f) { return f == Foot::Left ? Foot::Right : Foot::Left; }
inline const char* foot_name(Foot f) { return f == Foot::Left ? "left" : "right"; }

// Where a foot stands on the floor (world).
struct FootPlacement {
    double x = 0;    // cm
    double z = 0;    // cm
    double yaw = 0;  // radians
};

// One step of one foot. Its time line:
//   start ── stance (both feet down) ── lift_off ── swing ── touch_down ── stance ── end
struct Footstep {
    Foot foot = Foot::Left;  // the active (swinging) foot
    FootPlacement f0;        // the active foot before lift-off
    FootPlacement f1;        // the active foot after touch-down
    FootPlacement sup;       // the support foot, planted for the whole step
    double start = 0;        // seconds: beginning of the stance before lift-off
    double lift_off = 0;     // seconds
    double touch_down = 0;   // seconds (on the beat)
    double end = 0;          // seconds: end of the stance after touch-down
    int beat = -1;           // 0-based song beat of the touch-down, -1 if none
    std::string move;        // the danceplan move it belongs to ("" if none)

    double stance_before() const { return lift_off - start; }
    double swing() const { return touch_down - lift_off; }
    double stance_after() const { return end - touch_down; }
};

// All steps of one dancer, in time order.
struct DancerFootplan {
    std::string dancer;          // "leader" or "partner"
    FootPlacement left, right;   // both feet at time 0, before the first step
    std::vector<Footstep> steps;
    double duration = 0;         // seconds
};

struct Footplan {
    DancerFootplan leader;
    DancerFootplan partner;
};

// Turn steps. A spin, or any turn danced over several steps, is a run of steps that each turn
// the active foot a good deal the same way; salsa dancers dance them as pivots on the ball of the
// foot (down on the ball, turning on it with the heel up), not as flat feet swivelled in the air.
// A step is a pivot when it belongs to a run of consecutive steps that each turn their foot at
// least kPivotStepDegrees the same way (f0 to f1, wrapped) and that turns the dancer at least
// kPivotRunDegrees in all (its feet's turns add up to twice that). So every step of a spin, of a
// cross-body lead's or an enchufla's half turn, of the copa's half turns is a pivot; the cumbia's
// turned-out steps (a quarter turn of the body, then back) and the diagonal's swivels are not.
// Computed from the placements alone: a footplan read back from its CSV file has the same pivots.
constexpr double kPivotStepDegrees = 45;
constexpr double kPivotRunDegrees = 120;

// The active foot's turn in step `s` (radians, f0 to f1, wrapped to (-pi, pi]).
double foot_turn(const Footstep& s);
// One flag per step of `plan.steps`: the step is a pivot (see above).
std::vector<bool> pivot_steps(const DancerFootplan& plan);

// The active foot's placement in the support foot's frame (origin at the support, +X along
// its heading, +Z to its right, yaw relative to its yaw): how a danceplan writes a step.
FootPlacement relative_to(const FootPlacement& support, const FootPlacement& p);
// The inverse: a placement given in the support's frame, back in the world.
FootPlacement from_relative(const FootPlacement& support, const FootPlacement& local);

} // namespace duet
