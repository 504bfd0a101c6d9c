// Joined hands from a danceplan (thesis 4.3, with the blend window the thesis lacked).
//
// 1. The plan's IK states become spans per dancer and hand (keys_from_plan): a step's state holds
//    from its beat's time to the next beat's time, on the beat clock (duet/beat_clock.h); Hand
//    Both / Left / Right picks the hands.
// 2. Each frame: forward kinematics of BOTH dancers first; then every hand's target from those
//    poses: "Opposite" = the other dancer's facing wrist (leader left <-> partner right, leader
//    right <-> partner left), any other name = that joint of the other dancer (the thesis' closed
//    setup: shoulder and hip). Two hands that target each other are a joined pair: they meet at
//    one contact point (the midpoint of their wrists), with the pair's weight (the larger of the
//    two), so neither chases the other's previous frame; if one falls short (out of reach), the
//    other meets it where it ended.
// 3. Contact, not coincidence: a hand touches with its palm, not its wrist. Each skeleton's hand
//    gets a palm offset (half the hand's length, from the hand joint's child chain / End Site, and
//    half a palm's thickness off the palm) and a palm normal (the hand's rest "down", or "toward
//    the body" for arms that hang at rest). The grip (duet/danceplan.h) sets the hand
//    orientations: palm = the leader's palm up, the partner's down, fingers toward the other;
//    cup = the same with the contact at the leader's fingers; closed = his left and her right
//    joined upright at shoulder height, his right palm on her back at shoulder-blade height, her
//    left on his right shoulder. Each wrist goes to the contact point minus its own palm offset.
// 4. Each arm is solved with the analytic arm (arm.h; swivel from the animated elbow) under
//    limits taken in a torso frame (up = hips -> neck, inward = shoulder -> chest): the elbow
//    flexes at most 150 degrees and only about its hinge (the axis the animation's elbow bends
//    about, per arm), so it never bends backwards or off its hinge plane; the elbow stays below
//    the shoulder-wrist line and out of the chest (swivel intervals, swivel_limits.h). Forearm
//    twist toward the hand's goal goes into the elbow (about the forearm's own axis), the rest into
//    the hand. All three rotations are slerped with the animation by the blend weight.
//    The swivel never flips: it starts from the previous frame's elbow (as blended, or as
//    animated), the limits' share of it changes at most 3 rad/s and the whole at most 12 rad/s.
// 5. Reach with the body: when a joined pair's shoulders are further apart than 93 % of both
//    arms' comfortable reach, each clavicle (a shoulder's parent with no other child) turns its
//    shoulder toward the contact by half the shortfall, at most 30 degrees, with the pair's weight.
// 6. Turns under the arm (turn_lift.h): while a dancer turns with a pair's hands held (palm or
//    cup), the contact rises over the turner's head and follows it, only while the hold is fully
//    on, smoothed by a critically damped spring. Clear of the bodies: a joined pair's contact
//    keeps 25 cm from both trunks' axes, a joined elbow 22 cm from the other's (at once), a joined
//    forearm out of the other's trunk (the contact moves out); an arm not held at full weight
//    turns at the shoulder out of the other's trunk and head (clearance.h); a joined hand's
//    fingers turn at most 6 rad/s.
#pragma once

#include "blend.h"

#include "duet/danceplan.h"
#include "duet/motion.h"
#include "duet/song.h"

#include <glm/glm.hpp>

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
    bool limits = true;            // elbow hinge and flexion, swivel range (false: the thesis' free arm)
    bool contact = true;           // palm contact and hand orientation (false: wrist on wrist, as the thesis)
    bool lean = true;              // the clavicles lean toward a partner nearly out of reach (reach with the body)
    bool turns = true;             // held hands rise over a turning dancer's head (turns under the arm)
    bool clear_bodies = true;      // arms keep clear of the bodies, joined or free (false: as reached or animated)
};

// A hand of a skeleton as the contact model sees it.
struct HandModel {
    glm::dvec3 axis{1, 0, 0};       // wrist -> fingers, in the hand joint's frame
    glm::dvec3 palm_normal{0, -1, 0};  // out of the palm, in the hand joint's frame
    double length = 0;              // wrist to finger tip (cm)
    glm::dvec3 palm(double along) const;  // the palm's surface point `along` of the length out
};
// From the skeleton: the hand joint's child chain (or End Site); a hand without either gets
// 0.4 x the forearm's length along the forearm.
HandModel hand_model(const Skeleton& s, const ArmJoints& arm);

struct HandsReport {
    int frames = 0;
    int solved_arms = 0;           // arm solves done (frames x hands with a weight > 0)
    int short_of_target = 0;       // solves whose target was out of reach
    double worst_joined_gap = 0;   // worst contact gap (cm) between joined palms while the pair's weight is 1
    // Held = some joined pair at weight 1 in that frame.
    int held_frames = 0;
    double held_wrist_median = 0;  // closest leader-partner wrist pair while held, median (cm)
    int held_pairs = 0;            // joined pairs x frames at weight 1
    double palms_facing = 0;       // share of held pairs whose palm normals are >= 150 deg apart
    double contact_within_2cm = 0; // share of held pairs whose palm contact points are <= 2 cm apart
    // Elbows of all four arms over all frames, about each arm's hinge (hands.h, point 4).
    int elbow_frames = 0;
    int elbow_backwards = 0;       // bent the wrong way about the hinge (by more than 5 deg)
    int elbow_off_hinge = 0;       // forearm more than 45 deg off the hinge plane
    int elbow_straight = 0;        // interior angle > 170 deg
    // Frames where an arm (not holding a body point) comes within 5 cm of the other dancer's head
    // (a 10 cm ball) or trunk (a 12 cm capsule hips -> neck), or a forearm of its own trunk.
    int near_head_frames = 0;
    int near_other_trunk_frames = 0;
    int near_own_trunk_frames = 0;
    // Held pairs (not the closed hold) while a dancer turns (its hips' heading changes by 120
    // degrees or more within half a second), and how many hold their hands above the turner's
    // head (turns under the arm, point 6).
    int turn_held_pairs = 0;
    int turn_over_head = 0;
};

// Changes both motions in place. They must have the same frame time; frame f is at f * frame_time
// on the plan's clock.
HandsReport join_hands(Motion& leader, Motion& partner, const PlanKeys& keys, const HandsOptions& options);

// Popping measure: per-frame world motion of both wrists and elbows of a motion.
struct PopReport {
    double p99 = 0;          // 99th percentile of per-frame joint motion over the clip (cm)
    double worst_switch = 0; // largest per-frame motion within a window around any switch (cm)
    double worst_time = 0;   // when it is (s: the middle of that frame step)
    int switches = 0;
};
// `switches` in seconds; a frame counts as "at a switch" when within half the window (plus one
// frame) of one.
PopReport measure_popping(const Motion& m, const std::vector<double>& switches, double window);

} // namespace duet::ik
