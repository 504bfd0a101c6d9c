// The leg solver (plugins/ik/leg.h) and its C service "duet.ik.leg/1".
#include <doctest/doctest.h>

#include "ik_test_util.h"
#include "leg.h"
#include "service.h"

#include <cmath>
#include <string>

using namespace duet::ik;
using namespace duet::ik::test;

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

TEST_CASE("leg service: arrays in and out; bad input is refused with a reason") {
    const duet_ik_leg_v1* svc = leg_service();
    REQUIRE(svc->struct_size == sizeof(duet_ik_leg_v1));
    duet::Random rng(24);
    LegInput li = random_leg(rng);
    duet_ik_leg_in in{};
    auto put3 = [](double* o, glm::dvec3 v) { o[0] = v.x, o[1] = v.y, o[2] = v.z; };
    auto put4 = [](double* o, glm::dquat q) { o[0] = q.w, o[1] = q.x, o[2] = q.y, o[3] = q.z; };
    put3(in.hip, li.hip);
    put3(in.knee, li.knee);
    put3(in.ankle, li.ankle);
    put3(in.target, li.target);
    put4(in.parent_rotation, li.parent);
    put4(in.hip_rotation, li.hip_rot);
    put4(in.knee_rotation, li.knee_rot);
    put4(in.ankle_rotation, li.ankle_rot);
    in.has_toe = 1;
    put3(in.toe, *li.toe);
    in.align_foot = 1;
    put3(in.floor_normal, {0, 1, 0});
    put3(in.foot_up_local, {0, 1, 0});
    duet_ik_leg_out out{};
    REQUIRE(svc->solve(&in, &out) == DUET_IK_LEG_REACHED);
    li.align_foot = true;
    LegResult r = solve_leg(li);
    CHECK(glm::length(glm::dvec3(out.ankle[0], out.ankle[1], out.ankle[2]) - li.target) < 1e-9);
    CHECK(qdist(glm::dquat(out.knee_local[0], out.knee_local[1], out.knee_local[2], out.knee_local[3]), r.knee_local) < 1e-15);

    duet_ik_leg_out untouched{};
    in.knee[0] = in.hip[0], in.knee[1] = in.hip[1], in.knee[2] = in.hip[2];  // a zero-length thigh
    CHECK(svc->solve(&in, &untouched) == DUET_IK_LEG_BAD_INPUT);
    CHECK(std::string(svc->last_error()).find("zero-length") != std::string::npos);
    CHECK(untouched.ankle[0] == 0);
    in.target[1] = NAN;
    CHECK(svc->solve(&in, &untouched) == DUET_IK_LEG_BAD_INPUT);
    CHECK(svc->solve(nullptr, &untouched) == DUET_IK_LEG_BAD_INPUT);
}
