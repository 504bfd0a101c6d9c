// Joined hands on two synthetic dancers (plugins/ik/hands.h): palm contact and grips, elbow
// limits, the report's figures, popping with and without the blend window, frames outside IK
// untouched, errors.
#include <doctest/doctest.h>

#include "hands.h"

#include "duet/builtin_skeleton.h"
#include "duet/error.h"
#include "duet/joints.h"

#include <algorithm>
#include <utility>
#include <cmath>
#include <numbers>

using namespace duet;
using namespace duet::ik;

namespace {

Joint joint(const char* name, int parent, glm::dvec3 offset) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    return j;
}

Joint hand(const char* name, int parent) {
    Joint j = joint(name, parent, {0, -25, 0});
    j.has_end_site = true;  // a 14 cm hand: the palm offset comes from it
    j.end_site = {0, -14, 0};
    return j;
}

// A torso with two arms (CMU names), facing +X, left = -Z; arms hang down at rest.
Skeleton upper_body() {
    Skeleton s;
    s.joints = {joint("Hips", -1, {0, 0, 0}),          joint("Spine", 0, {0, 30, 0}),
                joint("LeftArm", 1, {0, 20, -18}),     joint("LeftForeArm", 2, {0, -28, 0}),
                hand("LeftHand", 3),                   joint("RightArm", 1, {0, 20, 18}),
                joint("RightForeArm", 5, {0, -28, 0}), hand("RightHand", 6),
                joint("LeftUpLeg", 0, {0, 10, -10})};
    return s;
}

// upper_body with a neck and a head (its centre 71 cm over the hips, a 10 cm ball round it).
Skeleton with_head() {
    Skeleton s = upper_body();
    s.joints.push_back(joint("Neck", 1, {0, 25, 0}));
    Joint head = joint("Head", int(s.joints.size()) - 1, {0, 6, 0});
    head.has_end_site = true;
    head.end_site = {0, 20, 0};
    s.joints.push_back(head);
    return s;
}

glm::dquat about_z(double a) { return glm::angleAxis(a, glm::dvec3(0, 0, 1)); }

// Arms swinging forward and back; the partner stands 70 cm away facing the leader, half a
// cycle out of phase so that the hands are apart when IK switches.
Motion dancer(bool partner, int frames, const Skeleton& skeleton = upper_body()) {
    Motion m;
    m.skeleton = skeleton;
    m.frame_time = 1.0 / 60;
    m.resize(frames);
    for (int f = 0; f < frames; ++f) {
        double t = f * m.frame_time, phase = partner ? std::numbers::pi : 0;
        m.root_positions[f] = partner ? glm::dvec3(70, 95, 0) : glm::dvec3(0, 95, 0);
        m.rotation(f, 0) = partner ? glm::angleAxis(std::numbers::pi, glm::dvec3(0, 1, 0)) : glm::dquat(1, 0, 0, 0);
        for (int side = 0; side < 2; ++side) {
            double a = 0.8 + 0.6 * std::sin(2 * std::numbers::pi * 0.7 * t + phase + side);
            double b = 0.4 + 0.3 * std::sin(2 * std::numbers::pi * 1.1 * t + phase);
            m.rotation(f, 2 + 3 * side) = about_z(a);
            m.rotation(f, 3 + 3 * side) = about_z(b);
        }
    }
    return m;
}

// IK on for both partner hands over [1, 3] s and [4.5, 6] s.
PlanKeys test_keys() {
    PlanKeys k;
    for (auto& hand : k.partner.hand) {
        add_span(hand, 1.0, 3.0, "Opposite");
        add_span(hand, 4.5, 6.0, "Opposite");
    }
    return k;
}

std::vector<double> all_switches(const PlanKeys& k) {
    std::vector<double> out;
    for (const DancerKeys* d : {&k.leader, &k.partner})
        for (const auto& s : d->hand)
            for (double t : switch_times(s)) out.push_back(t);
    return out;
}


// The palm's contact point of a hand (wrist joint 4 = left, 7 = right) `along` of its length out.
glm::dvec3 palm_point(const Motion& m, const WorldPose& w, int wrist, double along = 0.5) {
    HandModel h = hand_model(m.skeleton, find_arm(m.skeleton, wrist == 4 ? Side::Left : Side::Right, "dancer"));
    return w.positions[wrist] + w.orientations[wrist] * h.palm(along);
}
glm::dvec3 palm_normal(const Motion& m, const WorldPose& w, int wrist) {
    HandModel h = hand_model(m.skeleton, find_arm(m.skeleton, wrist == 4 ? Side::Left : Side::Right, "dancer"));
    return w.orientations[wrist] * h.palm_normal;
}
double degrees(double radians) { return radians * 180 / std::numbers::pi; }
double angle_between(glm::dvec3 a, glm::dvec3 b) {
    return degrees(std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)));
}

