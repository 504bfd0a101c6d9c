// Joined hands from a danceplan (hands.h).
#include "hands.h"

#include "arm.h"
#include "clearance.h"
#include "swivel_limits.h"
#include "turn_lift.h"

#include "duet/beat_clock.h"
#include "duet/error.h"
#include "duet/joints.h"
#include "duet/two_bone.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

namespace duet::ik {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;
const glm::dvec3 kUp{0, 1, 0};
constexpr double kHalfPalm = 1.0;               // cm: the palm's surface is this far off the hand's axis
constexpr double kElbowMax = 150 * kDeg;        // the most an elbow flexes
constexpr double kElbowAboveLine = 0.25;        // sin of how far the elbow may rise above the shoulder-wrist line
constexpr double kElbowInward = 0.5;            // sin of how far it may point into the chest
constexpr double kBackDepth = 10;              // cm from the chest joint to the back's surface
constexpr double kClearance = 5;               // cm an arm keeps from a head or a trunk (the report's measure)
constexpr double kHeadRadius = 10, kTrunkRadius = 12;  // cm: a head ball, a trunk capsule about hips -> neck
constexpr double kBlendFlipMargin = 45 * kDeg;  // within this of half a turn a blend leans to the animation
constexpr double kMaxContactSpeed = 300;      // cm/s: how fast a joined pair's contact point may move (a brisk lead)
constexpr double kLeanFrom = 0.93;             // share of both arms' reach beyond which the clavicles lean
constexpr double kClavicleMax = 30 * kDeg;      // the most a clavicle turns toward the partner
constexpr double kLetGoBand = 15;              // cm beyond its reach over which a hand on a body point lets go
constexpr double kLetGoSpeed = 4;              // 1/s: how fast it lets go or takes hold again (a quarter second)
constexpr double kFingerBias = 20;             // cm (joined_goals)
constexpr double kFingerSpeed = 6;             // rad/s: the most a joined hand's goal turns its fingers (joined_goals)
constexpr double kElbowClear = 22;             // cm from the other dancer's trunk axis a joined arm's elbow keeps (its 12 cm + 5 + 5)
constexpr double kFreeKeep = kClearance + 5;   // cm from a body's surface where a free arm's push begins (clearance.h)
constexpr double kFreeMostPush = 20;           // cm: a free arm's push flattens out toward this (an arm deep in the other is the example's, not bent away)
constexpr double kFreePushSpeed = 300;         // cm/s: the most a free arm's push changes (5 cm a frame at 60 fps)
constexpr double kFreeElbowRadius = 5;         // cm: an elbow nearer its shoulder-wrist line turns as if this far (arm_turn)
constexpr double kFreeTurnSpeed = 10;          // rad/s: the most a free arm's turn at the shoulder changes (an elbow 28 cm out: 2.8 cm a frame)
constexpr int kFreeRounds = 3;                 // rounds of a free arm's push (clear_free_arm)
constexpr double kFreeSoft = 3;                // cm of intrusion over which it softens in (the arm ends >= 6.5 cm out)
constexpr double kContactClear = 25;           // cm from either trunk's axis a joined pair's contact keeps
constexpr double kLiftRamp = 0.45;             // s: how long held hands take to rise over a turner's head (turn_lift.h)
constexpr double kLiftSettle = 0.1;            // s: and are down this long before a hold's blend window
constexpr double kLiftFollow = 20;             // rad/s: the spring the lift follows its schedule and the head with (turn_lift.h)
constexpr double kLiftAbove = 15;              // cm: how far over the top of the turner's head the contact rises
constexpr double kLiftToward = 8;              // cm: and how far toward the other dancer (the hand circles above her head)
constexpr double kSwivelSpeed = 3.0;            // rad/s: the most the limits' share of the swivel changes (about 1.5 cm of elbow a frame at 60 fps)
constexpr double kSwivelFollow = 12.0;          // rad/s: the most the whole swivel turns

Side other(Side s) { return s == Side::Left ? Side::Right : Side::Left; }

glm::dvec3 horizontal(glm::dvec3 v) {
    v.y = 0;
    return v;
}
glm::dvec3 unit_or(const glm::dvec3& v, const glm::dvec3& fallback) {
    double len = glm::length(v);
    return len > 1e-9 ? v / len : fallback;
}
// v without its component along the unit vector `axis`.
glm::dvec3 off_axis(const glm::dvec3& v, const glm::dvec3& axis) { return v - glm::dot(v, axis) * axis; }

// The rotation taking the orthonormal pair (a0, b0) onto the orthonormal pair (a1, b1).
glm::dquat frame_rotation(const glm::dvec3& a0, const glm::dvec3& b0, const glm::dvec3& a1, const glm::dvec3& b1) {
    glm::dmat3 m0(a0, b0, glm::cross(a0, b0)), m1(a1, b1, glm::cross(a1, b1));
    return glm::normalize(glm::quat_cast(m1 * glm::transpose(m0)));
}

// Joint positions with every rotation at identity (the BVH rest pose).
std::vector<glm::dvec3> rest_positions(const Skeleton& s) {
    std::vector<glm::dvec3> p(s.joints.size());
    for (size_t j = 0; j < s.joints.size(); ++j)
        p[j] = (s.joints[j].parent >= 0 ? p[size_t(s.joints[j].parent)] : glm::dvec3(0.0)) + s.joints[j].offset;
    return p;
}

// The thigh joint of a side (the hip a hand can rest on).
int find_hip(const Skeleton& s, Side side) { return find_joint(s, side == Side::Left ? JointRole::LeftThigh : JointRole::RightThigh); }

void add_steps(std::vector<HandSpan> (&hand)[2], const PlanStep* step, double t0, double t1) {
    if (!step || !step->ik.on()) return;
    IKHand h = step->ik.hand;
    if (h == IKHand::Both || h == IKHand::Left) add_span(hand[0], t0, t1, step->ik.target, step->ik.grip);
    if (h == IKHand::Both || h == IKHand::Right) add_span(hand[1], t0, t1, step->ik.target, step->ik.grip);
}

// A pause (a null step) without an IK state of its own between two steps with the same hold
// keeps that hold: dancers do not let go for the "4" or "8" of a figure they go on holding.
// Else the step itself.
const PlanStep* held_through_pause(const PlanStep* before, const PlanStep* step, const PlanStep* after) {
    if (!step || !before || !after || step->foot != kFootNone || step->ik.on()) return step;
    return before->ik.on() && before->ik == after->ik ? before : step;
}

// Where a hand's target is on the other dancer, for the target's name and the grip.
struct Target {
    bool opposite = false;  // the other dancer's facing wrist (possibly a joined pair)
    bool back = false;      // the closed hold's hand on the partner's back
    int joint = -1;         // the other dancer's joint otherwise
    int slide_to = -1;      // the closed hold's hand on his shoulder: the elbow it may slide down to
    Grip grip = Grip::Palm;
};

Target resolve(const std::string& name, Grip grip, const Skeleton& other_skel, Side hand, bool leader,
               const std::string& other_who) {
    Target t;
    t.grip = grip;
    Side facing = other(hand);
    if (name.empty() || name == "Opposite") {
        // The closed hold: only his left and her right stay joined.
        if (grip == Grip::Closed && leader && hand == Side::Right) t.back = true, t.joint = find_joint(other_skel, JointRole::Chest);
        else if (grip == Grip::Closed && !leader && hand == Side::Left) {
            ArmJoints his = find_arm(other_skel, Side::Right, other_who);
            t.joint = his.shoulder, t.slide_to = his.elbow;
        }
        else t.opposite = true;
        if (t.back && t.joint < 0) t.joint = find_joint(other_skel, JointRole::Spine);
        if (t.back && t.joint < 0) throw Error("ik.hands: the closed hold needs a chest or spine joint in the " + other_who + "'s skeleton");
        return t;
    }
    if (name == "Wrist" || name == "Hand") t.joint = find_arm(other_skel, facing, other_who).wrist;
    else if (name == "Elbow") t.joint = find_arm(other_skel, facing, other_who).elbow;
    else if (name == "Shoulder") t.joint = find_arm(other_skel, facing, other_who).shoulder;
    else if (name == "Hip") t.joint = find_hip(other_skel, facing);
    else t.joint = other_skel.find(name);
    if (t.joint < 0) {
        std::vector<std::string> known = other_skel.names();
        for (const char* g : {"Opposite", "Wrist", "Elbow", "Shoulder", "Hip"}) known.push_back(g);
        throw Error("ik.hands: IK target '" + name + "' is no joint of the " + other_who + did_you_mean(name, known) +
                    " (expected Opposite, Wrist, Elbow, Shoulder, Hip or a joint name)");
    }
    return t;
}

// One arm of one skeleton: its joints, bone directions, elbow hinge and hand.
struct ArmModel {
    ArmJoints arm;
    glm::dvec3 upper_axis{1, 0, 0};  // shoulder -> elbow, in the shoulder's frame
    glm::dvec3 fore_axis{1, 0, 0};   // elbow -> wrist, in the elbow's frame
    glm::dvec3 hinge{0.0};           // in the shoulder's frame, across upper_axis; +rotation = flexion; 0 = none found
    HandModel hand;
    int neck = -1, hips = 0;         // for the torso frame
    int clavicle = -1;               // the shoulder's parent, when it has a parent itself (it can lean)
    double upper_length = 0, lower_length = 0, folded = 0;  // cm; folded: the wrist's nearest to the shoulder
};

// The axis the animation's elbow bends about: the mean of upper x forearm over the frames where
// it is bent by more than 20 degrees. A motion that never bends gets the rest pose's guess: the
// forearm flexes forward.
glm::dvec3 animated_hinge(const Motion& m, const ArmModel& a) {
    glm::dvec3 sum(0.0);
    for (int f = 0; f < m.frames(); f += 3) {
        glm::dvec3 fore = m.rotation(f, a.arm.elbow) * a.fore_axis;
        glm::dvec3 c = glm::cross(a.upper_axis, fore);
        double len = glm::length(c);
        if (len > std::sin(20 * kDeg)) sum += c / len;
    }
    if (glm::length(sum) < 1e-6) {
        const Skeleton& s = m.skeleton;
        std::vector<glm::dvec3> rest = rest_positions(s);
        int l = find_joint(s, JointRole::LeftShoulder), r = find_joint(s, JointRole::RightShoulder);
        glm::dvec3 right = l >= 0 && r >= 0 ? horizontal(rest[size_t(r)] - rest[size_t(l)]) : glm::dvec3(0, 0, 1);
        sum = glm::cross(a.upper_axis, glm::cross(kUp, unit_or(right, {0, 0, 1})));
    }
    return unit_or(off_axis(sum, a.upper_axis), glm::dvec3(0.0));
}

ArmModel arm_model(const Motion& m, Side side, const std::string& who) {
    const Skeleton& s = m.skeleton;
    ArmModel a;
    a.arm = find_arm(s, side, who);
    a.upper_axis = unit_or(s.joints[a.arm.elbow].offset, {1, 0, 0});
    a.fore_axis = unit_or(s.joints[a.arm.wrist].offset, a.upper_axis);
    a.hinge = animated_hinge(m, a);
    a.hand = hand_model(s, a.arm);
    a.neck = find_joint(s, JointRole::Neck);
    if (a.neck < 0) a.neck = s.joints[a.arm.shoulder].parent;
    a.hips = std::max(0, find_joint(s, JointRole::Hips));
    double l1 = glm::length(s.joints[a.arm.elbow].offset), l2 = glm::length(s.joints[a.arm.wrist].offset);
    a.upper_length = l1;
    a.lower_length = l2;
    a.folded = 1.02 * std::sqrt(std::max(0.0, l1 * l1 + l2 * l2 + 2 * l1 * l2 * std::cos(kElbowMax)));
    // A clavicle of its own: a parent of the shoulder with no other child (a spine joint
    // carrying both arms would move the other arm too).
    int c = s.joints[a.arm.shoulder].parent;
    bool own = c >= 0 && s.joints[c].parent >= 0;
    for (size_t j = 0; own && j < s.joints.size(); ++j) own = s.joints[j].parent != c || int(j) == a.arm.shoulder;
    if (own) a.clavicle = c;
    return a;
}

// The torso frame for the limits: up (hips -> neck) and inward (shoulder -> the body's axis).
struct Torso {
    glm::dvec3 up{0, 1, 0}, inward{1, 0, 0};
};
Torso torso_of(const ArmModel& a, const WorldPose& w) {
    Torso t;
    const auto& p = w.positions;
    t.up = unit_or(p[size_t(a.neck)] - p[size_t(a.hips)], kUp);
    if (a.neck == a.arm.shoulder) t.up = kUp;
    glm::dvec3 axis_point = p[size_t(a.hips)] + glm::dot(p[a.arm.shoulder] - p[size_t(a.hips)], t.up) * t.up;
    t.inward = unit_or(off_axis(axis_point - p[a.arm.shoulder], t.up), glm::cross(t.up, glm::dvec3(1, 0, 0)));
    return t;
}

struct Hand {
    Motion* motion = nullptr;
    const WorldPose* pose = nullptr;
    ArmModel model;
    bool has_model = false;
    bool leader = false;
    const std::vector<HandSpan>* spans = nullptr;
    double weight = 0;
    Target target;
    const HandSpan* resolved = nullptr;  // the span `target` was resolved for
    bool active = false;
    int frame = -1;                  // the frame being solved
    int elbow_frame = -10;           // the frame `elbow_dir` is from ...
    glm::dvec3 elbow_dir{0.0};       // ... where the elbow went (unit, from the shoulder), blended or animated
    int solved_frame = -10;          // the last frame solved under limits ...
    double swivel_offset = 0;        // ... and how far the limits turned the animated swivel there
    int contact_frame = -10;         // the last frame this (leader's) hand was joined ...
    glm::dvec3 contact{0.0};         // ... and where the pair's contact point was then
    int hold_frame = -10;            // the last frame this hand held a body point ...
    double hold = 1;                 // ... and how firmly (1 = held, 0 = let go: out of reach)
    glm::dvec3 other_trunk[2] = {glm::dvec3(0.0), glm::dvec3(0.0)};  // the other dancer's hips and neck this frame
    int blend_frame = -10;           // the last frame this arm was blended toward a solve ...
    double blend_weight = 0;         // ... and by how much
    int free_frame = -10;            // the last frame this arm was kept clear of the other (clear_free_arm) ...
    glm::dvec3 free_push[2] = {glm::dvec3(0.0), glm::dvec3(0.0)};  // ... its wrist's and elbow's push then ...
    glm::dquat free_turn{1, 0, 0, 0};  // ... and the arm's turn (in the shoulder's parent's frame)
    LiftFollower lift{kLiftFollow};  // a (leader's) joined hand's lift over a turner's head, smoothed (turn_lift.h)
    int finger_frame = -10;          // the last frame this hand was joined ...
    glm::dvec3 finger_axis{0.0};     // ... and its goal's finger direction then
};

// A wanted hand orientation (world): the hand's axis, its palm normal, and where along the hand
// the contact is (a share of its length).
struct HandGoal {
    glm::dvec3 axis{1, 0, 0}, normal{0, -1, 0};
    double along = 0.5;
    glm::dvec3 palm_offset(const HandModel& h) const { return along * h.length * axis + kHalfPalm * normal; }
};

HandGoal goal_of(glm::dvec3 axis, const glm::dvec3& normal, double along) {
    HandGoal g;
    g.normal = normal;
    g.axis = unit_or(off_axis(axis, normal), glm::cross(normal, glm::dvec3(1, 0, 0)));
    g.along = along;
    return g;
}

// The full IK solution of one arm, as local rotations of shoulder, elbow and (with a goal) hand.
struct ArmIK {
    glm::dquat shoulder{1, 0, 0, 0}, elbow{1, 0, 0, 0}, hand{1, 0, 0, 0};
    glm::dquat parent_world{1, 0, 0, 0};  // the shoulder's parent, as solved against
    glm::dquat clavicle{1, 0, 0, 0};      // the shoulder's parent's local rotation, when it leaned
    bool has_clavicle = false;
    bool has_hand = false;
    glm::dvec3 wrist{0.0};  // where the wrist ends (the target when reached)
    glm::dvec3 elbow_at{0.0};  // and where the elbow ends
    bool reached = false;
};

// The swivel range from the torso: the elbow's direction off the shoulder-wrist line,
// w = cos psi u + sin psi v, may rise above the line or point into the chest only a little.
SwivelConstraints torso_swivel_limits(const SwivelCircle& c, const Torso& t) {
    SwivelConstraints k;
    Trig below{-glm::dot(c.u, t.up), -glm::dot(c.v, t.up), kElbowAboveLine};
    Trig outside{-glm::dot(c.u, t.inward), -glm::dot(c.v, t.inward), kElbowInward};
    k.items[0] = {below, outside, false};
    k.count = 1;
    return k;
}

// The point of segment [a, b] nearest x.
glm::dvec3 nearest_on_segment(const glm::dvec3& x, const glm::dvec3& a, const glm::dvec3& b) {
    const glm::dvec3 d = b - a;
    const double len2 = glm::dot(d, d);
    return len2 > 1e-12 ? a + std::clamp(glm::dot(x - a, d) / len2, 0.0, 1.0) * d : a;
}

// A joined arm's elbow out of the other dancer's trunk (the axis t0 -> t1): the elbow
// centre + R w may come toward the axis point nearest the circle's centre only so far that it
// stays kElbowClear from it (the distance along that direction bounds the distance to the axis).
void add_trunk_limit(SwivelConstraints& k, const SwivelCircle& c, const glm::dvec3& shoulder, const glm::dvec3& t0,
                     const glm::dvec3& t1) {
    const glm::dvec3 centre = c.center(shoulder), to = nearest_on_segment(centre, t0, t1) - centre;
    const double dist = glm::length(to), radius = c.radius();
    if (radius < 1e-6 || dist < 1e-6 || dist - radius >= kElbowClear) return;
    const glm::dvec3 n = to / dist;
    const Trig clear{-glm::dot(c.u, n), -glm::dot(c.v, n), (dist - kElbowClear) / radius};
    k.items[k.count++] = {clear, clear, false};
}

// A joined pair's contact kept kContactClear from both trunks' axes ([dancer][hips, neck]), so
// that neither arm reaches through a body: pushed straight out from the nearest axis point (up
// from the neck over it, as when the hands come down from a turn under the arm). Dancers close
// together share the room between them: at most 45 % of their hips' distance from each (else
// the two pushes would fight and the contact jump between them).
// `weight` (the pair's) scales the push: part-way into a hold it grows with the hold.
glm::dvec3 clear_of_trunks(glm::dvec3 c, const glm::dvec3 (&trunks)[2][2], double weight) {
    const double clear = std::min(kContactClear, 0.45 * glm::length(horizontal(trunks[1][0] - trunks[0][0])));
    for (int d = 0; d < 2; ++d) {
        const glm::dvec3 q = nearest_on_segment(c, trunks[d][0], trunks[d][1]);
        const glm::dvec3 out = c - q;
        const double len = glm::length(out);
        if (len >= clear) continue;
        const glm::dvec3 away = unit_or(out, unit_or(horizontal(trunks[1 - d][0] - trunks[d][0]), {1, 0, 0}));
        c += weight * (clear - len) * away;
    }
    return c;
}

const ArmLimits& elbow_limits() {
    static const ArmLimits lim = [] {
        ArmLimits l;
        l.elbow_max = kElbowMax;
        return l;
    }();
    return lim;
}

// Shoulder and elbow from the solved arm, the elbow turning about its own hinge only: the upper
// arm's twist is the one that lines the hinge up with the solution's.
void hinge_rotations(const ArmModel& m, const ArmPose& a, const glm::dquat& parent_world, ArmIK& r, glm::dquat* shoulder_world) {
    *shoulder_world = frame_rotation(m.upper_axis, m.hinge, a.upper[0], a.upper[2]);
    glm::dvec3 fore = glm::inverse(*shoulder_world) * a.forearm[0];
    glm::dvec3 rest = unit_or(off_axis(m.fore_axis, m.hinge), m.upper_axis);
    double angle = std::atan2(glm::dot(glm::cross(rest, fore), m.hinge), glm::dot(rest, fore));
    r.shoulder = glm::normalize(glm::inverse(parent_world) * *shoulder_world);
    r.elbow = glm::angleAxis(angle, m.hinge);
}

// The animation's shoulder and elbow turned by shortest arcs onto the solution (keeps the
// animation's twist; the thesis' way, used without limits).
void shortest_arc_rotations(const ArmModel& m, const WorldPose& w, const ArmPose& a, const glm::dquat& parent_world,
                            ArmIK& r, glm::dquat* shoulder_world) {
    const auto& p = w.positions;
    glm::dvec3 s = p[m.arm.shoulder], e = p[m.arm.elbow], wr = p[m.arm.wrist];
    glm::dquat ds = aim_rotation(e - s, a.elbow - s);
    *shoulder_world = glm::normalize(ds * w.orientations[m.arm.shoulder]);
    glm::dquat de = aim_rotation(ds * (wr - e), a.wrist - a.elbow);
    glm::dquat elbow_world = glm::normalize(de * ds * w.orientations[m.arm.elbow]);
    r.shoulder = glm::normalize(glm::inverse(parent_world) * *shoulder_world);
    r.elbow = glm::normalize(glm::inverse(*shoulder_world) * elbow_world);
}

// The hand turned to `goal`: its twist about the forearm goes into the elbow (the forearm
// turns, as a real one does), the rest into the hand.
void hand_rotation(const ArmModel& m, const HandGoal& goal, const glm::dquat& shoulder_world, ArmIK& r) {
    glm::dquat hand_world = frame_rotation(m.hand.axis, m.hand.palm_normal, goal.axis, goal.normal);
    glm::dquat local = glm::normalize(glm::inverse(shoulder_world * r.elbow) * hand_world);
    glm::dvec3 along = glm::dot(glm::dvec3(local.x, local.y, local.z), m.fore_axis) * m.fore_axis;
    glm::dquat twist(local.w, along.x, along.y, along.z);
    double len = glm::length(twist);
    twist = len > 1e-9 ? twist / len : glm::dquat(1, 0, 0, 0);
    // At most a quarter turn in the forearm (the rest is the hand's): a half-turned elbow
    // would be slerped either way round by the blend, swinging the forearm. Beyond a quarter
    // turn the forearm's share falls back to none at half a turn, where the twist's direction
    // changes sides: a share held at a quarter turn would jump from one side to the other there,
    // and part-way into a hold the blend would swing the forearm with it.
    if (twist.w < 0) twist = -twist;
    double angle = 2 * std::acos(std::clamp(twist.w, -1.0, 1.0));
    if (angle > kPi / 2)
        twist = glm::angleAxis(kPi - angle, m.fore_axis * (glm::dot(glm::dvec3(twist.x, twist.y, twist.z), m.fore_axis) < 0 ? -1.0 : 1.0));
    r.elbow = glm::normalize(r.elbow * twist);
    r.hand = glm::normalize(glm::inverse(twist) * local);
    r.has_hand = true;
}

// An angle in [-pi, pi) (std::remainder's job, at a fraction of its cost).
double wrap_pi(double a) { return a - 2 * kPi * std::floor((a + kPi) / (2 * kPi)); }

// psi moved from `from` toward `to` the short way round, by at most `step`.
double swivel_toward(double from, double to, double step) {
    double d = wrap_pi(to - from);
    return from + std::clamp(d, -step, step);
}

ArmIK solve_hand(Hand& h, const glm::dvec3& target, const HandGoal* goal, double weight, const HandsOptions& o) {
    const WorldPose& w = *h.pose;
    const ArmModel& m = h.model;
    const Skeleton& sk = h.motion->skeleton;
    glm::dvec3 s = w.positions[m.arm.shoulder], e = w.positions[m.arm.elbow];
    Torso torso = torso_of(m, w);
    ArmProblem p;
    p.shoulder = s;
    p.target = target;
    p.upper = m.upper_length;
    p.lower = m.lower_length;
    p.ref_axis = -torso.up;
    p.ref_fallback = torso.inward;
    if (o.limits) p.limits = &elbow_limits();
    double psi = o.swivel;
    SwivelCircle c = swivel_circle(p);
    // The previous frame's elbow (as blended, or as animated where this arm was not solved) on
    // this frame's circle: the swivel starts there and turns at most kSwivelSpeed, so it never
    // flips, neither in a hold nor where a hold begins, ends or changes.
    double previous = swivel_of(c, s, s + h.elbow_dir, 0.0);
    bool continuing = h.elbow_frame == h.frame - 1 && h.solved_frame == h.frame - 1;
    if (o.swivel_from_elbow) psi = swivel_of(c, s, e, previous);
    if (o.limits) {
        // Outside the range: the feasible swivel nearest the previous frame's, not the wanted
        // one, so the elbow does not jump between the range's two ends as the wanted one
        // crosses the far side.
        SwivelConstraints k = torso_swivel_limits(c, torso), trunk;
        if (h.target.opposite && o.clear_bodies) add_trunk_limit(trunk, c, s, h.other_trunk[0], h.other_trunk[1]);
        if (trunk.count > 0) k.items[k.count++] = trunk.items[0];
        bool feasible = true;
        double wanted = psi;
        if (k.margin(psi) < 0) psi = previous;
        psi = nearest_feasible(k, psi, &feasible);
        // The limits' share of the swivel (what they turn the animated elbow by) changes at
        // most kSwivelSpeed: where the feasible range jumps, the elbow glides; where no limit
        // binds, the elbow follows the animation without lag. A new hold starts from the
        // animated (= previous) elbow, or limited at once when it starts at full weight (no
        // blend to hide anything).
        double limited = wrap_pi(psi - wanted);
        double from = continuing ? h.swivel_offset : weight >= 1 ? limited : wrap_pi(previous - wanted);
        double offset = swivel_toward(from, limited, kSwivelSpeed * h.motion->frame_time);
        psi = wanted + offset;
        // Out of the other's trunk at once, not at the limits' pace (an animated elbow swinging
        // toward the partner's body would lead the glide through it), once the hold is full
        // (part-way into it, at once would jump the elbow inside the blend window).
        if (trunk.count > 0 && weight >= 1 && trunk.margin(psi) < 0) {
            bool clear = true;
            psi = nearest_feasible(trunk, psi, &clear);
            offset = wrap_pi(psi - wanted);
        }
        h.swivel_offset = offset;
    }
    // And the swivel as a whole turns at most kSwivelFollow from the previous frame's: where the
    // animated elbow passes by the shoulder-target line its angle turns round at once.
    if ((o.swivel_from_elbow || o.limits) && (continuing || weight < 1))
        psi = swivel_toward(previous, psi, kSwivelFollow * h.motion->frame_time);
    h.solved_frame = h.frame;
    p.swivel = psi;
    ArmPose a = solve_arm(p);
    int parent = sk.joints[m.arm.shoulder].parent;
    glm::dquat parent_world = parent >= 0 ? w.orientations[parent] : glm::dquat(1, 0, 0, 0);
    ArmIK r;
    glm::dquat shoulder_world;
    if (o.limits && glm::length(m.hinge) > 0.5) hinge_rotations(m, a, parent_world, r, &shoulder_world);
    else shortest_arc_rotations(m, w, a, parent_world, r, &shoulder_world);
    if (goal) hand_rotation(m, *goal, shoulder_world, r);
    r.parent_world = parent_world;
    r.wrist = a.wrist;
    r.elbow_at = a.elbow;
    r.reached = a.reached;
    return r;
}

// Where an arm's wrist can go: the shell between the folded reach (the elbow at its limit) and
// the comfortable one, around the shoulder (shifted by the palm offset for a contact point).
struct Shell {
    glm::dvec3 centre{0.0};
    double inner = 0, outer = 0;
    bool holds(const glm::dvec3& x) const {
        double d = glm::length(x - centre);
        return d <= outer && d >= inner;
    }
    glm::dvec3 project(const glm::dvec3& x) const {
        glm::dvec3 d = x - centre;
        double len = glm::length(d);
        if (len > outer) return centre + d * (outer / len);
        if (len < inner && len > 1e-9) return centre + d * (inner / len);
        return x;
    }
};

// The point nearest `wanted` in both shells, by alternating projections (their outer balls are
// convex, so the iteration converges into the intersection when there is one; the inner
// holes only ever push a too-close contact outward).
glm::dvec3 reachable_point(glm::dvec3 wanted, const Shell& a, const Shell& b) {
    for (int k = 0; k < 50; ++k) {
        if (a.holds(wanted) && b.holds(wanted)) break;
        wanted = b.project(a.project(wanted));
    }
    return wanted;
}

// How far a contact may be from the shoulder: 98.5 % of the arm's length keeps the elbow bent
// about 20 degrees, so a pair that can share the distance does, and an arm locks straight only
// when the other cannot give more.
// (The bones keep their lengths in any pose: both reaches are the arm model's.)
double comfortable_reach(const Hand& h) { return 0.985 * (h.model.upper_length + h.model.lower_length); }
// The closest a wrist comes to its shoulder with the elbow at its limit (plus 2 %).
double folded_reach(const Hand& h) { return h.model.folded; }
const glm::dvec3& shoulder_of(const Hand& h) { return h.pose->positions[h.model.arm.shoulder]; }

// Reach with the body: the clavicle turns the shoulder toward `toward` by up to `shift` cm (at
// most kClavicleMax). The arm's joints in `pose` move with it; *local is the clavicle's new local
// rotation. False when it cannot lean (no clavicle, or nothing to do).
bool lean_clavicle(Hand& h, WorldPose& pose, const glm::dvec3& toward, double shift, glm::dquat* local) {
    const ArmModel& m = h.model;
    if (m.clavicle < 0 || !(shift > 0)) return false;
    auto& p = pose.positions;
    auto& q = pose.orientations;
    glm::dvec3 pc = p[m.clavicle], bone = p[m.arm.shoulder] - pc, want = toward - pc;
    double len = glm::length(bone);
    glm::dvec3 axis = glm::cross(bone, want);
    if (len < 1e-6 || glm::length(axis) < 1e-9 * len * glm::length(want)) return false;
    double between = std::atan2(glm::length(axis), glm::dot(bone, want));
    double angle = std::min({shift / len, kClavicleMax, between});
    glm::dquat r = glm::angleAxis(angle, glm::normalize(axis));
    for (int j : {m.arm.shoulder, m.arm.elbow, m.arm.wrist}) {
        p[j] = pc + r * (p[j] - pc);
        q[j] = glm::normalize(r * q[j]);
    }
    q[m.clavicle] = glm::normalize(r * q[m.clavicle]);
    int parent = h.motion->skeleton.joints[m.clavicle].parent;
    *local = glm::normalize(glm::inverse(q[parent]) * q[m.clavicle]);
    return true;
}

// The two hand goals of a joined pair meeting at `contact` ([0] the leader's hand, [1] the
// partner's), by grip. Palm and cup: fingers toward the other (level), his palm up, hers down.
// Closed: fingers up, palms toward each other.
// (Over a turner's head too: the bias outweighs the turner's shoulder circling its own axis, so
// the fingers never turn round at once, though the turner's wrist turns as it spins.)
void joined_goals(Grip grip, const glm::dvec3& contact, const glm::dvec3& s_leader, const glm::dvec3& s_partner, HandGoal goal[2]) {
    glm::dvec3 across = unit_or(horizontal(s_partner - s_leader), {1, 0, 0});
    if (grip == Grip::Closed) {
        goal[0] = goal_of(kUp, across, 0.5);
        goal[1] = goal_of(kUp, -across, 0.5);
        return;
    }
    // Leaning toward `across` by kFingerBias cm keeps the fingers' direction smooth where the
    // contact passes over a shoulder (the horizontal direction alone would turn round at once,
    // and the palm offset with it).
    glm::dvec3 a_leader = unit_or(horizontal(contact - s_leader) + kFingerBias * across, across);
    glm::dvec3 a_partner = unit_or(horizontal(contact - s_partner) - kFingerBias * across, -across);
    goal[0] = goal_of(a_leader, kUp, grip == Grip::Cup ? 0.8 : 0.5);
    goal[1] = goal_of(a_partner, -kUp, grip == Grip::Cup ? 0.7 : 0.5);
}

// A joined hand's fingers turn at most kFingerSpeed from the last frame's (about the palm's
// normal): where the goal's direction turns round at once (the contact passing over a shoulder
// nearer than the bias makes up for, as a turner's shoulder circles), the palm's offset from the
// wrist turns over a few frames instead of jumping across the contact.
void steady_fingers(const Hand& h, HandGoal& goal, double frame_time) {
    if (h.finger_frame != h.frame - 1) return;
    const glm::dvec3 from = unit_or(off_axis(h.finger_axis, goal.normal), goal.axis);
    const double angle = std::atan2(glm::dot(glm::cross(from, goal.axis), goal.normal), glm::dot(from, goal.axis));
    const double step = kFingerSpeed * frame_time;
    if (std::abs(angle) <= step) return;
    goal.axis = glm::normalize(glm::angleAxis(std::copysign(step, angle), goal.normal) * from);
}

// A hand's goal on a point of the other body: palm down onto a point above the chest, toward it
// otherwise; on the back, palm toward the partner's front.
HandGoal point_goal(const Hand& h, const glm::dvec3& point, const glm::dvec3* back_normal) {
    glm::dvec3 s = shoulder_of(h), reach_dir = unit_or(horizontal(point - s), {1, 0, 0});
    if (back_normal) return goal_of(point - s, *back_normal, 0.5);
    // Between the two (within 10 cm of 15 cm below the shoulder) the hand turns smoothly: half a
    // turn about the bisector of fingers-forward and fingers-down swaps the two goals (a switch
    // at once moved the palm's offset, and the wrist with it, by 10 cm in a frame: her hand
    // sliding down his arm in the closed hold).
    const double high = smoothstep((point.y - (s.y - 25)) / 20);
    const glm::dquat turn = glm::angleAxis(kPi * (1 - high), glm::normalize(reach_dir - kUp));
    return goal_of(turn * reach_dir, turn * -kUp, 0.5);
}

// A hand on a body point lets go when the point is out of reach: 1 within the comfortable reach,
// 0 beyond it by kLetGoBand, smoothly; *wrist is brought within the reach meanwhile.
double let_go_weight(const Hand& h, glm::dvec3* wrist) {
    const glm::dvec3 s = shoulder_of(h), d = *wrist - s;
    const double len = glm::length(d), reach = comfortable_reach(h);
    if (len <= reach) return 1.0;
    *wrist = s + d * (reach / len);
    return smoothstep((reach + kLetGoBand - len) / kLetGoBand);
}

// How firmly a hand holds its body point this frame: toward `wanted` by at most kLetGoSpeed (the
// partners' distance changes with every step: the hand lets go and takes hold smoothly).
double let_go(Hand& h, double wanted, double frame_time) {
    if (h.hold_frame == h.frame - 1) wanted = std::clamp(wanted, h.hold - kLetGoSpeed * frame_time, h.hold + kLetGoSpeed * frame_time);
    h.hold = wanted, h.hold_frame = h.frame;
    return wanted;
}

// The closed hold's hand on his shoulder: on his shoulder when she reaches it, else as little
// down his upper arm (shoulder -> elbow) as brings it within her reach (the wrist ends about
// `slack` nearer her shoulder than the palm), else the point of his upper arm nearest her. A
// dancer further from her partner rests her hand on his arm, she does not reach for his shoulder.
glm::dvec3 slide_down_arm(const glm::dvec3& top, const glm::dvec3& elbow, const glm::dvec3& shoulder, double reach) {
    const glm::dvec3 along = elbow - top, from = top - shoulder;
    const double a = glm::dot(along, along);
    if (glm::dot(from, from) <= reach * reach || a < 1e-9) return top;
    // |from + s along| = reach: the first s in [0, 1]; none: the nearest point.
    const double b = glm::dot(from, along), c = glm::dot(from, from) - reach * reach, disc = b * b - a * c;
    double s = std::clamp(-b / a, 0.0, 1.0);
    if (disc >= 0) {
        const double first = (-b - std::sqrt(disc)) / a;
        if (first >= 0 && first <= 1) s = first;
    }
    return top + s * along;
}

// The closed hold's joined hands: at shoulder height, out to the side of his left shoulder by
// a third of his arm's length.
glm::dvec3 closed_contact(const Hand& hl, const Hand& hp) {
    glm::dvec3 sl = shoulder_of(hl), sp = shoulder_of(hp);
    glm::dvec3 across = unit_or(horizontal(sp - sl), {1, 0, 0});
    glm::dvec3 side = unit_or(off_axis(horizontal(sl - hl.pose->positions[size_t(hl.model.neck)]), across), glm::dvec3(0.0));
    glm::dvec3 c = 0.5 * (sl + sp) + side * (comfortable_reach(hl) / 3);
    c.y = 0.5 * (sl.y + sp.y);
    return c;
}

// Slerps frame f's shoulder, elbow (and hand) toward the IK solution by `weight`.
void blend_into(Hand& h, int f, const ArmIK& ik, double weight, HandsReport& report) {
    ++report.solved_arms;
    h.blend_frame = f, h.blend_weight = weight;
    report.short_of_target += !ik.reached;
    auto blend = [&](int joint, glm::dquat target) {
        glm::dquat& q = h.motion->rotation(f, joint);
        if (glm::dot(q, target) < 0) target = -target;  // the same hemisphere: slerp the short way
        if (weight >= 1) {
            q = target;
            return;
        }
        // Part-way into or out of a hold, where the animated and the solved rotations come to be
        // about half a turn apart, the short way between them changes sides from one frame to the
        // next and would swing the arm round: there the blend leans to the animation, all the way
        // at half a turn (so both sides meet), and less so as the weight nears 1.
        const double angle = 2 * std::acos(std::min(1.0, std::abs(glm::dot(q, target))));
        const double room = std::clamp((kPi - angle) / kBlendFlipMargin, 0.0, 1.0);
        const double w = weight * std::pow(room, 1 - weight);
        q = glm::normalize(glm::slerp(q, target, w));
    };
    blend(h.model.arm.shoulder, ik.shoulder);
    blend(h.model.arm.elbow, ik.elbow);
    if (ik.has_hand) blend(h.model.arm.wrist, ik.hand);
    if (ik.has_clavicle) blend(h.model.clavicle, ik.clavicle);
    // Where the elbow went, for the next frame's swivel.
    const Skeleton& sk = h.motion->skeleton;
    h.elbow_dir = unit_or(ik.parent_world * h.motion->rotation(f, h.model.arm.shoulder) * sk.joints[h.model.arm.elbow].offset, h.elbow_dir);
    h.elbow_frame = f;
}

// A joined pair at full weight, kept for the report's contact figures.
struct HeldPair {
    int leader_hand, partner_hand;  // indices into hands[]
    double along[2];                // the contact's place along each hand
    Grip grip;
};

// The report's elbow figures for one arm in frame f, from its local rotations.
void measure_elbow(const ArmModel& m, const Motion& motion, int f, HandsReport& r) {
    glm::dvec3 fore = motion.rotation(f, m.arm.elbow) * m.fore_axis;
    ++r.elbow_frames;
    static const double cos10 = std::cos(10 * kDeg), tan5 = std::tan(5 * kDeg);
    r.elbow_straight += glm::dot(fore, m.upper_axis) > cos10;  // bent less than 10 degrees
    if (glm::length(m.hinge) < 0.5) return;
    glm::dvec3 rest = unit_or(off_axis(m.fore_axis, m.hinge), m.upper_axis);
    // Bent by less than -5 degrees about the hinge: atan2(y, x) < -5 deg.
    double y = glm::dot(glm::cross(rest, fore), m.hinge), x = glm::dot(rest, fore);
    r.elbow_backwards += y < 0 && (x <= 0 || y < -tan5 * x);
    r.elbow_off_hinge += std::abs(glm::dot(fore, m.hinge)) > std::sin(45 * kDeg);
}

// The joints whose world pose ik.hands reads (the arms, the torso frame's, the targets) and
// their ancestors, in the skeleton's order (parents first).
struct PoseJoints {
    std::vector<char> needed;
    std::vector<int> order;
    // Adds j and its ancestors; true when one was new.
    bool add(const Skeleton& s, int j) {
        needed.resize(s.joints.size(), 0);
        bool added = false;
        for (; j >= 0 && !needed[size_t(j)]; j = s.joints[size_t(j)].parent) needed[size_t(j)] = 1, added = true;
        if (added) {
            order.clear();
            for (size_t k = 0; k < needed.size(); ++k)
                if (needed[k]) order.push_back(int(k));
        }
        return added;
    }
};

// Forward kinematics of frame f into `w`'s buffers, for the joints in `use` only
// (Motion::world_pose allocates two vectors, copies the frame and does every finger and toe:
// half of ik.hands' time on a 3-minute duet).
void world_pose_into(const Motion& m, int f, const PoseJoints& use, WorldPose& w) {
    const auto& joints = m.skeleton.joints;
    w.positions.resize(joints.size());
    w.orientations.resize(joints.size());
    const glm::dquat* q = &m.rotation(f, 0);
    for (int jj : use.order) {
        size_t j = size_t(jj);
        int p = joints[j].parent;
        if (p < 0) {
            w.positions[j] = joints[j].offset + m.root_positions[size_t(f)];
            w.orientations[j] = q[j];
        } else {
            w.positions[j] = w.positions[size_t(p)] + w.orientations[size_t(p)] * joints[j].offset;
            w.orientations[j] = w.orientations[size_t(p)] * q[j];
        }
    }
}

// After the IK changed an arm in frame f: its joints again (clavicle, shoulder, elbow, wrist),
// from their parents in `w`.
void refresh_arm(const Motion& m, int f, const ArmModel& a, WorldPose& w) {
    const auto& joints = m.skeleton.joints;
    for (int j : {a.clavicle, a.arm.shoulder, a.arm.elbow, a.arm.wrist}) {
        if (j < 0) continue;
        int p = joints[size_t(j)].parent;
        w.positions[size_t(j)] = w.positions[size_t(p)] + w.orientations[size_t(p)] * joints[size_t(j)].offset;
        w.orientations[size_t(j)] = w.orientations[size_t(p)] * m.rotation(f, j);
    }
}

// What an arm must keep clear of: a dancer's head (a ball) and trunk (a capsule hips -> neck).
struct Body {
    int head = -1, neck = -1, hips = 0;
    glm::dvec3 head_centre{0.0};  // in the head joint's frame: halfway up its end site
};
Body body_of(const Skeleton& s) {
    Body b;
    b.head = find_joint(s, JointRole::Head);
    b.neck = find_joint(s, JointRole::Neck);
    b.hips = std::max(0, find_joint(s, JointRole::Hips));
    for (JointRole top : {JointRole::Chest, JointRole::Spine})  // no neck: the trunk ends lower
        if (b.neck < 0) b.neck = find_joint(s, top);
    if (b.neck < 0) b.neck = b.hips;
    if (b.head >= 0 && s.joints[size_t(b.head)].has_end_site) b.head_centre = 0.5 * s.joints[size_t(b.head)].end_site;
    return b;
}

// The centre of a dancer's head (its joint when the skeleton has no end site there).
glm::dvec3 head_point(const Body& b, const WorldPose& w) {
    return w.positions[size_t(b.head)] + w.orientations[size_t(b.head)] * b.head_centre;
}

// The turn at the shoulder s that moves an arm (elbow e, wrist w) so that its wrist goes toward
// w + push (the shortest arc: the wrist keeps its distance from the shoulder) and then, about
// the shoulder-wrist line, its elbow toward e + elbow_push.
glm::dquat arm_turn(const glm::dvec3& s, const glm::dvec3& e, const glm::dvec3& w, const glm::dvec3& push,
                    const glm::dvec3& elbow_push) {
    const glm::dquat first = aim_rotation(w - s, w + push - s);
    const glm::dvec3 axis = unit_or(first * (w - s), glm::dvec3(0.0)), from = off_axis(first * (e - s), axis);
    const double r = glm::length(from);
    if (r < 1e-6) return first;
    // The elbow push's share along the elbow's circle, as an angle (a push straight through the
    // line turns the elbow by none, not half a turn either way); at most a quarter turn.
    const double along = glm::dot(elbow_push, glm::cross(axis, from / r));
    const double angle = std::clamp(along / std::max(r, kFreeElbowRadius), -kPi / 2, kPi / 2);
    return glm::normalize(glm::angleAxis(angle, axis) * first);
}

// Rotation `from` turned toward `to` by at most `step` radians.
glm::dquat turn_toward(const glm::dquat& from, glm::dquat to, double step) {
    if (glm::dot(from, to) < 0) to = -to;
    const double angle = 2 * std::acos(std::min(1.0, glm::dot(from, to)));
    return angle <= step ? to : glm::normalize(glm::slerp(from, to, step / angle));
}

// How a joined arm's solved forearm must move its wrist to keep out of the other dancer's
// trunk (clearance.h; as a free arm's push, without its soft cap or pace: the contact's own
// pace, kMaxContactSpeed, keeps it from jumping).
glm::dvec3 forearm_push(const ArmIK& ik, const Hand& h) {
    const Capsule trunk{h.other_trunk[0], h.other_trunk[1], kTrunkRadius};
    const glm::dvec3 away = unit_or(horizontal(shoulder_of(h) - h.other_trunk[0]), {1, 0, 0});
    return wrist_push(ik.elbow_at, ik.wrist, trunk, kFreeKeep, kFreeSoft, away);
}

// `from` moved toward `to` by at most `step`.
glm::dvec3 step_toward(const glm::dvec3& from, const glm::dvec3& to, double step) {
    const glm::dvec3 d = to - from;
    const double len = glm::length(d);
    return len <= step ? to : from + d * (step / len);
}

// An arm not held at full weight (free, or blending into or out of a hold) kept out of the
// other dancer's trunk and head (clearance.h). The arm turns as a whole at the shoulder, its
// elbow as animated: first so that its wrist takes its push (the shortest arc), then about the
// shoulder-wrist line so that the elbow takes its own. No bend changes, so no elbow bends the
// wrong way or leaves its hinge, and a straight arm has no swivel to flip. No intrusion, no
// change; the pushes grow from nothing and change at most kFreePushSpeed, so the arm never
// pops; `share` (1 - the weight it was blended toward a hold with) fades it into a hold.
// Frame f's arm in `pose` (as blended) moves, and the pose with it.
void clear_free_arm(Hand& h, int f, double share, const Body& other, const WorldPose& other_pose, WorldPose& pose) {
    const ArmModel& m = h.model;
    const auto& p = pose.positions;
    const glm::dvec3 s = p[m.arm.shoulder], e0 = p[m.arm.elbow], w0 = p[m.arm.wrist];
    const glm::dvec3 t0 = other_pose.positions[size_t(other.hips)], t1 = other_pose.positions[size_t(other.neck)];
    const glm::dvec3 away = unit_or(horizontal(s - t0), {1, 0, 0});
    const Capsule trunk{t0, t1, kTrunkRadius};
    const bool has_head = other.head >= 0;
    const glm::dvec3 c = has_head ? head_point(other, other_pose) : t1;
    const Capsule head{c, c, kHeadRadius};
    const glm::dvec3 side = unit_or(horizontal(s - c), away);
    // The pushes of the arm as it is, then again of the arm as turned (a turn at the shoulder
    // moves the forearm's nearest point less than the wrist): a few rounds bring it out.
    glm::dvec3 push(0.0), elbow_push(0.0), e = e0, w = w0;
    for (int round = 0; round < kFreeRounds; ++round) {
        glm::dvec3 dw = wrist_push(e, w, trunk, kFreeKeep, kFreeSoft, away), de = point_push(e, trunk, kFreeKeep, kFreeSoft, away);
        if (has_head) dw += wrist_push(e, w, head, kFreeKeep, kFreeSoft, side), de += point_push(e, head, kFreeKeep, kFreeSoft, side);
        if (glm::dot(dw, dw) + glm::dot(de, de) < 1e-12) break;
        push += dw, elbow_push += de;
        const glm::dquat turn = arm_turn(s, e0, w0, soft_cap(push, kFreeMostPush), soft_cap(elbow_push, kFreeMostPush));
        e = s + turn * (e0 - s), w = s + turn * (w0 - s);
    }
    // The pushes change at most kFreePushSpeed from the last frame's (an arm the example sweeps
    // through the other is pushed out over a few frames, and let back as slowly).
    const double step = kFreePushSpeed * h.motion->frame_time;
    const bool continuing = h.free_frame == f - 1;
    push = step_toward(continuing ? h.free_push[0] : glm::dvec3(0.0), soft_cap(push, kFreeMostPush), step);
    elbow_push = step_toward(continuing ? h.free_push[1] : glm::dvec3(0.0), soft_cap(elbow_push, kFreeMostPush), step);
    h.free_push[0] = push, h.free_push[1] = elbow_push, h.free_frame = f;
    // And the turn itself (in the shoulder's parent's frame, which moves with the body) changes
    // at most kFreeTurnSpeed: near the shoulder a wrist's push is a large turn.
    const int parent = h.motion->skeleton.joints[size_t(m.arm.shoulder)].parent;
    const glm::dquat parent_world = parent >= 0 ? pose.orientations[size_t(parent)] : glm::dquat(1, 0, 0, 0);
    glm::dquat local = glm::normalize(glm::inverse(parent_world) * arm_turn(s, e0, w0, push, elbow_push) * parent_world);
    if (continuing) local = turn_toward(h.free_turn, local, kFreeTurnSpeed * h.motion->frame_time);
    h.free_turn = local;
    if (std::abs(local.w) > 1 - 1e-12) return;
    glm::dquat& now = h.motion->rotation(f, m.arm.shoulder);
    const glm::dquat q = glm::normalize(local * now);
    now = share >= 1 ? q : glm::normalize(glm::slerp(now, glm::dot(now, q) < 0 ? -q : q, share));
    refresh_arm(*h.motion, f, m, pose);
    if (h.elbow_frame == f) h.elbow_dir = unit_or(pose.positions[m.arm.elbow] - s, h.elbow_dir);
}

// Where a joined pair's contact rises to over a turning dancer: above its head's top (a
// kHeadRadius ball) by kLiftAbove, kLiftToward toward the other dancer's neck.
glm::dvec3 over_head(const Body& turner, const WorldPose& tp, const Body& other, const WorldPose& op) {
    const glm::dvec3 c = head_point(turner, tp);
    const glm::dvec3 toward = unit_or(horizontal(op.positions[size_t(other.neck)] - c), glm::dvec3(0.0));
    return c + glm::dvec3(0, kHeadRadius + kLiftAbove, 0) + kLiftToward * toward;
}

// A hand's weight as one end of a joined pair (palm or cup, toward the other's facing hand) at t.
double joined_weight(const std::vector<HandSpan>& spans, double t, double blend) {
    const HandSpan* s = span_at(spans, t, blend);
    if (!s || s->grip == Grip::Closed || !(s->target.empty() || s->target == "Opposite")) return 0;
    return ik_weight(spans, t, blend);
}

// The closest distance between segments [p0, p1] and [q0, q1].
double segment_distance(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& q0, const glm::dvec3& q1) {
    return capsule_distance(p0, p1, {q0, q1, 0});
}

// The report's clearance figures for one frame: does an arm segment (upper arm, forearm) come
// within kClearance of the other dancer's head or trunk, or a forearm of its own trunk? Arms
// holding a body point (the closed hold's back and shoulder, a named target) do not count.
void measure_clearance(const Hand (&hands)[4], const Body (&bodies)[2], const WorldPose (&pose)[2], HandsReport& r) {
    bool head = false, other_trunk = false, own_trunk = false;
    for (int i = 0; i < 4; ++i) {
        const Hand& h = hands[i];
        if (!h.has_model || (h.active && !h.target.opposite)) continue;
        const auto& p = pose[i / 2].positions;
        const glm::dvec3 s = p[h.model.arm.shoulder], e = p[h.model.arm.elbow], w = p[h.model.arm.wrist];
        const Body& ob = bodies[1 - i / 2];
        const WorldPose& o = pose[1 - i / 2];
        const double arm = h.model.upper_length + h.model.lower_length;
        glm::dvec3 c = ob.head >= 0 ? head_point(ob, o) : s;
        if (ob.head >= 0 && glm::length(c - s) < arm + kHeadRadius + kClearance) {  // else out of the arm's reach
            double d = std::min(segment_distance(s, e, c, c), segment_distance(e, w, c, c)) - kHeadRadius;
            head |= d < kClearance;
        }
        glm::dvec3 t0 = o.positions[ob.hips], t1 = o.positions[ob.neck];
        double d = std::min(segment_distance(s, e, t0, t1), segment_distance(e, w, t0, t1)) - kTrunkRadius;
        other_trunk |= d < kClearance;
        const Body& mb = bodies[i / 2];
        own_trunk |= segment_distance(e, w, p[mb.hips], p[mb.neck]) - kTrunkRadius < kClearance;
    }
    r.near_head_frames += head;
    r.near_other_trunk_frames += other_trunk;
    r.near_own_trunk_frames += own_trunk;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    size_t k = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
    return v[k];
}

} // namespace

