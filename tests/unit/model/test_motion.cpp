// Skeleton, Motion, interpolation and forward kinematics (duet/motion.h).
#include <doctest/doctest.h>

#include "duet/error.h"
#include "duet/motion.h"

#include <cmath>

using namespace duet;

namespace {
// Root at the origin, a 10 cm bone along +X, then a 5 cm bone along +X.
Motion chain() {
    Motion m;
    Joint root;
    root.name = "root";
    root.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Zrotation, Channel::Yrotation, Channel::Xrotation};
    Joint a;
    a.name = "a";
    a.parent = 0;
    a.offset = {10, 0, 0};
    a.channels = {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation};
    a.has_end_site = true;
    a.end_site = {5, 0, 0};
    m.skeleton.joints = {root, a};
    m.frame_time = 0.5;
    m.resize(3);
    return m;
}
} // namespace

TEST_CASE("skeleton look-ups and channel count") {
    Motion m = chain();
    CHECK(m.skeleton.find("a") == 1);
    CHECK(m.skeleton.find("b") == -1);
    CHECK(m.skeleton.channel_count() == 9);
    CHECK_THROWS_WITH_AS(m.skeleton.index("A"), doctest::Contains("no joint named 'A'"), Error);
    CHECK(m.frames() == 3);
    CHECK(m.duration() == doctest::Approx(1.0));
    CHECK(m.fps() == doctest::Approx(2.0));
}

TEST_CASE("forward kinematics: offsets rotate with the parent, root translates") {
    Motion m = chain();
    m.root_positions[1] = {1, 2, 3};
    m.rotation(1, 0) = glm::angleAxis(M_PI / 2, glm::dvec3(0, 0, 1));  // +X -> +Y
    WorldPose w = m.world_pose(1);
    CHECK(w.positions[0].x == doctest::Approx(1));
    CHECK(w.positions[1].x == doctest::Approx(1));
    CHECK(w.positions[1].y == doctest::Approx(12));
    glm::dvec3 tip = end_site_position(m.skeleton, w, 1);
    CHECK(tip.y == doctest::Approx(17));
    CHECK(tip.z == doctest::Approx(3));
}

TEST_CASE("interpolation: root lerped, joints slerped on the short arc, clamped outside") {
    Motion m = chain();
    m.root_positions[0] = {0, 0, 0};
    m.root_positions[1] = {10, 0, 0};
    m.rotation(0, 1) = glm::angleAxis(0.0, glm::dvec3(0, 1, 0));
    // The same rotation stored with the opposite sign must still interpolate on the short arc.
    m.rotation(1, 1) = -glm::angleAxis(M_PI / 2, glm::dvec3(0, 1, 0));
    LocalPose p = m.local_pose(0.25);  // halfway between frames 0 and 1
    CHECK(p.root.x == doctest::Approx(5));
    double angle = 2 * std::acos(std::abs(p.rotations[1].w));
    CHECK(angle == doctest::Approx(M_PI / 4));
    CHECK(m.local_pose(-3.0).root.x == doctest::Approx(0));
    CHECK(m.local_pose(100.0).root.x == doctest::Approx(m.root_positions[2].x));
    CHECK(m.local_pose(std::nan("")).root.x == doctest::Approx(0));
}

TEST_CASE("yaw convention: 0 faces +X, positive turns counter-clockwise (toward -Z)") {
    CHECK(yaw_of({1, 0, 0}) == doctest::Approx(0));
    CHECK(yaw_of({0, 0, -1}) == doctest::Approx(M_PI / 2));
    glm::dvec3 d = direction_of_yaw(-M_PI / 2);  // a right turn faces +Z (to the right)
    CHECK(d.z == doctest::Approx(1));
    CHECK(wrap_angle(3 * M_PI) == doctest::Approx(M_PI));
    CHECK(wrap_angle(-M_PI) == doctest::Approx(M_PI));
    CHECK(wrap_angle(-0.5) == doctest::Approx(-0.5));
}