// Calls fn(f, leader pose, partner pose) on every frame where the partner's hands are fully on.
template <class Fn>
int for_held_frames(const Motion& l, const Motion& p, const PlanKeys& keys, double blend, Fn&& fn) {
    int n = 0;
    for (int f = 0; f < l.frames(); ++f) {
        if (ik_weight(keys.partner.hand[0], f * l.frame_time, blend) < 1) continue;
        fn(f, l.world_pose(f), p.world_pose(f));
        ++n;
    }
    return n;
}

} // namespace

TEST_CASE("hands: the skeleton's hand gives the palm offset and normal") {
    Skeleton s = upper_body();
    HandModel h = hand_model(s, find_arm(s, Side::Left, "dancer"));
    CHECK(h.length == doctest::Approx(14));
    CHECK(glm::length(h.axis - glm::dvec3(0, -1, 0)) < 1e-9);
    CHECK(glm::length(h.palm_normal - glm::dvec3(0, 0, 1)) < 1e-9);  // a hanging left arm's palm faces the body (+Z)
    s.joints[4].has_end_site = false;                                 // no hand: 0.4 x the forearm
    CHECK(hand_model(s, find_arm(s, Side::Left, "dancer")).length == doctest::Approx(10));
}

TEST_CASE("hands: joined hands meet palm to palm, wrists a palm offset apart each") {
    Motion l = dancer(false, 480), p = dancer(true, 480);
    PlanKeys keys = test_keys();
    HandsOptions o;
    HandsReport r = join_hands(l, p, keys, o);
    CHECK(r.frames == 480);
    CHECK(r.solved_arms > 0);
    CHECK(r.short_of_target == 0);
    int held = for_held_frames(l, p, keys, o.blend, [&](int, const WorldPose& a, const WorldPose& b) {
        // leader left (4) with partner right (7); leader right (7) with partner left (4)
        for (auto [lw, pw] : {std::pair{4, 7}, std::pair{7, 4}}) {
            CHECK(glm::length(palm_point(l, a, lw) - palm_point(p, b, pw)) < 0.5);
            double wrists = glm::length(a.positions[lw] - b.positions[pw]);
            CHECK(wrists > 12);  // about the two palm offsets (7 cm each, level) ...
            CHECK(wrists < 16);  // ... not the thesis' wrist on wrist
            CHECK(angle_between(palm_normal(l, a, lw), palm_normal(p, b, pw)) > 170);
            CHECK(palm_normal(l, a, lw).y > 0.99);  // his palm up, hers down
        }
    });
    CHECK(held > 100);
    CHECK(r.worst_joined_gap < 0.5);
    CHECK(r.held_frames == held);
    CHECK(r.held_wrist_median == doctest::Approx(14).epsilon(0.1));
    CHECK(r.palms_facing == 1.0);
    CHECK(r.contact_within_2cm == 1.0);
}

TEST_CASE("hands: without contact the wrists coincide, as in the thesis") {
    Motion l = dancer(false, 480), p = dancer(true, 480);
    PlanKeys keys = test_keys();
    HandsOptions o;
    o.contact = false;
    HandsReport r = join_hands(l, p, keys, o);
    for_held_frames(l, p, keys, o.blend, [&](int, const WorldPose& a, const WorldPose& b) {
        CHECK(glm::length(a.positions[4] - b.positions[7]) < 0.5);
    });
    CHECK(r.held_wrist_median < 0.5);
}

TEST_CASE("hands: the cup grip holds at the leader's fingers") {
    Motion l = dancer(false, 480), p = dancer(true, 480);
    PlanKeys keys;
    for (auto& hand : keys.partner.hand) add_span(hand, 1.0, 3.0, "Opposite", Grip::Cup);
    HandsReport r = join_hands(l, p, keys, HandsOptions{});
    for_held_frames(l, p, keys, 0.2, [&](int, const WorldPose& a, const WorldPose& b) {
        CHECK(glm::length(palm_point(l, a, 4, 0.8) - palm_point(p, b, 7, 0.7)) < 0.5);
        double wrists = glm::length(a.positions[4] - b.positions[7]);
        CHECK(wrists > 18);  // 0.8 x 14 + 0.7 x 14 = 21 cm, level
    });
    CHECK(r.contact_within_2cm == 1.0);
}