ArmJoints find_arm(const Skeleton& s, Side side, const std::string& who) {
    ArmJoints a;
    try {
        a.wrist = require_joint(s, side == Side::Left ? JointRole::LeftWrist : JointRole::RightWrist, who);
    } catch (const Error& e) {
        throw Error(std::string("ik: ") + e.what());
    }
    a.elbow = s.joints[a.wrist].parent;
    a.shoulder = a.elbow >= 0 ? s.joints[a.elbow].parent : -1;
    if (a.shoulder < 0)
        throw Error("ik: the " + who + "'s joint " + s.joints[a.wrist].name +
                    " needs an elbow and a shoulder above it (expected shoulder -> elbow -> wrist)");
    return a;
}

PlanKeys keys_from_plan(const DancePlan& plan, const Song* song) {
    PlanKeys k;
    const BeatClock clock(song, &plan);
    const size_t n = plan.beats.size();
    auto step_of = [&](size_t i, bool leader) -> const PlanStep* {
        if (i >= n) return nullptr;
        const PlanBeat& b = plan.beats[i];
        return leader ? (b.leader ? &*b.leader : nullptr) : (b.partner ? &*b.partner : nullptr);
    };
    for (size_t i = 0; i < n; ++i) {
        const PlanBeat& b = plan.beats[i];
        double t0 = clock.time(b);
        double t1 = i + 1 < n ? clock.time(plan.beats[i + 1]) : clock.time(double(b.song_beat + 1));
        for (bool leader : {true, false}) {
            const PlanStep* step = i > 0 ? held_through_pause(step_of(i - 1, leader), step_of(i, leader), step_of(i + 1, leader))
                                         : step_of(i, leader);
            add_steps(leader ? k.leader.hand : k.partner.hand, step, t0, t1);
        }
    }
    return k;
}

