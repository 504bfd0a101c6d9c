// Joined hands from a danceplan (thesis 4.3, with the blend window the thesis lacked).
//
// 1. The plan's IK states become spans per dancer and hand (keys_from_plan): a step's state holds
//    from its beat's time to the next beat's time, on the beat clock (duet/beat_clock.h); Hand
//    Both / Left / Right picks the hands.
// 2. Each frame: forward kinematics of BOTH dancers first; then every hand's target from those
//    poses: "Opposite" = the other dancer's facing wrist (leader left <-> partner right, leader
//    right <-> partner left), any other name = that joint of the other dancer (the thesis' closed
//    setup: shoulder and hip). Two hands that target each other are a joined pair: both go to the
//    shared contact point, the midpoint of their wrists, with the pair's weight (the larger of
//    the two), so neither chases the other's previous frame; if one falls short (out of reach),
//    the other goes to where it ended.
// 3. Each arm is solved with the analytic arm (arm.h; swivel from the animated elbow by default),
//    turned into shoulder and elbow rotations by shortest arcs from the animated pose, and
//    slerped with the animation by the blend weight. The hand keeps its local rotation.
#pragma once

#include "blend.h"

#include "duet/danceplan.h"
#include "duet/motion.h"
#include "duet/song.h"

#include <string>
#include <vector>

namespace duet::ik {

enum class Side { Left = 0, Right = 1 };

// One dancer's IK spans, per hand.
struct DancerKeys {
    std::vector<HandSpan> hand[2];  // [Side]
};

struct PlanKeys {
    DancerKeys leader, partner;
};

// The spans of the plan's IK states on the song's clock (duet/beat_clock.h; no song: the plan's
// own times).
PlanKeys keys_from_plan(const DancePlan& plan, const Song* song = nullptr);
// The thesis' second setup: IK on for all four hands over [0, duration]: leader left <-> partner
// right joined; partner left on the leader's right shoulder; leader right on the partner's left hip.
PlanKeys closed_keys(double duration);

// The shoulder (upper arm), elbow and wrist joints of one arm.
struct ArmJoints {
    int shoulder = -1, elbow = -1, wrist = -1;
};
// Found by the usual names (CMU: LeftArm, LeftForeArm, LeftHand); throws duet::Error naming the
// skeleton's joints when one is missing or the chain is not parent -> child.
ArmJoints find_arm(const Skeleton& s, Side side, const std::string& who);

struct HandsOptions {
    double blend = 0.2;            // seconds; 0 switches at once
    bool swivel_from_elbow = true; // else the fixed `swivel` angle (the thesis)
    double swivel = 0.35;          // radians, elbow slightly out from straight down
};

struct HandsReport {
    int frames = 0;
    int solved_arms = 0;           // arm solves done (frames x hands with a weight > 0)
    int short_of_target = 0;       // solves whose target was out of reach
    double worst_joined_gap = 0;   // cm between joined wrists while the pair's weight is 1
};

// Changes both motions in place. They must have the same frame time; frame f is at f * frame_time
// on the plan's clock.
HandsReport join_hands(Motion& leader, Motion& partner, const PlanKeys& keys, const HandsOptions& options);

// Popping measure: per-frame world motion of both wrists and elbows of a motion.
struct PopReport {
    double p99 = 0;          // 99th percentile of per-frame joint motion over the clip (cm)
    double worst_switch = 0; // largest per-frame motion within a window around any switch (cm)
    int switches = 0;
};
// `switches` in seconds; a frame counts as "at a switch" when within half the window (plus one
// frame) of one.
PopReport measure_popping(const Motion& m, const std::vector<double>& switches, double window);

} // namespace duet::ik