TEST_CASE("hands: the closed grip: joined at shoulder height, his right on her back, her left on his shoulder") {
    Motion l = dancer(false, 240), p = dancer(true, 240);
    for (auto& x : p.root_positions) x.x = 30;  // closed position dancing is close
    PlanKeys keys;
    for (DancerKeys* d : {&keys.leader, &keys.partner})
        for (auto& hand : d->hand) add_span(hand, -10, 10, "Opposite", Grip::Closed);
    HandsReport r = join_hands(l, p, keys, HandsOptions{});
    CHECK(r.short_of_target == 0);
    for (int f = 0; f < 240; f += 11) {
        WorldPose a = l.world_pose(f), b = p.world_pose(f);
        // His left and her right, palms touching upright at about shoulder height (145 cm).
        glm::dvec3 joined = palm_point(l, a, 4);
        CHECK(glm::length(joined - palm_point(p, b, 7)) < 0.5);
        CHECK(joined.y > 140);
        CHECK(angle_between(palm_normal(l, a, 4), palm_normal(p, b, 7)) > 170);
        // His right palm behind her spine (x = 30): on her back, facing her front (-X toward him).
        glm::dvec3 back = palm_point(l, a, 7);
        CHECK(back.x > 30 + 5);
        CHECK(palm_normal(l, a, 7).x < -0.9);
        // Her left palm on his right shoulder (joint 5), from above.
        CHECK(glm::length(palm_point(p, b, 4) - a.positions[5]) < 0.5);
        CHECK(palm_normal(p, b, 4).y < -0.9);
    }
    CHECK(r.held_pairs > 0);
}

TEST_CASE("hands: in the closed hold her left hand slides down his upper arm, and lets go when he is out of reach") {
    // Partners 65 cm apart: her left shoulder is beyond her arm's reach of his right shoulder
    // but within reach of his upper arm (his right elbow is raised toward her).
    auto run = [](double apart, HandsReport* report) {
        Motion l = dancer(false, 120), p = dancer(true, 120);
        for (auto& x : p.root_positions) x.x = apart;
        for (int f = 0; f < 120; ++f) l.rotation(f, 5) = glm::angleAxis(1.3, glm::dvec3(0, 0, 1));  // his right upper arm forward
        const Motion animated = p;
        PlanKeys keys;
        for (DancerKeys* d : {&keys.leader, &keys.partner})
            for (auto& hand : d->hand) add_span(hand, -10, 10, "Opposite", Grip::Closed);
        *report = join_hands(l, p, keys, HandsOptions{});
        return std::pair{l, std::pair{p, animated}};
    };
    HandsReport r;
    auto [l, pa] = run(65, &r);
    auto& [p, animated] = pa;
    CHECK(r.short_of_target == 0);
    for (int f = 0; f < 120; f += 13) {
        WorldPose a = l.world_pose(f), b = p.world_pose(f);
        glm::dvec3 s = a.positions[5], e = a.positions[6], palm = palm_point(p, b, 4);
        // On his upper arm, between shoulder and elbow, and off the shoulder (it is out of her reach).
        double along = glm::dot(palm - s, glm::normalize(e - s));
        CHECK(along > 1);
        CHECK(along < glm::length(e - s) + 0.5);
        CHECK(glm::length(palm - s - along * glm::normalize(e - s)) < 1.0);
    }
    // Far apart (no point of his arm within her reach): her left arm is left as animated.
    auto [l2, pa2] = run(120, &r);
    auto& [p2, animated2] = pa2;
    for (int f = 0; f < 120; f += 13)
        CHECK(glm::length(p2.world_pose(f).positions[4] - animated2.world_pose(f).positions[4]) < 1e-6);
}

TEST_CASE("hands: her hand sliding down his arm below her shoulder turns over smoothly (no jump of the wrist)") {
    // She steps back from 50 to 62 cm over 4 s: her hand's point slides from his shoulder down
    // his hanging upper arm, below her shoulder, where the palm turns from down to toward it.
    Motion l = dancer(false, 240), p = dancer(true, 240);
    for (int f = 0; f < 240; ++f) {
        p.root_positions[f].x = 50 + 12 * f / 240.0;
        l.rotation(f, 5) = glm::angleAxis(0.3, glm::dvec3(0, 0, 1));  // his right upper arm hanging, a little forward
    }
    PlanKeys keys;
    for (DancerKeys* d : {&keys.leader, &keys.partner})
        for (auto& hand : d->hand) add_span(hand, -10, 10, "Opposite", Grip::Closed);
    join_hands(l, p, keys, HandsOptions{});
    double fastest = 0, lowest = INFINITY;
    for (int f = 1; f < 240; ++f) {
        WorldPose a = p.world_pose(f - 1), b = p.world_pose(f);
        fastest = std::max(fastest, glm::length(b.positions[4] - a.positions[4]));
        lowest = std::min(lowest, palm_point(p, b, 4).y - b.positions[2].y);
    }
    MESSAGE("her left wrist moves at most " << fastest << " cm a frame; her palm down to " << lowest << " cm from her shoulder's height");
    REQUIRE(lowest < -16);  // the case: the point went below her shoulder by more than 15 cm
    CHECK(fastest < 2.5);
}