PlanKeys closed_keys(double duration) {
    PlanKeys k;
    // From well before the start to well after the end: full weight on every frame.
    const double pad = 10;
    add_span(k.leader.hand[0], -pad, duration + pad, "Opposite");
    add_span(k.partner.hand[1], -pad, duration + pad, "Opposite");
    add_span(k.partner.hand[0], -pad, duration + pad, "Shoulder");
    add_span(k.leader.hand[1], -pad, duration + pad, "Hip");
    return k;
}

glm::dvec3 HandModel::palm(double along) const { return along * length * axis + kHalfPalm * palm_normal; }

HandModel hand_model(const Skeleton& s, const ArmJoints& arm) {
    HandModel h;
    auto is_thumb = [&](int j) {
        std::string n = s.joints[size_t(j)].name;
        for (char& c : n) c = char(std::tolower(static_cast<unsigned char>(c)));
        return n.find("thumb") != std::string::npos;
    };
    auto first_child = [&](int j) {
        int found = -1;
        for (size_t k = size_t(j) + 1; k < s.joints.size(); ++k)
            if (s.joints[k].parent == j && (found < 0 || (is_thumb(found) && !is_thumb(int(k))))) found = int(k);
        return found;
    };
    // Along the fingers' chain to its End Site.
    int j = arm.wrist, child = first_child(j);
    double forearm = glm::length(s.joints[size_t(arm.wrist)].offset);
    if (child >= 0) h.axis = glm::normalize(s.joints[size_t(child)].offset);
    else if (s.joints[size_t(j)].has_end_site) h.axis = glm::normalize(s.joints[size_t(j)].end_site);
    else h.axis = unit_or(s.joints[size_t(arm.wrist)].offset, {1, 0, 0});
    while (child >= 0) {
        h.length += glm::length(s.joints[size_t(child)].offset);
        j = child;
        child = first_child(j);
    }
    if (s.joints[size_t(j)].has_end_site) h.length += glm::length(s.joints[size_t(j)].end_site);
    if (!(h.length > 0)) h.length = 0.4 * forearm;
    // The palm faces down at rest for arms held out, toward the body for arms that hang.
    std::vector<glm::dvec3> rest = rest_positions(s);
    int hips = std::max(0, find_joint(s, JointRole::Hips));
    glm::dvec3 inward = unit_or(horizontal(rest[size_t(hips)] - rest[size_t(arm.wrist)]), glm::dvec3(0.0));
    h.palm_normal = unit_or(off_axis(glm::dvec3(0, -1, 0) + inward, h.axis), unit_or(off_axis({0, 0, 1}, h.axis), {0, 1, 0}));
    return h;
}

