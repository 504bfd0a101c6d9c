// Joined hands on two synthetic dancers (plugins/ik/hands.h): contact, popping with and without
// the blend window, frames outside IK untouched, errors.
#include <doctest/doctest.h>

#include "hands.h"

#include "duet/error.h"

#include <algorithm>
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

// A torso with two arms (CMU names), facing +X, left = -Z; arms hang down at rest.
Skeleton upper_body() {
    Skeleton s;
    s.joints = {joint("Hips", -1, {0, 0, 0}),          joint("Spine", 0, {0, 30, 0}),
                joint("LeftArm", 1, {0, 20, -18}),     joint("LeftForeArm", 2, {0, -28, 0}),
                joint("LeftHand", 3, {0, -25, 0}),     joint("RightArm", 1, {0, 20, 18}),
                joint("RightForeArm", 5, {0, -28, 0}), joint("RightHand", 6, {0, -25, 0}),
                joint("LeftUpLeg", 0, {0, 10, -10})};
    return s;
}

glm::dquat about_z(double a) { return glm::angleAxis(a, glm::dvec3(0, 0, 1)); }

// Arms swinging forward and back; the partner stands 70 cm away facing the leader, half a
// cycle out of phase so that the hands are apart when IK switches.
Motion dancer(bool partner, int frames) {
    Motion m;
    m.skeleton = upper_body();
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

} // namespace

TEST_CASE("hands: joined wrists are within 1 cm while IK is fully on") {
    Motion l = dancer(false, 480), p = dancer(true, 480);
    PlanKeys keys = test_keys();
    HandsOptions o;
    HandsReport r = join_hands(l, p, keys, o);
    CHECK(r.frames == 480);
    CHECK(r.solved_arms > 0);
    int checked = 0;
    for (int f = 0; f < 480; ++f) {
        double t = f * l.frame_time;
        if (ik_weight(keys.partner.hand[0], t, o.blend) < 1) continue;
        WorldPose a = l.world_pose(f), b = p.world_pose(f);
        // leader left (4) with partner right (7); leader right (7) with partner left (4)
        CHECK(glm::length(a.positions[4] - b.positions[7]) < 1.0);
        CHECK(glm::length(a.positions[7] - b.positions[4]) < 1.0);
        ++checked;
    }
    CHECK(checked > 100);
    CHECK(r.worst_joined_gap < 1.0);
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
        CHECK(glm::length(a.positions[4] - b.positions[7]) < 1.0);    // joined hands
        CHECK(glm::length(b.positions[4] - a.positions[5]) < 1.0);    // partner's left on the leader's right shoulder
        CHECK(glm::length(a.positions[7] - b.positions[8]) < 1.0);    // leader's right on the partner's left hip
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
    join_hands(l, p, keys, o);
    double worst = 0, moved_wrist = 0, moved_elbow = 0;
    int checked = 0;
    for (int f = 0; f < 480; ++f) {
        if (ik_weight(keys.partner.hand[0], f * p.frame_time, o.blend) < 1) continue;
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
            REQUIRE(glm::length(towards) > 1e-6);
            const glm::dvec3 nearest = centre + r * glm::normalize(towards);
            worst = std::max(worst, glm::length(e - nearest));
            moved_wrist = std::max(moved_wrist, glm::length(w - before.positions[shoulder + 2]));
            moved_elbow = std::max(moved_elbow, glm::length(e - e0));
        }
        ++checked;
    }
    MESSAGE("elbows " << worst << " cm from the nearest reaching elbow at most (moved " << moved_elbow << " cm, wrists "
                      << moved_wrist << " cm)");
    CHECK(checked > 100);
    CHECK(moved_wrist > 5);  // the IK did move the hands, and the elbows with them
    CHECK(worst <= 0.1);
}