TEST_CASE("hands: elbows bend only forward about their hinge, never past 150 degrees, straight only at full reach") {
    for (double apart : {70.0, 40.0, 15.0}) {  // comfortable, close, and too close to bend that far
        Motion l = dancer(false, 480), p = dancer(true, 480);
        for (auto& x : p.root_positions) x.x = apart;
        PlanKeys keys;
        for (DancerKeys* d : {&keys.leader, &keys.partner})
            for (auto& hand : d->hand) add_span(hand, -10, 10, "Opposite");
        HandsReport r = join_hands(l, p, keys, HandsOptions{});
        CAPTURE(apart);
        CHECK(r.elbow_frames == 4 * 480);
        CHECK(r.elbow_backwards == 0);
        CHECK(r.elbow_off_hinge == 0);
        CHECK(r.elbow_straight == 0);  // full reach is 2 x 53 cm: never needed here
        for (const Motion* m : {&l, &p})
            for (int f = 0; f < 480; f += 7) {
                WorldPose w = m->world_pose(f);
                for (int s : {2, 5}) {
                    glm::dvec3 upper = w.positions[s + 1] - w.positions[s], fore = w.positions[s + 2] - w.positions[s + 1];
                    CHECK(angle_between(upper, fore) <= 150 + 1e-6);
                    // On the hinge (+Z in the shoulder's frame, from the animation): bent toward the
                    // front of the upper arm, never away from it.
                    glm::dvec3 hinge = w.orientations[s] * glm::dvec3(0, 0, 1);
                    CHECK(std::abs(glm::dot(glm::normalize(fore), hinge)) < 1e-6);
                    CHECK(glm::dot(glm::cross(upper, fore), hinge) >= -1e-6);
                }
            }
    }
}

TEST_CASE("hands: the elbow stays below the shoulder-wrist line and out of the chest") {
    Motion l = dancer(false, 240), p = dancer(true, 240);
    // An animation with the elbows raised high and inward (a chicken wing) that the swivel would copy.
    for (Motion* m : {&l, &p})
        for (int f = 0; f < 240; ++f) {
            m->rotation(f, 2) = glm::angleAxis(-2.6, glm::dvec3(1, 0, 0)) * about_z(1.2);
            m->rotation(f, 5) = glm::angleAxis(2.6, glm::dvec3(1, 0, 0)) * about_z(1.2);
        }
    PlanKeys keys;
    for (DancerKeys* d : {&keys.leader, &keys.partner})
        for (auto& hand : d->hand) add_span(hand, -10, 10, "Opposite");
    for (bool limits : {true, false}) {
        Motion l2 = l, p2 = p;
        HandsOptions o;
        o.limits = limits;
        join_hands(l2, p2, keys, o);
        double worst_rise = -1, worst_inward = -1;
        for (const Motion* m : {&l2, &p2})
            for (int f = 0; f < 240; f += 5) {
                WorldPose w = m->world_pose(f);
                for (int s : {2, 5}) {
                    glm::dvec3 sh = w.positions[s], el = w.positions[s + 1], wr = w.positions[s + 2];
                    glm::dvec3 n = glm::normalize(wr - sh), off = glm::normalize((el - sh) - glm::dot(el - sh, n) * n);
                    glm::dvec3 inward = w.positions[1] - sh;  // toward the spine, level
                    inward.y = 0;
                    worst_rise = std::max(worst_rise, glm::dot(off, glm::dvec3(0, 1, 0)));
                    worst_inward = std::max(worst_inward, glm::dot(off, glm::normalize(inward)));
                }
            }
        CAPTURE(limits);
        if (limits) {
            CHECK(worst_rise <= 0.25 + 1e-6);
            CHECK(worst_inward <= 0.5 + 1e-6);
        } else {  // the precondition: without limits the raised, inward elbow is copied
            CHECK(worst_rise > 0.5);
            CHECK(worst_inward > 0.5);
        }
    }
}