HandsReport join_hands(Motion& leader, Motion& partner, const PlanKeys& keys, const HandsOptions& o) {
    if (!(leader.frame_time > 0) || std::abs(leader.frame_time - partner.frame_time) > 1e-9)
        throw Error("ik.hands: the leader and the partner need the same frame time (got " +
                    std::to_string(leader.frame_time) + " s and " + std::to_string(partner.frame_time) + " s)");
    if (!(o.blend >= 0) || !std::isfinite(o.blend))
        throw Error("ik.hands: blend must be a number of seconds >= 0 (got " + std::to_string(o.blend) + ")");
    HandsReport report;
    report.frames = std::min(leader.frames(), partner.frames());

    // hands[0..1]: leader left/right, hands[2..3]: partner left/right.
    Hand hands[4];
    Motion* motions[2] = {&leader, &partner};
    const DancerKeys* dk[2] = {&keys.leader, &keys.partner};
    const char* who[2] = {"leader", "partner"};
    // The hand each one faces: leader left (0) <-> partner right (3), leader right (1) <-> partner left (2).
    const int facing[4] = {3, 2, 1, 0};
    for (int i = 0; i < 4; ++i) {
        Hand& h = hands[i];
        h.motion = motions[i / 2];
        h.leader = i < 2;
        h.spans = &dk[i / 2]->hand[i % 2];
    }
    for (int i = 0; i < 4; ++i) {
        // An arm under IK and both ends of a possible joined pair need their arm joints (an error
        // names what is missing); the others are only measured when they have an arm.
        bool needed = !hands[i].spans->empty() || !hands[facing[i]].spans->empty();
        try {
            hands[i].model = arm_model(*hands[i].motion, Side(i % 2), who[i / 2]);
            hands[i].has_model = true;
        } catch (const Error&) {
            if (needed) throw;
        }
    }

    std::vector<double> held_wrists;
    int palms_facing = 0, contact_ok = 0;
    std::vector<HeldPair> held;
    WorldPose pose[2];
    PoseJoints use[2];
    for (int i = 0; i < 4; ++i) {
        const Hand& h = hands[i];
        if (!h.has_model) continue;
        const Skeleton& s = h.motion->skeleton;
        for (int j : {h.model.arm.wrist, h.model.neck, h.model.hips}) use[i / 2].add(s, j);
    }
    for (int d = 0; d < 2; ++d) use[d].add(motions[d]->skeleton, 0);
    Body bodies[2];
    for (int d = 0; d < 2; ++d) {
        bodies[d] = body_of(motions[d]->skeleton);
        for (int j : {bodies[d].head, bodies[d].neck, bodies[d].hips}) use[d].add(motions[d]->skeleton, j);
    }
    std::vector<double> turning[2] = {turn_weights(leader), turn_weights(partner)};
    // Turns under the arm: each pair's lift toward each dancer's head, per frame ([pair][dancer];
    // pair 0 = leader left + partner right, 1 = leader right + partner left).
    std::vector<double> lift[2][2];
    for (int k = 0; o.turns && k < 2; ++k) {
        std::vector<double> weight(size_t(report.frames));
        for (int f = 0; f < report.frames; ++f) {
            double t = f * leader.frame_time;
            weight[size_t(f)] = std::max(joined_weight(*hands[k].spans, t, o.blend), joined_weight(*hands[3 - k].spans, t, o.blend));
        }
        for (int d = 0; d < 2; ++d)
            if (bodies[d].head >= 0) lift[k][d] = turn_lift(turning[d], weight, leader.frame_time, kLiftRamp, kLiftSettle);
    }
    for (int f = 0; f < report.frames; ++f) {
        double t = f * leader.frame_time;
        world_pose_into(leader, f, use[0], pose[0]);  // both forward passes first
        world_pose_into(partner, f, use[1], pose[1]);
        bool any_active = false;
        for (int i = 0; i < 4; ++i) {
            Hand& h = hands[i];
            h.pose = &pose[i / 2];
            if (h.has_model) {
                const Body& ob = bodies[1 - i / 2];
                h.other_trunk[0] = pose[1 - i / 2].positions[size_t(ob.hips)];
                h.other_trunk[1] = pose[1 - i / 2].positions[size_t(ob.neck)];
            }
            h.frame = f;
            if (h.has_model && h.elbow_frame != f - 1) {  // not solved last frame: as animated
                const auto& q = h.pose->positions;
                h.elbow_dir = unit_or(q[h.model.arm.elbow] - q[h.model.arm.shoulder], glm::dvec3(0, -1, 0));
            }
            h.active = false;
            const HandSpan* span = span_at(*h.spans, t, o.blend);
            h.weight = span ? ik_weight(*h.spans, t, o.blend) : 0.0;
            if (span) {
                const Skeleton& other_skel = motions[1 - i / 2]->skeleton;
                if (span != h.resolved) {  // names are looked up once per span
                    h.target = resolve(span->target, span->grip, other_skel, Side(i % 2), h.leader, who[1 - i / 2]);
                    int other = 1 - i / 2;
                    if (h.target.joint >= 0 && use[other].add(other_skel, h.target.joint))
                        world_pose_into(*motions[other], f, use[other], pose[other]);  // a joint not done yet
                }
                h.resolved = span;
                h.active = h.weight > 0;
                any_active |= h.active;
            }
        }
        held.clear();
        bool done[4] = {false, false, false, false};
        for (int i = 0; i < 4; ++i) {
            Hand& h = hands[i];
            if (!h.active || done[i]) continue;
            Hand& g = hands[facing[i]];
            const WorldPose& other_pose = pose[1 - i / 2];
            done[i] = true;
            if (!h.target.opposite) {
                glm::dvec3 point = other_pose.positions[h.target.joint], back_normal;
                if (h.target.slide_to >= 0)
                    point = slide_down_arm(point, other_pose.positions[h.target.slide_to], shoulder_of(h),
                                           comfortable_reach(h) + 0.4 * h.model.hand.length);
                if (h.target.back) {  // behind her chest, at shoulder-blade height
                    back_normal = unit_or(horizontal(pose[i / 2].positions[h.model.neck] - point), {1, 0, 0});
                    point -= kBackDepth * back_normal;
                }
                HandGoal goal = point_goal(h, point, h.target.back ? &back_normal : nullptr);
                glm::dvec3 wrist = o.contact ? point - goal.palm_offset(h.model.hand) : point;
                // A body point out of reach (the partners apart): the hand lets go, over
                // kLetGoBand cm beyond its reach, instead of an arm locked straight short of it.
                const double w = h.weight * let_go(h, let_go_weight(h, &wrist), leader.frame_time);
                if (w > 0) blend_into(h, f, solve_hand(h, wrist, o.contact ? &goal : nullptr, w, o), w, report);
                continue;
            }
            glm::dvec3 mine = h.pose->positions[h.model.arm.wrist], theirs = other_pose.positions[g.model.arm.wrist];
            bool joined = !g.active || g.target.opposite;
            if (!joined) {  // the facing hand is busy elsewhere: meet its wrist as animated
                HandGoal goal = point_goal(h, theirs, nullptr);
                glm::dvec3 wrist = o.contact ? theirs - goal.palm_offset(h.model.hand) : theirs;
                blend_into(h, f, solve_hand(h, wrist, o.contact ? &goal : nullptr, h.weight, o), h.weight, report);
                continue;
            }
            // A joined pair: both palms to one contact point, with the pair's weight.
            done[facing[i]] = true;
            Hand& hl = h.leader ? h : g;
            Hand& hp = h.leader ? g : h;
            double w = std::max(h.weight, g.active ? g.weight : 0.0);
            Grip grip = h.target.grip;
            glm::dvec3 contact = 0.5 * (mine + theirs);
            if (grip == Grip::Closed) contact = closed_contact(hl, hp);
            // A dancer turning under the arm: the contact rises over its head (turn_lift.h).
            double turner_lift[2] = {0, 0};
            if (grip != Grip::Closed) {
                const int k = int(&hl - hands);
                glm::dvec3 over(0.0);
                for (int d = 0; d < 2; ++d)
                    if (!lift[k][d].empty() && lift[k][d][size_t(f)] > 0) {
                        turner_lift[d] = lift[k][d][size_t(f)];
                        over += turner_lift[d] * over_head(bodies[d], pose[d], bodies[1 - d], pose[1 - d]);
                    }
                const double most = std::max(turner_lift[0], turner_lift[1]);
                // The lift smoothed (turn_lift.h): its schedule's, the head's own (a spinning
                // turner's head circles its axis) and a changing turner's accelerations.
                glm::dvec3 raise(0.0);
                if (most > 0) raise = lifted_contact(contact, over / (turner_lift[0] + turner_lift[1]), most) - contact;
                contact += hl.lift.follow(raise, f, leader.frame_time);
            }
            // Neither arm reaches through a body (the contact out of both trunks).
            const glm::dvec3 trunks[2][2] = {{hp.other_trunk[0], hp.other_trunk[1]}, {hl.other_trunk[0], hl.other_trunk[1]}};
            if (grip != Grip::Closed && o.clear_bodies) contact = clear_of_trunks(contact, trunks, w);
            // Joined hands move with the dancers, not with a wrist the example swings round in a
            // turn or a pass: the contact point moves at most kMaxContactSpeed from its last frame.
            if (hl.contact_frame == f - 1) {
                const glm::dvec3 d = contact - hl.contact;
                const double step = glm::length(d), max_step = kMaxContactSpeed * leader.frame_time;
                if (step > max_step) contact = hl.contact + d * (max_step / step);
            }
            HandGoal goal[2];
            glm::dvec3 off[2] = {glm::dvec3(0.0), glm::dvec3(0.0)};
            // Two rounds: the goals (fingers toward the other) depend a little on the contact.
            // (A third after the clavicles leaned.)
            glm::dquat clavicle[2];
            bool leaned[2] = {false, false};
            for (int round = 0; round < 3; ++round) {
                if (round == 2) {
                    if (!o.lean) break;
                    double need = glm::length(shoulder_of(hl) + off[0] - shoulder_of(hp) - off[1]) -
                                  kLeanFrom * (comfortable_reach(hl) + comfortable_reach(hp));
                    if (!(need > 0)) break;
                    leaned[0] = lean_clavicle(hl, pose[0], contact, need / 2, &clavicle[0]);
                    leaned[1] = lean_clavicle(hp, pose[1], contact, need / 2, &clavicle[1]);
                }
                joined_goals(grip, contact, shoulder_of(hl), shoulder_of(hp), goal);
                steady_fingers(hl, goal[0], leader.frame_time), steady_fingers(hp, goal[1], leader.frame_time);
                if (o.contact) off[0] = goal[0].palm_offset(hl.model.hand), off[1] = goal[1].palm_offset(hp.model.hand);
                double inner_l = o.limits ? folded_reach(hl) : 0, inner_p = o.limits ? folded_reach(hp) : 0;
                contact = reachable_point(contact, {shoulder_of(hl) + off[0], inner_l, comfortable_reach(hl)},
                                          {shoulder_of(hp) + off[1], inner_p, comfortable_reach(hp)});
            }
            hl.finger_axis = goal[0].axis, hp.finger_axis = goal[1].axis;
            hl.finger_frame = hp.finger_frame = f;
            const HandGoal* gl = o.contact ? &goal[0] : nullptr;
            const HandGoal* gp = o.contact ? &goal[1] : nullptr;
            ArmIK il = solve_hand(hl, contact - off[0], gl, w, o), ip = solve_hand(hp, contact - off[1], gp, w, o);
            // No point within both reaches (shoulders too far apart): one falls short, the other
            // meets its palm where it ended.
            if (!il.reached || !ip.reached) {
                double short_l = glm::length(il.wrist - (contact - off[0])), short_p = glm::length(ip.wrist - (contact - off[1]));
                if (short_l >= short_p) ip = solve_hand(hp, il.wrist + off[0] - off[1], gp, w, o);
                else il = solve_hand(hl, ip.wrist + off[1] - off[0], gl, w, o);
            }
            // A forearm through the other's trunk (the contact clear of both trunks, the elbow
            // clear of the other's, the segment between them not): the contact moves out by
            // the forearms' pushes (clearance.h) and both arms are solved again.
            if (grip != Grip::Closed && o.clear_bodies) {
                const glm::dvec3 push = forearm_push(il, hl) + forearm_push(ip, hp);
                if (glm::dot(push, push) > 1e-12) {
                    contact += w * push;
                    il = solve_hand(hl, contact - off[0], gl, w, o), ip = solve_hand(hp, contact - off[1], gp, w, o);
                }
            }
            if (leaned[0]) il.clavicle = clavicle[0], il.has_clavicle = true;
            if (leaned[1]) ip.clavicle = clavicle[1], ip.has_clavicle = true;
            hl.contact = contact, hl.contact_frame = f;
            blend_into(hl, f, il, w, report);
            blend_into(hp, f, ip, w, report);
            if (w >= 1) held.push_back({int(&hl - hands), int(&hp - hands), {goal[0].along, goal[1].along}, grip});
        }
        // The poses as they now are (only the arms changed).
        for (int i = 0; i < 4; ++i)
            if (hands[i].has_model) refresh_arm(*hands[i].motion, f, hands[i].model, pose[i / 2]);
        // Arms not held at full weight out of the other dancer's body (a hand on a body point
        // is where the hold puts it).
        for (int i = 0; o.clear_bodies && i < 4; ++i) {
            Hand& h = hands[i];
            const double free = h.blend_frame == f ? 1 - h.blend_weight : 1;
            if (h.has_model && free > 0 && !(h.active && !h.target.opposite))
                clear_free_arm(h, f, free, bodies[1 - i / 2], pose[1 - i / 2], pose[i / 2]);
        }
        for (int i = 0; i < 4; ++i)
            if (hands[i].has_model) measure_elbow(hands[i].model, *hands[i].motion, f, report);
        measure_clearance(hands, bodies, pose, report);
        if (!any_active || held.empty()) continue;
        const WorldPose &a = pose[0], &b = pose[1];
        ++report.held_frames;
        double closest = INFINITY;
        for (int l : {0, 1})
            for (int p : {2, 3})
                if (hands[l].has_model && hands[p].has_model)
                    closest = std::min(closest, glm::length(a.positions[hands[l].model.arm.wrist] - b.positions[hands[p].model.arm.wrist]));
        held_wrists.push_back(closest);
        for (const HeldPair& hp : held) {
            const ArmModel& ml = hands[hp.leader_hand].model;
            const ArmModel& mp = hands[hp.partner_hand].model;
            glm::dquat ql = a.orientations[ml.arm.wrist], qp = b.orientations[mp.arm.wrist];
            glm::dvec3 palm_l = a.positions[ml.arm.wrist] + ql * ml.hand.palm(hp.along[0]);
            glm::dvec3 palm_p = b.positions[mp.arm.wrist] + qp * mp.hand.palm(hp.along[1]);
            double gap = glm::length(palm_l - palm_p);
            double facing_angle = std::acos(std::clamp(glm::dot(ql * ml.hand.palm_normal, qp * mp.hand.palm_normal), -1.0, 1.0));
            ++report.held_pairs;
            palms_facing += facing_angle >= 150 * kDeg;
            contact_ok += gap <= 2.0;
            report.worst_joined_gap = std::max(report.worst_joined_gap, gap);
            // In a turn: are the held hands above the turner's head?
            int turner = turning[0][size_t(f)] >= turning[1][size_t(f)] ? 0 : 1;
            const Body& tb = bodies[turner];
            if (hp.grip != Grip::Closed && turning[turner][size_t(f)] >= 1 && tb.head >= 0) {
                const WorldPose& tp = pose[turner];
                double top = head_point(tb, tp).y + kHeadRadius;
                ++report.turn_held_pairs;
                report.turn_over_head += 0.5 * (palm_l.y + palm_p.y) > top;
            }
        }
    }
    report.held_wrist_median = median(std::move(held_wrists));
    if (report.held_pairs > 0) {
        report.palms_facing = double(palms_facing) / report.held_pairs;
        report.contact_within_2cm = double(contact_ok) / report.held_pairs;
    }
    return report;
}

