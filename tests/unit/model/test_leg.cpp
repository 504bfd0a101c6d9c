// The leg solve of the model (duet/two_bone.h), behind ik.solve_leg and stepspace's leg planting.
#include <doctest/doctest.h>

#include "duet/error.h"
#include "duet/random.h"
#include "duet/two_bone.h"

#include <cmath>
#include <string>

using namespace duet;

namespace {
double uniform(Random& r, double lo, double hi) { return lo + (hi - lo) * r.uniform(); }
// A uniformly distributed unit vector.
glm::dvec3 unit(Random& r) {
    double z = uniform(r, -1, 1), a = uniform(r, -M_PI, M_PI);
    double s = std::sqrt(1 - z * z);
    return {s * std::cos(a), s * std::sin(a), z};
}
} // namespace

namespace {

glm::dquat random_quat(duet::Random& r) {
    return glm::normalize(glm::dquat(uniform(r, -1, 1), uniform(r, -1, 1), uniform(r, -1, 1), uniform(r, -1, 1)));
}

// A random bent leg hanging from a random pelvis, with a reachable target near the ankle.
LegInput random_leg(duet::Random& r) {
    LegInput in;
    in.parent = random_quat(r);
    in.hip_rot = random_quat(r);
    in.knee_rot = random_quat(r);
    in.ankle_rot = random_quat(r);
    in.hip = {uniform(r, -50, 50), uniform(r, 80, 100), uniform(r, -50, 50)};
    double l1 = uniform(r, 35, 45), l2 = uniform(r, 35, 45);
    in.knee = in.hip + l1 * glm::normalize(glm::dvec3(uniform(r, -0.3, 0.3), -1, uniform(r, -0.3, 0.3)));
    in.ankle = in.knee + l2 * glm::normalize(glm::dvec3(uniform(r, -0.5, 0.1), -1, uniform(r, -0.3, 0.3)));
    double d = uniform(r, std::abs(l1 - l2) + 5, 0.98 * (l1 + l2));
    in.target = in.hip + d * glm::normalize(glm::dvec3(uniform(r, -0.5, 0.5), -1, uniform(r, -0.5, 0.5)));
    in.toe = in.ankle + glm::dvec3(15, -5, 0);
    return in;
}

double qdist(const glm::dquat& a, const glm::dquat& b) { return std::min(glm::length(a - b), glm::length(a + b)); }

} // namespace

TEST_CASE("leg: reachable targets are reached, bones keep their lengths, rotations agree") {
    duet::Random rng(21);
    for (int i = 0; i < 100000; ++i) {
        LegInput in = random_leg(rng);
        in.align_foot = i % 2;
        LegResult r = solve_leg(in);
        REQUIRE(r.reached);
        REQUIRE(glm::length(r.ankle - in.target) < 1e-9);
        REQUIRE(std::abs(glm::length(r.knee - in.hip) - glm::length(in.knee - in.hip)) < 1e-9);
        REQUIRE(std::abs(glm::length(r.ankle - r.knee) - glm::length(in.ankle - in.knee)) < 1e-9);
        // The new world rotations carry the bones (as seen in each joint's own frame) onto the new ones.
        glm::dvec3 thigh_local = glm::inverse(in.hip_rot) * (in.knee - in.hip);
        glm::dvec3 shin_local = glm::inverse(in.knee_rot) * (in.ankle - in.knee);
        REQUIRE(glm::length(r.hip_rot * thigh_local - (r.knee - in.hip)) < 1e-9);
        REQUIRE(glm::length(r.knee_rot * shin_local - (r.ankle - r.knee)) < 1e-9);
        // Locals chain up to the worlds.
        REQUIRE(qdist(in.parent * r.hip_local, r.hip_rot) < 1e-12);
        REQUIRE(qdist(r.hip_rot * r.knee_local, r.knee_rot) < 1e-12);
        REQUIRE(qdist(r.knee_rot * r.ankle_local, r.ankle_rot) < 1e-12);
        if (in.align_foot) REQUIRE(glm::length(r.ankle_rot * in.foot_up_local - in.floor_normal) < 1e-12);
        else REQUIRE(qdist(r.ankle_rot, in.ankle_rot) < 1e-15);
    }
}

TEST_CASE("leg: the knee keeps bending the way it bent") {
    duet::Random rng(22);
    for (int i = 0; i < 10000; ++i) {
        LegInput in = random_leg(rng);
        in.target = in.ankle + 0.5 * unit(rng);  // a small correction, as when planting a foot
        LegResult r = solve_leg(in);
        glm::dvec3 axis = glm::normalize(in.ankle - in.hip);
        glm::dvec3 bend_before = (in.knee - in.hip) - glm::dot(in.knee - in.hip, axis) * axis;
        glm::dvec3 axis2 = glm::normalize(r.ankle - in.hip);
        glm::dvec3 bend_after = (r.knee - in.hip) - glm::dot(r.knee - in.hip, axis2) * axis2;
        if (glm::length(bend_before) > 2) REQUIRE(glm::dot(bend_before, bend_after) > 0);
    }
}

TEST_CASE("leg: an unreachable target ends on the ray, at the leg's reach") {
    duet::Random rng(23);
    LegInput in = random_leg(rng);
    double reach = glm::length(in.knee - in.hip) + glm::length(in.ankle - in.knee);
    glm::dvec3 dir = glm::normalize(glm::dvec3(0.2, -1, 0.1));
    in.target = in.hip + 2 * reach * dir;
    LegResult r = solve_leg(in);
    CHECK_FALSE(r.reached);
    CHECK(glm::length(glm::cross(r.ankle - in.hip, dir)) < 1e-9);
    CHECK(glm::length(r.ankle - in.hip) == doctest::Approx(reach).epsilon(1e-4));
}

TEST_CASE("leg: bad input is refused with a reason") {
    duet::Random rng(24);
    LegInput in = random_leg(rng);
    in.knee = in.hip;  // a zero-length thigh
    CHECK_THROWS_WITH_AS(solve_leg(in), doctest::Contains("zero-length"), duet::Error);
    in = random_leg(rng);
    in.target.y = NAN;
    CHECK_THROWS_WITH_AS(solve_leg(in), doctest::Contains("non-finite"), duet::Error);
}