TEST_CASE("hands: elbows do not flip from one frame to the next while held") {
    // The animated elbows swing up past the shoulder-target line, where the swivel angle is
    // ill-defined, and the wanted swivel crosses the far side of the elbow's range.
    Motion l = dancer(false, 480), p = dancer(true, 480);
    PlanKeys keys = test_keys();
    HandsOptions o;
    o.blend = 0;  // only the switches themselves may jump
    join_hands(l, p, keys, o);
    double worst = 0;
    for (const Motion* m : {&l, &p}) {
        WorldPose prev = m->world_pose(0);
        for (int f = 1; f < 480; ++f) {
            WorldPose cur = m->world_pose(f);
            double t0 = (f - 1) * l.frame_time, t1 = f * l.frame_time;
            if (ik_weight(keys.partner.hand[0], t0, 0) == 1 && ik_weight(keys.partner.hand[0], t1, 0) == 1)
                for (int elbow : {3, 6}) worst = std::max(worst, glm::length(cur.positions[elbow] - prev.positions[elbow]));
            prev = std::move(cur);
        }
    }
    CHECK(worst < 10);  // the animation's own elbows move up to ~4 cm a frame; a flip is ~30
}

TEST_CASE("hands: frames away from any IK span are left exactly as they were") {
    Motion l = dancer(false, 480), p = dancer(true, 480);
    Motion l0 = l, p0 = p;
    join_hands(l, p, test_keys(), HandsOptions{});
    for (int f : {0, 30, 50, 200, 240, 470}) {  // 0 .. 0.83 s, 3.33 .. 4 s, 7.8 s
        for (int j = 0; j < l.joints(); ++j) {
            CHECK(l.rotation(f, j) == l0.rotation(f, j));
            CHECK(p.rotation(f, j) == p0.rotation(f, j));
        }
    }
    // Inside a span the arms did change.
    CHECK(p.rotation(120, 2) != p0.rotation(120, 2));
}

TEST_CASE("hands: no popping with the blend window; popping without it") {
    PlanKeys keys = test_keys();
    std::vector<double> sw = all_switches(keys);
    // Precondition: the hands are apart at the switches, so there is something to pop.
    {
        Motion l = dancer(false, 480), p = dancer(true, 480);
        double gap = 0;
        for (double t : sw) {
            int f = int(std::lround(t / l.frame_time));
            gap = std::max(gap, glm::length(l.world_pose(f).positions[4] - p.world_pose(f).positions[7]));
        }
        REQUIRE(gap > 10);
    }
    for (double blend : {0.2, 0.0}) {
        Motion l = dancer(false, 480), p = dancer(true, 480);
        HandsOptions o;
        o.blend = blend;
        join_hands(l, p, keys, o);
        for (const Motion* m : {&l, &p}) {
            PopReport r = measure_popping(*m, sw, blend);
            MESSAGE("blend " << blend << ": worst jump at a switch " << r.worst_switch << " cm, p99 " << r.p99 << " cm");
            if (blend > 0) CHECK(r.worst_switch <= 2 * r.p99);
            else if (m == &p) CHECK(r.worst_switch > 2 * r.p99);
        }
    }
}

TEST_CASE("hands: the closed setup holds a hand on the shoulder and the hip") {
    Motion l = dancer(false, 120), p = dancer(true, 120);
    // Closer together, as closed position dancing is.
    for (auto& r : p.root_positions) r.x = 30;
    HandsOptions o;
    join_hands(l, p, closed_keys(p.duration()), o);
    for (int f = 0; f < 120; f += 7) {
        WorldPose a = l.world_pose(f), b = p.world_pose(f);
        CHECK(glm::length(palm_point(l, a, 4) - palm_point(p, b, 7)) < 1.0);  // joined hands
        CHECK(glm::length(palm_point(p, b, 4) - a.positions[5]) < 1.0);       // partner's left on the leader's right shoulder
        CHECK(glm::length(palm_point(l, a, 7) - b.positions[8]) < 1.0);       // leader's right on the partner's left hip
    }
}

TEST_CASE("hands: bad input is reported") {
    Motion l = dancer(false, 10), p = dancer(true, 10);
    p.frame_time = 1.0 / 120;
    CHECK_THROWS_WITH_AS(join_hands(l, p, test_keys(), HandsOptions{}), doctest::Contains("same frame time"), duet::Error);
    p.frame_time = l.frame_time;
    PlanKeys k;
    add_span(k.partner.hand[0], 0, 1, "LeftSholder");
    CHECK_THROWS_WITH_AS(join_hands(l, p, k, HandsOptions{}), doctest::Contains("LeftSholder"), duet::Error);
    Motion armless = l;
    armless.skeleton.joints[4].name = "Paw";
    CHECK_THROWS_WITH_AS(join_hands(armless, p, test_keys(), HandsOptions{}), doctest::Contains("wrist"), duet::Error);
}