PopReport measure_popping(const Motion& m, const std::vector<double>& switches, double window) {
    PopReport r;
    r.switches = int(switches.size());
    std::vector<int> joints;
    for (Side s : {Side::Left, Side::Right}) {
        ArmJoints a = find_arm(m.skeleton, s, "dancer");
        joints.push_back(a.elbow);
        joints.push_back(a.wrist);
    }
    std::vector<double> motion;
    WorldPose prev = m.world_pose(0);
    const double near = window / 2 + 1.5 * m.frame_time;
    for (int f = 1; f < m.frames(); ++f) {
        WorldPose cur = m.world_pose(f);
        double t = (f - 0.5) * m.frame_time;  // the step between frames f-1 and f
        bool at_switch = std::any_of(switches.begin(), switches.end(), [&](double s) { return std::abs(t - s) <= near; });
        for (int j : joints) {
            double step = glm::length(cur.positions[j] - prev.positions[j]);
            motion.push_back(step);
            if (at_switch && step > r.worst_switch) r.worst_switch = step, r.worst_time = t;
        }
        prev = std::move(cur);
    }
    if (!motion.empty()) {
        size_t k = std::min(motion.size() - 1, size_t(0.99 * double(motion.size())));
        std::nth_element(motion.begin(), motion.begin() + std::ptrdiff_t(k), motion.end());
        r.p99 = motion[k];
    }
    return r;
}

} // namespace duet::ik
