// Joined hands from a danceplan (hands.h).
#include "hands.h"

#include "arm.h"

#include "duet/beat_clock.h"
#include "duet/error.h"
#include "duet/joints.h"
#include "duet/two_bone.h"

#include <algorithm>
#include <cmath>

namespace duet::ik {

namespace {

Side other(Side s) { return s == Side::Left ? Side::Right : Side::Left; }

// The thigh joint of a side (the hip a hand can rest on).
int find_hip(const Skeleton& s, Side side) { return find_joint(s, side == Side::Left ? JointRole::LeftThigh : JointRole::RightThigh); }

void add_steps(std::vector<HandSpan> (&hand)[2], const PlanStep* step, double t0, double t1) {
    if (!step || !step->ik.on()) return;
    IKHand h = step->ik.hand;
    if (h == IKHand::Both || h == IKHand::Left) add_span(hand[0], t0, t1, step->ik.target);
    if (h == IKHand::Both || h == IKHand::Right) add_span(hand[1], t0, t1, step->ik.target);
}

// Where a hand's target is on the other dancer, for the target's name.
struct Target {
    bool opposite = false;  // the other dancer's facing wrist (possibly a joined pair)
    int joint = -1;         // the other dancer's joint otherwise
};

Target resolve(const std::string& name, const Skeleton& other_skel, Side hand, const std::string& other_who) {
    Target t;
    Side facing = other(hand);
    if (name.empty() || name == "Opposite") {
        t.opposite = true;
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

struct Hand {
    Motion* motion = nullptr;
    const WorldPose* pose = nullptr;
    ArmJoints arm;
    const std::vector<HandSpan>* spans = nullptr;
    double weight = 0;
    Target target;
    glm::dvec3 aim{0.0};  // where this frame's solve goes
    bool active = false;
};

// The full IK solution of one arm toward `target`, as local rotations of shoulder and elbow.
struct ArmIK {
    glm::dquat shoulder{1, 0, 0, 0}, elbow{1, 0, 0, 0};
    glm::dvec3 wrist{0.0};  // where the wrist ends (the target when reached)
    bool reached = false;
};

ArmIK solve_hand(const Hand& h, const glm::dvec3& target, const HandsOptions& o) {
    const WorldPose& w = *h.pose;
    const Skeleton& sk = h.motion->skeleton;
    glm::dvec3 s = w.positions[h.arm.shoulder], e = w.positions[h.arm.elbow], wr = w.positions[h.arm.wrist];
    ArmProblem p;
    p.shoulder = s;
    p.target = target;
    p.upper = glm::length(e - s);
    p.lower = glm::length(wr - e);
    p.swivel = o.swivel;
    if (o.swivel_from_elbow) {
        p.swivel_from = SwivelFrom::Elbow;
        p.swivel_point = e;
    }
    ArmPose a = solve_arm(p);
    // Shortest arcs from the animated bones to the solved ones keep the animation's twist.
    glm::dquat ds = aim_rotation(e - s, a.elbow - s);
    glm::dquat shoulder_world = glm::normalize(ds * w.orientations[h.arm.shoulder]);
    glm::dquat de = aim_rotation(ds * (wr - e), a.wrist - a.elbow);
    glm::dquat elbow_world = glm::normalize(de * ds * w.orientations[h.arm.elbow]);
    int parent = sk.joints[h.arm.shoulder].parent;
    glm::dquat parent_world = parent >= 0 ? w.orientations[parent] : glm::dquat(1, 0, 0, 0);
    ArmIK r;
    r.shoulder = glm::normalize(glm::inverse(parent_world) * shoulder_world);
    r.elbow = glm::normalize(glm::inverse(shoulder_world) * elbow_world);
    r.wrist = a.wrist;
    r.reached = a.reached;
    return r;
}

// The point nearest `wanted` that both arms reach, by alternating projections onto the two
// balls of reach (convex: the iteration converges into their intersection when there is one).
glm::dvec3 reachable_contact(const Hand& a, const Hand& b, glm::dvec3 wanted) {
    auto ball = [](const Hand& h, glm::dvec3* centre) {
        const auto& p = h.pose->positions;
        *centre = p[h.arm.shoulder];
        double l1 = glm::length(p[h.arm.elbow] - p[h.arm.shoulder]), l2 = glm::length(p[h.arm.wrist] - p[h.arm.elbow]);
        return 0.9999 * (l1 + l2);
    };
    glm::dvec3 ca, cb;
    double ra = ball(a, &ca), rb = ball(b, &cb);
    auto project = [](glm::dvec3 x, const glm::dvec3& c, double r) {
        glm::dvec3 d = x - c;
        double len = glm::length(d);
        return len > r ? c + d * (r / len) : x;
    };
    for (int k = 0; k < 50; ++k) {
        if (glm::length(wanted - ca) <= ra && glm::length(wanted - cb) <= rb) break;
        wanted = project(project(wanted, ca, ra), cb, rb);
    }
    return wanted;
}

// Slerps frame f's shoulder and elbow toward the IK solution by `weight`.
void blend_into(Hand& h, int f, const ArmIK& ik, double weight, HandsReport& report) {
    ++report.solved_arms;
    report.short_of_target += !ik.reached;
    auto blend = [&](int joint, glm::dquat target) {
        glm::dquat& q = h.motion->rotation(f, joint);
        if (glm::dot(q, target) < 0) target = -target;  // the same hemisphere: slerp the short way
        q = weight >= 1 ? target : glm::normalize(glm::slerp(q, target, weight));
    };
    blend(h.arm.shoulder, ik.shoulder);
    blend(h.arm.elbow, ik.elbow);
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
    for (size_t i = 0; i < plan.beats.size(); ++i) {
        const PlanBeat& b = plan.beats[i];
        double t0 = clock.time(b);
        double t1 = i + 1 < plan.beats.size() ? clock.time(plan.beats[i + 1]) : clock.time(double(b.beat));
        add_steps(k.leader.hand, b.leader ? &*b.leader : nullptr, t0, t1);
        add_steps(k.partner.hand, b.partner ? &*b.partner : nullptr, t0, t1);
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
    for (int d = 0; d < 2; ++d)
        for (int s = 0; s < 2; ++s) {
            Hand& h = hands[2 * d + s];
            h.motion = motions[d];
            h.spans = &dk[d]->hand[s];
            if (!h.spans->empty()) h.arm = find_arm(motions[d]->skeleton, Side(s), who[d]);
        }
    // The hand each one faces: leader left (0) <-> partner right (3), leader right (1) <-> partner left (2).
    const int facing[4] = {3, 2, 1, 0};
    for (Hand& h : hands)  // both ends of a possible joined pair need their arm joints
        if (!h.spans->empty()) {
            Hand& f = hands[facing[&h - hands]];
            if (f.arm.wrist < 0) f.arm = find_arm(f.motion->skeleton, Side(int(&f - hands) % 2), who[(&f - hands) / 2]);
        }

    for (int f = 0; f < report.frames; ++f) {
        double t = f * leader.frame_time;
        WorldPose pose[2] = {leader.world_pose(f), partner.world_pose(f)};  // both forward passes first
        for (int i = 0; i < 4; ++i) {
            Hand& h = hands[i];
            h.pose = &pose[i / 2];
            h.active = false;
            const HandSpan* span = span_at(*h.spans, t, o.blend);
            h.weight = span ? ik_weight(*h.spans, t, o.blend) : 0.0;
            if (span) {
                const Skeleton& other_skel = motions[1 - i / 2]->skeleton;
                h.target = resolve(span->target, other_skel, Side(i % 2), who[1 - i / 2]);
                h.active = h.weight > 0;
            }
        }
        bool done[4] = {false, false, false, false};
        for (int i = 0; i < 4; ++i) {
            Hand& h = hands[i];
            if (!h.active || done[i]) continue;
            Hand& g = hands[facing[i]];
            const WorldPose& other_pose = pose[1 - i / 2];
            if (!h.target.opposite) {
                blend_into(h, f, solve_hand(h, other_pose.positions[h.target.joint], o), h.weight, report);
                done[i] = true;
                continue;
            }
            glm::dvec3 mine = h.pose->positions[h.arm.wrist], theirs = other_pose.positions[g.arm.wrist];
            bool joined = !g.active || g.target.opposite;
            if (!joined) {  // the facing hand is busy elsewhere: go to its wrist as animated
                blend_into(h, f, solve_hand(h, theirs, o), h.weight, report);
                done[i] = true;
                continue;
            }
            // A joined pair: both to the shared contact point, with the pair's weight.
            double w = std::max(h.weight, g.active ? g.weight : 0.0);
            glm::dvec3 contact = reachable_contact(h, g, 0.5 * (mine + theirs));
            ArmIK ih = solve_hand(h, contact, o), ig = solve_hand(g, contact, o);
            // No point within both reaches (shoulders too far apart): one falls short, the other
            // joins it where it ended.
            if (!ih.reached || !ig.reached) {
                bool h_shorter = glm::length(ih.wrist - contact) >= glm::length(ig.wrist - contact);
                if (h_shorter) ig = solve_hand(g, ih.wrist, o);
                else ih = solve_hand(h, ig.wrist, o);
            }
            blend_into(h, f, ih, w, report);
            blend_into(g, f, ig, w, report);
            done[i] = done[facing[i]] = true;
            if (w >= 1) {
                WorldPose a = motions[i / 2]->world_pose(f), b = motions[1 - i / 2]->world_pose(f);
                double gap = glm::length(a.positions[h.arm.wrist] - b.positions[g.arm.wrist]);
                report.worst_joined_gap = std::max(report.worst_joined_gap, gap);
            }
        }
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
            if (at_switch) r.worst_switch = std::max(r.worst_switch, step);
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