// The swivel pole comes from the animated elbow (hands.cpp, solve_hand: swivel_point = elbow): of
// all the elbows that put the hand where it is (a circle about the shoulder-wrist axis), the solved
// one is the nearest to the animated elbow. Computed here from the bone lengths, the shoulder and
// the solved wrist alone; a pole taken from the wrist or elsewhere turns the elbow off that point.
TEST_CASE("hands: each solved elbow is the nearest to the animated one that reaches the joined hand") {
    const Motion l0 = dancer(false, 480), p0 = dancer(true, 480);
    Motion l = l0, p = p0;
    PlanKeys keys = test_keys();
    HandsOptions o;
    REQUIRE(o.swivel_from_elbow);
    o.limits = false;  // the limits turn the elbow off the animated one on purpose (tested above)
    join_hands(l, p, keys, o);
    double worst = 0, moved_wrist = 0, moved_elbow = 0;
    int checked = 0;
    // Where the animated elbow passes by the shoulder-wrist axis, the nearest elbow goes round
    // at once; the solved one turns at most kSwivelFollow (a flip otherwise), so only frames
    // whose animated elbow has stayed 3 cm off the axis for a third of a second are checked here.
    int off_axis_frames[2] = {0, 0};
    for (int f = 0; f < 480; ++f) {
        const WorldPose before = p0.world_pose(f), after = p.world_pose(f);
        for (size_t shoulder : {size_t(2), size_t(5)}) {
            const glm::dvec3 s = after.positions[shoulder], e = after.positions[shoulder + 1], w = after.positions[shoulder + 2];
            const glm::dvec3 e0 = before.positions[shoulder + 1];
            const double l1 = glm::length(before.positions[shoulder + 1] - before.positions[shoulder]);
            const double l2 = glm::length(before.positions[shoulder + 2] - before.positions[shoulder + 1]);
            // The circle of elbows: centre on the shoulder-wrist axis, radius from the two lengths.
            const double d = glm::length(w - s);
            const glm::dvec3 axis = (w - s) / d;
            const double a = (l1 * l1 - l2 * l2 + d * d) / (2 * d);
            const glm::dvec3 centre = s + a * axis;
            const double r = std::sqrt(std::max(0.0, l1 * l1 - a * a));
            glm::dvec3 towards = e0 - centre;
            towards -= glm::dot(towards, axis) * axis;  // the animated elbow's direction about the axis
            int& run = off_axis_frames[shoulder == 2 ? 0 : 1];
            run = glm::length(towards) >= 3 ? run + 1 : 0;
            if (run < 20 || ik_weight(keys.partner.hand[0], f * p.frame_time, o.blend) < 1) continue;
            const glm::dvec3 nearest = centre + r * glm::normalize(towards);
            worst = std::max(worst, glm::length(e - nearest));
            moved_wrist = std::max(moved_wrist, glm::length(w - before.positions[shoulder + 2]));
            moved_elbow = std::max(moved_elbow, glm::length(e - e0));
            ++checked;
        }
    }
    MESSAGE("elbows " << worst << " cm from the nearest reaching elbow at most (moved " << moved_elbow << " cm, wrists "
                      << moved_wrist << " cm)");
    CHECK(checked > 80);  // arm-frames
    CHECK(moved_wrist > 5);  // the IK did move the hands, and the elbows with them
    CHECK(worst <= 0.1);
}

// Reach with the body (hands.h, HandsOptions::lean): two built-in dancers (clavicles of their own)
// drift apart from 80 to 190 cm, hands joined. Leaning the clavicles toward the partner keeps
// more of the joined hands within reach; a clavicle turns only when the partner is far, and by
// at most 30 degrees.
TEST_CASE("hands: the clavicles lean toward a partner nearly out of reach") {
    const int frames = 240;
    auto drifting = [&](bool partner) {
        Motion m;
        m.skeleton = builtin_skeleton();
        m.frame_time = 1.0 / 60;
        m.resize(frames);
        int arm[2] = {find_joint(m.skeleton, JointRole::LeftShoulder), find_joint(m.skeleton, JointRole::RightShoulder)};
        for (int f = 0; f < frames; ++f) {
            m.root_positions[f] = glm::dvec3(0, 95, partner ? 80 + 110.0 * f / frames : 0);
            m.rotation(f, 0) = partner ? glm::angleAxis(std::numbers::pi, glm::dvec3(0, 1, 0)) : glm::dquat(1, 0, 0, 0);
            for (int s = 0; s < 2; ++s) m.rotation(f, arm[s]) = glm::angleAxis((s == 0 ? -1 : 1) * 1.2, glm::dvec3(0, 0, 1));
        }
        return m;
    };
    const Motion l0 = drifting(false), p0 = drifting(true);
    PlanKeys keys;
    for (DancerKeys* d : {&keys.leader, &keys.partner})
        for (auto& hand : d->hand) add_span(hand, -1, 10, "Opposite");
    int short_of[2];
    for (bool lean : {false, true}) {
        Motion l = l0, p = p0;
        HandsOptions o;
        o.lean = lean;
        short_of[lean] = join_hands(l, p, keys, o).short_of_target;
        if (!lean) continue;
        int clavicle = l.skeleton.joints[size_t(find_joint(l.skeleton, JointRole::LeftShoulder))].parent;
        double first = 0, worst = 0;
        for (int f = 0; f < frames; ++f) {
            double turned = 2 * std::acos(std::min(1.0, std::abs(glm::dot(l.rotation(f, clavicle), l0.rotation(f, clavicle)))));
            if (f == 0) first = turned;
            worst = std::max(worst, turned);
        }
        CHECK(first == 0);  // 80 cm apart: the arms reach alone
        CHECK(worst > 5 * std::numbers::pi / 180);
        CHECK(worst <= 30 * std::numbers::pi / 180 + 1e-9);
    }
    MESSAGE("arm solves short of their target: " << short_of[0] << " without leaning, " << short_of[1] << " with");
    CHECK(short_of[0] > 0);
    CHECK(short_of[1] < short_of[0]);
}

