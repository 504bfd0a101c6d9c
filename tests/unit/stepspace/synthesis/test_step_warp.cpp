// Alignment, time warp and mirroring helpers of synthesis.
#include <doctest/doctest.h>

#include "example_clip.h"
#include "procedural_steps.h"
#include "step_warp.h"
#include "steps.h"

#include <cmath>

using namespace duet;
using namespace duet::stepspace;

TEST_CASE("the 2-D rigid fit recovers a rotation and translation of the floor") {
    Rigid2D truth;
    truth.yaw = 0.7, truth.tx = 12, truth.tz = -30;
    std::vector<glm::dvec2> from{{0, 0}, {20, 5}, {-7, 13}}, to;
    for (const auto& p : from) {
        const glm::dvec3 q = truth.apply(glm::dvec3(p.x, 0, p.y));
        to.push_back({q.x, q.z});
    }
    const Rigid2D fit = fit_rigid_2d(from, to, {1, 2, 0.5});
    CHECK(fit.yaw == doctest::Approx(0.7));
    CHECK(fit.tx == doctest::Approx(12));
    CHECK(fit.tz == doctest::Approx(-30));
    // The rotation agrees with the yaw convention: a heading turns by the same angle.
    const FootPlacement p = fit.apply(FootPlacement{1, 2, 0.1});
    CHECK(p.yaw == doctest::Approx(0.8));
    const glm::dvec3 d = fit.rotation() * direction_of_yaw(0.1);
    CHECK(yaw_of(d) == doctest::Approx(0.8));
    CHECK_THROWS(fit_rigid_2d(from, to, {0, 0, 0}));
}

TEST_CASE("aligning on the support footprint puts it exactly on the planned one") {
    const FootPlacement es{30, 40, 1.0}, e0{10, 50, 1.0}, e1{35, 20, 1.2};
    const FootPlacement s{0, 10, 0}, f0{0, -10, 0}, f1{20, -10, 0};
    const Rigid2D a = align_step(es, e0, e1, s, f0, f1, 0);
    const FootPlacement got = a.apply(es);
    CHECK(got.x == doctest::Approx(0).epsilon(1e-9).scale(1));
    CHECK(got.z == doctest::Approx(10));
    CHECK(std::abs(wrap_angle(got.yaw)) < 1e-9);
}

TEST_CASE("time warp: the four events map exactly, segments linearly, long stances are held") {
    const double plan[4] = {1.0, 1.5, 1.75, 2.0}, ex[4] = {0.2, 0.4, 0.6, 0.8};
    for (int i = 0; i < 4; ++i) CHECK(warp_time(plan, ex, plan[i], 10) == doctest::Approx(ex[i]));
    CHECK(warp_time(plan, ex, 1.625, 10) == doctest::Approx(0.5));
    CHECK(warp_time(plan, ex, 0.0, 10) == doctest::Approx(0.2));
    CHECK(warp_time(plan, ex, 9.0, 10) == doctest::Approx(0.8));
    // Stance before 0.5 s on a 0.2 s example with a stretch limit of 1.5: 0.2 s of holding first.
    CHECK(warp_time(plan, ex, 1.1, 1.5) == doctest::Approx(0.2));
    CHECK(warp_time(plan, ex, 1.2, 1.5) == doctest::Approx(0.2));
    CHECK(warp_time(plan, ex, 1.35, 1.5) == doctest::Approx(0.3));
    CHECK(warp_time(plan, ex, 1.5, 1.5) == doctest::Approx(0.4));
    // Monotonic everywhere.
    double last = -1;
    for (double t = 0.9; t < 2.1; t += 0.01) {
        const double e = warp_time(plan, ex, t, 1.5);
        CHECK(e >= last - 1e-12);
        last = e;
    }
}

TEST_CASE("mirror names and a mirrored clip's feet") {
    CHECK(mirror_name("LeftFoot") == "RightFoot");
    CHECK(mirror_name("RightUpLeg") == "LeftUpLeg");
    CHECK(mirror_name("LThumb") == "RThumb");
    CHECK(mirror_name("RHipJoint") == "LHipJoint");
    CHECK(mirror_name("LowerBack") == "LowerBack");
    CHECK(mirror_name("Hips") == "Hips");

    const ProceduralClip c = make_procedural_clip("m", {{0, 20, -20, 30}});
    auto motion = std::make_shared<Motion>(c.motion);
    const ExampleClip clip(motion, motion->skeleton);
    const FootJoints lf = find_foot_joints(motion->skeleton, Foot::Left), rf = find_foot_joints(motion->skeleton, Foot::Right);
    LocalPose pose;
    for (double t : {0.0, 0.4, 0.7}) {
        clip.sample(t, false, pose);
        const WorldPose w = forward_kinematics(motion->skeleton, pose);
        clip.sample(t, true, pose);
        const WorldPose m = forward_kinematics(motion->skeleton, pose);
        // The mirrored left ankle is the reflection of the right one (the model is symmetric).
        for (auto [a, b] : {std::pair{lf.ankle, rf.ankle}, std::pair{rf.toe, lf.toe}}) {
            const FootPlacement want = clip.placement({w.positions[size_t(b)].x, w.positions[size_t(b)].z, 0}, true);
            CHECK(m.positions[size_t(a)].x == doctest::Approx(want.x).epsilon(1e-6));
            CHECK(m.positions[size_t(a)].z == doctest::Approx(want.z).epsilon(1e-6));
            CHECK(m.positions[size_t(a)].y == doctest::Approx(w.positions[size_t(b)].y).epsilon(1e-6));
        }
        // Headings reflect too.
        const double yaw = yaw_of(w.positions[size_t(rf.toe)] - w.positions[size_t(rf.ankle)]);
        const double myaw = yaw_of(m.positions[size_t(lf.toe)] - m.positions[size_t(lf.ankle)]);
        CHECK(std::abs(wrap_angle(myaw - clip.placement({0, 0, yaw}, true).yaw)) < 1e-6);
    }
}
