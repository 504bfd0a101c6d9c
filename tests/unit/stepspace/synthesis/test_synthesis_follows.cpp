// Synthesis follows its examples (issue 21): without ../shared, on the built-in steps.
//  - the touch-down lands on the first frame at or after the beat, also when the beats fall
//    between frames (173 bpm at 60 fps), and evaluate measures it to the millisecond;
//  - between lift-off and touch-down, with the transition blend off, the pelvis heading and the
//    upper body are those of the chosen example, aligned onto the planned support and
//    time-warped: checked against the example clip itself, not through synthesis;
//  - the dancers face each other most of the time;
//  - consecutive steps are blended (no jump in the trunk at a step's start);
//  - the chosen example is the nearest of the k candidates when continuity and repetition do not count.
#include <doctest/doctest.h>

#include "evaluate.h"
#include "example_clip.h"
#include "duet/footplan_convert.h"
#include "test_plans.h"
#include "step_database.h"
#include "steps.h"
#include "step_warp.h"
#include "synthesis.h"

#include <algorithm>
#include <cmath>

using namespace duet;
using namespace duet::stepspace;

namespace {

constexpr double kDeg = M_PI / 180.0;

DancePlan three_moves() {
    return test::make_plan({{"Mambo", test::mambo(), "Mambo_P", test::mambo_p()},
                            {"TurnRight", test::turn_right(), "Mambo_P", test::mambo_p()},
                            {"Mambo", test::mambo(), "Mambo_P", test::mambo_p()},
                            {"Pasito", test::pasito(), "Mambo_P", test::mambo_p()}});
}

double quat_angle_deg(const glm::dquat& a, const glm::dquat& b) {
    const double d = std::min(1.0, std::abs(glm::dot(glm::normalize(a), glm::normalize(b))));
    return 2 * std::acos(d) / kDeg;
}

// The upper-body joints leg IK never touches.
const char* const kUpper[] = {"Spine", "Spine1", "Neck", "Head", "LeftShoulder", "LeftArm", "LeftForeArm",
                              "RightShoulder", "RightArm", "RightForeArm"};

// Between lift-off and touch-down the synthesized pelvis and upper body are the example's to
// round-off (measured: 1e-13 cm, 1e-12 deg); the bounds leave room for another compiler only.
constexpr double kPelvisDeg = 0.1, kJointDeg = 0.1;
constexpr double kEarlyRest = 0.010;  // s: see the touch-down case
// The largest change from one frame to the next over the plan, at 60 fps: measured 3.0 cm and
// 11.0 degrees for the root (the turns), 3.0 degrees for an upper-body joint; without the crossfade
// the step boundaries jump by 12.9 cm, 37 degrees and 9.2 degrees.
constexpr double kRootStepBound = 5, kRootTurnBound = 16, kJointStepBound = 5;

} // namespace

TEST_CASE("touch-downs on beats that fall between frames (173 bpm at 60 fps): where the foot comes to rest, to 1 ms") {
    const Song song = test::steady(173, 32, 0.5);
    const FootplanResult fr = make_footplans(three_moves(), song, {});
    const StepDatabase db = builtin_database();
    for (const DancerFootplan* fp : {&fr.footplan.leader, &fr.footplan.partner}) {
        INFO("dancer " << fp->dancer);
        const Motion m = synthesize(*fp, db);
        REQUIRE(m.fps() == doctest::Approx(60));
        const DancerEvaluation e = evaluate_dancer(m, fp, &song);
        REQUIRE(e.timing_ms.size() == fp->steps.size());
        REQUIRE(fp->steps.size() > 20);
        int between = 0;
        for (size_t i = 0; i < fp->steps.size(); ++i) {
            const double t = fp->steps[i].touch_down;
            // The touch-down is the first frame at which the foot is at rest (within 0.5 mm,
            // evaluate.cpp kRest). Synthesis puts the example's rest on the beat, so that is the
            // first frame at or after the beat, or the frame before it when that frame is only a
            // few ms before the beat (the foot, slowing down to land, is then already within half
            // a millimetre: up to 1.6 ms with the old built-in steps, 3.9 ms with the heel
            // strike, 7.8 ms with today's flat landing, whose last descent is slow; 8.7 ms since
            // the synthesis takes the built-in mambo back step's touch-down where its foot comes
            // to rest, two 30 fps frames after its detected contact: its last frame comes down
            // 2.8 mm, played at 0.9 of its speed here). A detection one frame late (+16.7 ms)
            // matches neither.
            const double after = std::ceil(t / m.frame_time - 1e-9) * m.frame_time, before = after - m.frame_time;
            if (std::abs(after - t) > 0.002) ++between;
            const double measured = t + e.timing_ms[i] / 1000;
            INFO("step " << i << " at " << t << " s, measured " << e.timing_ms[i] << " ms, frame after " << (after - t) * 1000);
            const bool on_after = std::abs(measured - after) <= 0.001;
            const bool on_before = std::abs(measured - before) <= 0.001 && t - before <= kEarlyRest;
            CHECK((on_after || on_before));
        }
        CHECK(between >= int(fp->steps.size()) / 2);  // the song really does fall between frames
        CHECK(e.touchdowns_found == e.steps);
    }
}