// The report's clearance figures (HandsReport::near_*): apart, no arm comes near the other body;
// with the partner standing in front of the leader's right arm, it swings through her trunk.
TEST_CASE("hands: arms near the other dancer's head or trunk are counted") {
    Motion l = dancer(false, 120), p = dancer(true, 120);
    PlanKeys none;
    HandsReport apart = join_hands(l, p, none, HandsOptions{});
    CHECK(apart.frames == 120);
    CHECK(apart.near_head_frames == 0);
    CHECK(apart.near_other_trunk_frames == 0);
    for (auto& r : p.root_positions) r.x = 25, r.z = 18;  // her trunk in front of his right arm
    HandsReport close = join_hands(l, p, none, HandsOptions{});
    CHECK(close.near_other_trunk_frames > 60);
    CHECK(close.near_other_trunk_frames <= 120);
}

namespace {

// A couple 45 cm apart, the partner spinning a full turn (clockwise from above) over
// [spin, spin + 1] s, her right hand in his left (cup) over [1, end] s.
struct TurnCase {
    Motion leader, partner;
    PlanKeys keys;
};
TurnCase turn_case(double spin, double end) {
    TurnCase c{dancer(false, 360, with_head()), dancer(true, 360, with_head()), {}};
    for (int f = 0; f < 360; ++f) {
        double u = std::clamp((f / 60.0 - spin) / 1.0, 0.0, 1.0);
        c.partner.root_positions[f].x = 45;
        c.partner.rotation(f, 0) = glm::angleAxis(std::numbers::pi - 2 * std::numbers::pi * smoothstep(u), glm::dvec3(0, 1, 0));
    }
    add_span(c.keys.partner.hand[1], 1.0, end, "Opposite", Grip::Cup);
    return c;
}

} // namespace

TEST_CASE("hands: turning under the arm, the held hands go over the turner's head, clear of it") {
    for (bool turns : {true, false}) {
        TurnCase c = turn_case(2.0, 4.5);
        HandsOptions o;
        o.turns = turns;
        HandsReport r = join_hands(c.leader, c.partner, c.keys, o);
        MESSAGE("turns " << turns << ": " << r.turn_over_head << " of " << r.turn_held_pairs << " held pairs over her head");
        REQUIRE(r.turn_held_pairs > 30);
        if (!turns) {
            CHECK(r.turn_over_head == 0);  // as animated: the hands stay between them
            continue;
        }
        CHECK(r.turn_over_head >= 0.95 * r.turn_held_pairs);
        CHECK(r.near_head_frames == 0);
        CHECK(r.short_of_target == 0);
        CHECK(r.contact_within_2cm == 1.0);
        // The contact follows her round: mid-turn the joined palms are over her head, within
        // 22 cm of its axis, whichever way she faces (15 before the lift was smoothed: the
        // follower's spring, turn_lift.h, lags the spinning wrists' midpoint by about 0.1 s).
        for (int f = 140; f <= 160; f += 5) {
            WorldPose a = c.leader.world_pose(f), b = c.partner.world_pose(f);
            glm::dvec3 palm = palm_point(c.leader, a, 4, 0.8), head = b.positions[b.positions.size() - 1];
            CHECK(std::hypot(palm.x - head.x, palm.z - head.z) < 22);
            CHECK(palm.y > head.y + 20);
        }
    }
}

