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

TEST_CASE("time warp: the four events map exactly, the rate never jumps, long stances are held") {
    const double plan[4] = {1.0, 1.5, 1.75, 2.0}, ex[4] = {0.2, 0.4, 0.6, 0.8};
    for (int i = 0; i < 4; ++i) CHECK(warp_time(plan, ex, plan[i], 10) == doctest::Approx(ex[i]));
    CHECK(warp_time(plan, ex, 0.0, 10) == doctest::Approx(0.2));
    CHECK(warp_time(plan, ex, 9.0, 10) == doctest::Approx(0.8));
    // Inside the swing, between the linear map's value and the events'.
    const double mid = warp_time(plan, ex, 1.625, 10);
    CHECK(mid > 0.4);
    CHECK(mid < 0.6);
    // Stance before 0.5 s on a 0.2 s example with a stretch limit of 1.5: 0.2 s of holding first.
    CHECK(warp_time(plan, ex, 1.1, 1.5) == doctest::Approx(0.2));
    CHECK(warp_time(plan, ex, 1.2, 1.5) == doctest::Approx(0.2));
    CHECK(warp_time(plan, ex, 1.5, 1.5) == doctest::Approx(0.4));
    // Monotonic everywhere, and the rate continuous: at lift-off and touch-down the rate from the
    // left equals the rate from the right (a piecewise-linear map jumps there: 0.4 -> 0.8 -> 0.8).
    const TimeWarp w(plan, ex, 1.5);
    double last = -1;
    for (double t = 0.9; t < 2.1; t += 0.001) {
        const double e = w.at(t);
        CHECK(e >= last - 1e-12);
        last = e;
    }
    for (double knot : {1.5, 1.75}) {
        const double h = 1e-6;
        const double left = (w.at(knot) - w.at(knot - h)) / h, right = (w.at(knot + h) - w.at(knot)) / h;
        INFO("knot " << knot);
        CHECK(left == doctest::Approx(right).epsilon(1e-3));
        CHECK(w.rate(knot) == doctest::Approx(right).epsilon(1e-3));
    }
    // At the touch-down the rate lies between the swing's (0.8) and the stance's (0.8 here, the
    // stance after 0.25 s for 0.2 s): a harmonic mean.
    CHECK(w.rate(1.75) == doctest::Approx(0.8));
}

TEST_CASE("time warp: a warped example's touch-down lands on the plan's, a squeezed stance is trimmed") {
    // A plan with short stances (a half-beat double support) and an example with long ones.
    const double plan[4] = {10.0, 10.2, 10.5, 10.7}, ex[4] = {1.0, 1.8, 2.1, 2.9};
    const TimeWarp w(plan, ex, 2.5, 1.0);
    CHECK(w.at(10.5) == doctest::Approx(2.1));  // the example's touch-down on the plan's
    CHECK(w.at(10.2) == doctest::Approx(1.8));  // and its lift-off
    // Played at most at real time: the stance before starts 0.2 s before the lift-off, the stance
    // after ends 0.2 s after the touch-down, instead of racing through 0.8 s in 0.2 s.
    CHECK(w.at(10.0) == doctest::Approx(1.6));
    CHECK(w.at(10.7) == doctest::Approx(2.3));
    for (double t = 10.0; t < 10.2; t += 0.01) CHECK(w.rate(t) <= 1.0 + 1e-9);
    for (double t = 10.5; t < 10.7; t += 0.01) CHECK(w.rate(t) <= 1.0 + 1e-9);
    // Without the limit the stances race (the old behaviour).
    const TimeWarp racing(plan, ex, 2.5);
    CHECK(racing.at(10.0) == doctest::Approx(1.0));
    CHECK(racing.rate(10.05) > 2);
    // Extrapolated before the start at the first rate (the blend samples the frames before).
    CHECK(w.extrapolated(9.9) == doctest::Approx(1.6 - 0.1 * w.rate(10.0)));
    CHECK(w.extrapolated(9.9) < w.at(10.0));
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