TEST_CASE("pelvis heading and upper body between lift-off and touch-down are the aligned, time-warped example's") {
    const Song song = test::steady(180, 32, 0.5);
    const FootplanResult fr = make_footplans(three_moves(), song, {});
    const StepDatabase db = builtin_database();
    const DancerFootplan& fp = fr.footplan.leader;
    SynthesisOptions o;
    o.blend_time = 0;  // no transition offset: the example itself (the blend has its own test)
    SynthesisReport report;
    const Motion m = synthesize(fp, db, o, &report);
    REQUIRE(report.chosen.size() == fp.steps.size());
    int checked = 0;
    double worst_yaw = 0, worst_joint = 0;
    for (size_t i = 1; i + 1 < fp.steps.size(); ++i) {
        const Footstep& s = fp.steps[i];
        const Step& ex = db.steps()[size_t(report.chosen[i].step)];
        if (ex.mirrored) continue;                            // the unmirrored examples suffice here
        const double t = 0.5 * (s.lift_off + s.touch_down);   // mid-swing: the support foot's mid-stance
        // The step plays from the middle of its double support with the previous one to the middle of the next's.
        const double from = 0.5 * (s.start + std::max(s.start, fp.steps[i - 1].end));
        const double to = 0.5 * (fp.steps[i + 1].start + std::max(fp.steps[i + 1].start, s.end));
        if (t < from || t >= to) continue;
        // The example's own time line mapped onto the plan's (step_warp.h, its own tests in
        // test_step_warp.cpp); the example's touch-down is where its foot came to rest
        // (ExampleClip::rest_onset, up to three frames before the detected contact).
        const Motion& clip = *db.motion(ex.clip);
        const int touch = std::max(ex.lift_off, ExampleClip(db.motion(ex.clip), m.skeleton).rest_onset(ex.touch_down, ex.foot));
        const double dt = clip.frame_time;
        const double pt[4] = {s.start, s.lift_off, s.touch_down, s.end}, et[4] = {ex.start * dt, ex.lift_off * dt, touch * dt, ex.end * dt};
        const double te = TimeWarp(pt, et, o.max_stretch, o.max_squeeze).at(t);
        const WorldPose we = clip.world_pose(te);
        const int f = int(std::lround(t / m.frame_time));
        REQUIRE(std::abs(f * m.frame_time - t) < 1e-6);  // 180 bpm at 60 fps: mid-swing is on a frame
        const WorldPose wo = m.world_pose(f);
        // The example's pelvis turned by the step's alignment (align_step, step_warp.h). Its
        // position is not the example's: the root follows the feet's low-passed correction
        // (leg_plant.cpp).
        const Rigid2D align = align_step(ex.sup, ex.f0, ex.f1, s.sup, s.f0, s.f1, o.fit_weight);
        const double ye = wrap_angle(pelvis_yaw(clip.skeleton, we) + align.yaw), yo = pelvis_yaw(m.skeleton, wo);
        INFO("step " << i << " at " << t << " s: pelvis heading of the aligned example " << ye / kDeg << " deg, synthesized "
                     << yo / kDeg << " deg");
        const double yaw = std::abs(wrap_angle(ye - yo)) / kDeg;
        CHECK(yaw <= kPelvisDeg);
        worst_yaw = std::max(worst_yaw, yaw);
        // The upper body: each joint's local rotation.
        const LocalPose le = clip.local_pose(te), lo = m.local_pose(double(f) * m.frame_time);
        for (const char* name : kUpper) {
            const int je = clip.skeleton.find(name), jo = m.skeleton.find(name);
            if (je < 0 || jo < 0) continue;
            const double d = quat_angle_deg(le.rotations[size_t(je)], lo.rotations[size_t(jo)]);
            INFO(name);
            CHECK(d <= kJointDeg);
            worst_joint = std::max(worst_joint, d);
        }
        ++checked;
    }
    MESSAGE("checked " << checked << " steps: pelvis heading off by " << worst_yaw << " deg; upper-body joints by " << worst_joint
                       << " deg at most");
    CHECK(checked >= 8);
}