TEST_CASE("hands: a hold that ends mid-turn brings the hands down first: no popping at the let-go") {
    TurnCase c = turn_case(2.5, 3.3);
    HandsReport r = join_hands(c.leader, c.partner, c.keys, HandsOptions{});
    CHECK(r.turn_over_head > 0);
    PopReport pop = measure_popping(c.partner, all_switches(c.keys), 0.2);
    MESSAGE("worst jump at a switch " << pop.worst_switch << " cm at " << pop.worst_time << " s, p99 " << pop.p99 << " cm");
    CHECK(pop.worst_switch <= 2 * pop.p99);
}

// The closest a point of segment [p0, p1] comes to segment [q0, q1] (sampled every 1/50).
double closest(glm::dvec3 p0, glm::dvec3 p1, glm::dvec3 q0, glm::dvec3 q1) {
    double best = INFINITY;
    for (int i = 0; i <= 50; ++i) {
        glm::dvec3 x = p0 + (i / 50.0) * (p1 - p0), d = q1 - q0;
        glm::dvec3 y = q0 + std::clamp(glm::dot(x - q0, d) / glm::dot(d, d), 0.0, 1.0) * d;
        best = std::min(best, glm::length(x - y));
    }
    return best;
}

TEST_CASE("hands: joined arms keep clear of the other dancer's trunk") {
    // She stands close, beside his left: the joined hands' midpoint would be at his belly.
    for (bool clear : {false, true}) {
        Motion l = dancer(false, 240), p = dancer(true, 240);
        for (auto& r : p.root_positions) r.x = 38, r.z = -20;
        PlanKeys keys;
        add_span(keys.partner.hand[1], -10, 10, "Opposite");
        HandsOptions o;
        o.clear_bodies = clear;
        HandsReport r = join_hands(l, p, keys, o);
        // Her right arm (5-6-7) from his trunk (hips 0 -> spine 1), and his left (2-3-4) from hers.
        double nearest = INFINITY;
        for (int f = 0; f < 240; f += 2) {
            WorldPose a = l.world_pose(f), b = p.world_pose(f);
            for (auto [s, e] : {std::pair{5, 6}, std::pair{6, 7}})
                nearest = std::min(nearest, closest(b.positions[s], b.positions[e], a.positions[0], a.positions[1]));
            for (auto [s, e] : {std::pair{2, 3}, std::pair{3, 4}})
                nearest = std::min(nearest, closest(a.positions[s], a.positions[e], b.positions[0], b.positions[1]));
        }
        MESSAGE("clear " << clear << ": the joined arms come within " << nearest << " cm of the other's trunk axis; " << r.short_of_target << " short");
        // (This trunk ends 20 cm under the shoulders: the arms come over its end.)
        if (!clear) CHECK(nearest < 12);  // the case: an arm through the 12 cm trunk
        else {
            // Off the trunk's surface (12 cm) by most of the 5 cm: the forearm's push moves the
            // contact out (12.4 cm without it).
            CHECK(nearest > 16);
            CHECK(r.short_of_target == 0);
        }
    }
}

TEST_CASE("hands: a free arm swinging into the other's trunk is pushed out of it, without popping") {
    // No hold: her trunk stands where his right arm swings (the example's arm knows nothing of her).
    int near[2] = {0, 0};
    double step[2] = {0, 0}, nearest[2] = {INFINITY, INFINITY};
    for (bool clear : {false, true}) {
        Motion l = dancer(false, 240), p = dancer(true, 240);
        for (auto& r : p.root_positions) r.x = 40, r.z = 24;
        HandsOptions o;
        o.clear_bodies = clear;
        HandsReport r = join_hands(l, p, PlanKeys{}, o);
        near[clear] = r.near_other_trunk_frames;
        WorldPose prev = l.world_pose(0);
        for (int f = 1; f < 240; ++f) {
            WorldPose a = l.world_pose(f), b = p.world_pose(f);
            for (int j : {6, 7}) step[clear] = std::max(step[clear], glm::length(a.positions[j] - prev.positions[j]));
            for (auto [s, e] : {std::pair{5, 6}, std::pair{6, 7}})
                nearest[clear] = std::min(nearest[clear], closest(a.positions[s], a.positions[e], b.positions[0], b.positions[1]));
            prev = std::move(a);
        }
        MESSAGE("clear " << clear << ": " << r.near_other_trunk_frames << " frames near her trunk, his right arm within "
                         << nearest[clear] << " cm of its axis, largest step of elbow or wrist " << step[clear] << " cm");
    }
    CHECK(nearest[0] < 12);      // the case: his arm through her 12 cm trunk
    CHECK(near[0] > 40);
    CHECK(near[1] == 0);         // kept 5 cm off it
    CHECK(nearest[1] > 17);
    CHECK(step[1] <= step[0] + 5);  // the push's own pace (kFreePushSpeed)
}
