// steps.h: steps as StepSpace sees them, cut out of a clip's contacts.
//
// A step of foot A runs from one contact of A to its next: the active foot at lift-off (f0)
// and at touch-down (f1), both expressed in the frame of the support foot B (the contact of B
// that covers most of the swing; origin at B's ankle on the floor, +X along B's heading,
// +Z to B's right, yaw relative to B's, radians in (-π, π]). One long contact of B can support
// several steps of A (the thesis' stance sorting). Timings: stance before (both feet down
// before lift-off), swing, stance after (both down after touch-down), seconds.
#pragma once

#include "contacts.h"

#include <array>
#include <vector>

namespace duet::stepspace {

// The parameters a query compares: 6 placements, 3 timings, the root's yaw. Lengths in cm,
// angles in radians, times in seconds.
struct StepParams {
    double f0x = 0, f0z = 0, f0yaw = 0;
    double f1x = 0, f1z = 0, f1yaw = 0;
    double stance_before = 0, swing = 0, stance_after = 0;
    double root_yaw = 0;  // the pelvis heading at touch-down, relative to the support foot

    static constexpr int size = 10;
    std::array<double, size> array() const;
    static StepParams from_array(const std::array<double, size>& a);
    // Which entries are angles (compared with wrapping).
    static constexpr std::array<bool, size> is_angle{false, false, true, false, false, true, false, false, false, true};
};

struct Step {
    Foot foot = Foot::Left;  // the active foot
    StepParams params;
    int clip = 0;            // index of the source clip in its database
    bool mirrored = false;   // left and right swapped (the clip must be mirrored to use it)
    // Frames in the clip: start of the stance before, lift-off, touch-down, end of the stance after.
    int start = 0, lift_off = 0, touch_down = 0, end = 0;
    // The world placements in the (unmirrored) clip, for aligning the clip to a plan.
    FootPlacement sup, f0, f1;
};

FootPlacement placement_of(const Contact& c);

struct StepExtraction {
    std::vector<Step> steps;
    int rejected = 0;  // swings without a support contact under at least half of them
};

// The steps of one clip (index `clip`), in time order; `contacts` from detect_contacts().
StepExtraction extract_steps(const Motion& motion, const std::vector<Contact>& contacts, int clip = 0);

// The left-right mirror of a step: the other foot, lateral offsets and yaws negated.
Step mirrored(const Step& step);

// The pelvis heading (yaw) in a world pose: perpendicular to the right-to-left thigh line.
double pelvis_yaw(const Skeleton& skeleton, const WorldPose& pose);

} // namespace duet::stepspace