TEST_CASE("the dancers face each other at least 80% of the time") {
    const Song song = test::steady(180, 32, 0.5);
    const FootplanResult fr = make_footplans(three_moves(), song, {});
    const StepDatabase db = builtin_database();
    const Motion leader = synthesize(fr.footplan.leader, db);
    const Motion partner = synthesize(fr.footplan.partner, db);
    const CoupleEvaluation c = evaluate_couple(leader, partner);
    MESSAGE("facing " << c.facing_fraction * 100 << " % of the time");
    CHECK(c.facing_fraction >= 0.8);
}

TEST_CASE("steps are crossfaded: the trunk never jumps from one frame to the next") {
    const Song song = test::steady(180, 32, 0.5);
    const FootplanResult fr = make_footplans(three_moves(), song, {});
    const Motion m = synthesize(fr.footplan.leader, builtin_database());
    const int spine = m.skeleton.find("Spine1") >= 0 ? m.skeleton.find("Spine1") : m.skeleton.find("Spine");
    REQUIRE(spine >= 0);
    double root_step = 0, root_turn = 0, joint_step = 0;
    LocalPose prev = m.local_pose(0.0);
    for (int f = 1; f < m.frames(); ++f) {
        const LocalPose p = m.local_pose(f * m.frame_time);
        root_step = std::max(root_step, glm::length(p.root - prev.root));
        for (const char* name : kUpper) {
            const int j = m.skeleton.find(name);
            if (j >= 0) joint_step = std::max(joint_step, quat_angle_deg(p.rotations[size_t(j)], prev.rotations[size_t(j)]));
        }
        root_turn = std::max(root_turn, quat_angle_deg(p.rotations[0], prev.rotations[0]));
        prev = p;
    }
    MESSAGE("largest change from one frame to the next: root " << root_step << " cm, " << root_turn << " deg, upper body "
                                                              << joint_step << " deg");
    CHECK(root_turn <= kRootTurnBound);
    CHECK(root_step <= kRootStepBound);
    CHECK(joint_step <= kJointStepBound);
}

TEST_CASE("with continuity and repetition off, the chosen example is the nearest of the k candidates") {
    const Song song = test::steady(180, 32, 0.5);
    const FootplanResult fr = make_footplans(three_moves(), song, {});
    const StepDatabase db = builtin_database();
    SynthesisOptions one, eight;
    one.candidates = 1, one.continuity = 0, one.variety = 0, one.repetition = 0;
    eight = one;
    eight.candidates = 8;
    SynthesisReport r1, r8;
    synthesize(fr.footplan.leader, db, one, &r1);
    synthesize(fr.footplan.leader, db, eight, &r8);
    REQUIRE(r1.chosen.size() == r8.chosen.size());
    for (size_t i = 0; i < r1.chosen.size(); ++i) {
        INFO("step " << i);
        CHECK(r8.chosen[i].distance == doctest::Approx(r1.chosen[i].distance).epsilon(1e-12));
    }
}
