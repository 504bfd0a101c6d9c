// Synthesis without lurches or slams (issue 15, item 3), on the built-in steps:
//  - a transition between examples keeps the hips' acceleration bounded (the inertialized
//    blend), where switching examples outright jerks them;
//  - a warped example's touch-down is on the plan's frame;
//  - the leg-IK correction of planted feet is reported: about nothing when the motion's feet are
//    already on their footprints, the offset when the whole dancer stands off its marks;
//  - no example step is played again while an unused near one is at hand;
//  - a foot lifted for clearance comes down at rest.
#include <doctest/doctest.h>

#include "evaluate.h"
#include "contacts.h"
#include "leg_plant.h"
#include "duet/footplan_convert.h"
#include "test_plans.h"
#include "step_database.h"
#include "synthesis.h"

#include <algorithm>
#include <cmath>
#include <set>

using namespace duet;
using namespace duet::stepspace;

namespace {

FootplanResult eight_bars() {
    return make_footplans(test::make_plan({{"Mambo", test::mambo(), "Mambo_P", test::mambo_p()},
                                           {"TurnRight", test::turn_right(), "Mambo_P", test::mambo_p()},
                                           {"Pasito", test::pasito(), "Mambo_P", test::mambo_p()},
                                           {"Mambo", test::mambo(), "Mambo_P", test::mambo_p()}}),
                          test::steady(180, 32, 0.5), {});
}

// The largest acceleration of the root (cm/s²), second differences low-passed over three frames
// (a [1 2 1] / 4 kernel, as the figures low-pass before their percentiles).
double peak_root_acceleration(const Motion& m) {
    const double dt = m.frame_time;
    std::vector<glm::dvec3> acc;
    for (int f = 1; f + 1 < m.frames(); ++f)
        acc.push_back((m.root_positions[size_t(f + 1)] - 2.0 * m.root_positions[size_t(f)] + m.root_positions[size_t(f - 1)]) / (dt * dt));
    double peak = 0;
    for (size_t f = 1; f + 1 < acc.size(); ++f) peak = std::max(peak, glm::length(0.25 * acc[f - 1] + 0.5 * acc[f] + 0.25 * acc[f + 1]));
    return peak;
}

} // namespace

TEST_CASE("a transition between examples keeps the hips' acceleration bounded") {
    const FootplanResult fr = eight_bars();
    const StepDatabase db = builtin_database();
    SynthesisOptions blended, switched;
    switched.blend_time = 0;  // the next example takes over outright
    const double smooth = peak_root_acceleration(synthesize(fr.footplan.leader, db, blended));
    const double jerky = peak_root_acceleration(synthesize(fr.footplan.leader, db, switched));
    MESSAGE("peak root acceleration: blended " << smooth << " cm/s², switched outright " << jerky << " cm/s²");
    // Real salsa hips: a p99 of about 690 cm/s² (issue 15); the built-in steps' own peaks are
    // below 1500 (measured: 1080 blended; an outright switch: 11000).
    CHECK(smooth <= 1500);
    CHECK(jerky >= 2 * smooth);
}

TEST_CASE("a warped example's touch-down lands on the plan's frame") {
    const FootplanResult fr = eight_bars();
    const DancerFootplan& fp = fr.footplan.leader;
    const Motion m = synthesize(fp, builtin_database());
    const DancerEvaluation e = evaluate_dancer(m, &fp, nullptr);
    CHECK(e.steps == int(fp.steps.size()));
    CHECK(e.touchdowns_within_frame == e.steps);
    CHECK(e.placement_max_cm <= 0.5);
}

TEST_CASE("leg-IK correction of planted feet is reported, and non-zero when the feet are off their marks") {
    const FootplanResult fr = eight_bars();
    const DancerFootplan& fp = fr.footplan.leader;
    SynthesisReport report;
    const Motion m = synthesize(fp, builtin_database(), {}, &report);
    // Every stance of both feet: the plan's steps' touch-downs plus the two first stances.
    CHECK(report.plant.plants == int(fp.steps.size()) + 2);
    CHECK(report.plant.correction_mean_cm >= 0);
    CHECK(report.plant.correction_max_cm >= report.plant.correction_mean_cm);
    // Planted again, the synthesized motion needs almost no correction: its feet are on the marks.
    Motion again = m;
    const PlantReport on = plant_feet(again, fp);
    MESSAGE("correction: synthesis " << report.plant.correction_mean_cm << " / " << report.plant.correction_max_cm
                                     << " cm, replanted " << on.correction_mean_cm << " / " << on.correction_max_cm << " cm");
    CHECK(on.correction_max_cm <= 0.5);
    // The whole dancer 6 cm off to the side: every planted foot is pulled back by about 6 cm.
    Motion off = m;
    for (auto& r : off.root_positions) r.z += 6;
    const PlantReport pulled = plant_feet(off, fp);
    CHECK(pulled.correction_mean_cm == doctest::Approx(6).epsilon(0.1));
    CHECK(pulled.correction_max_cm >= 6 - 0.5);
}

TEST_CASE("an example step is not played again while an unused near one is at hand") {
    const FootplanResult fr = eight_bars();
    const StepDatabase db = builtin_database();
    SynthesisOptions fresh, repeat;
    repeat.repetition = 0;
    SynthesisReport rf, rr;
    synthesize(fr.footplan.leader, db, fresh, &rf);
    synthesize(fr.footplan.leader, db, repeat, &rr);
    auto distinct = [](const SynthesisReport& r) {
        std::set<int> s;
        for (const ChosenStep& c : r.chosen) s.insert(c.step);
        return int(s.size());
    };
    MESSAGE("distinct examples in " << rf.chosen.size() << " steps: " << distinct(rf) << " with the repetition cost, " << distinct(rr)
                                    << " without");
    CHECK(distinct(rf) > distinct(rr));
}

TEST_CASE("a foot lifted for clearance comes down onto the floor at rest, not slammed") {
    const FootplanResult fr = eight_bars();
    const DancerFootplan& fp = fr.footplan.leader;
    SynthesisOptions o;
    o.min_clearance = 10;  // every swing gets the clearance bump
    const Motion m = synthesize(fp, builtin_database(), o);
    const FootJoints legs[2] = {find_foot_joints(m.skeleton, Foot::Left), find_foot_joints(m.skeleton, Foot::Right)};
    double worst = 0;
    for (const Footstep& s : fp.steps) {
        const int f = int(std::ceil(s.touch_down / m.frame_time - 1e-9));
        if (f < 1 || f >= m.frames()) continue;
        const int ankle = legs[int(s.foot)].ankle;
        const double drop = m.world_pose(f - 1).positions[size_t(ankle)].y - m.world_pose(f).positions[size_t(ankle)].y;
        worst = std::max(worst, drop);
    }
    MESSAGE("largest ankle drop in the frame before a touch-down: " << worst << " cm");
    // A 10 cm bump of 27/4 u (1 - u)² over a 0.17 s swing at 60 fps ends with a frame of about
    // 0.6 cm (36 cm/s); the steep 1 - w^6 it replaced dropped 7 cm in that frame (420 cm/s).
    CHECK(worst <= 1.5);
}

TEST_CASE("a planted foot keeps the example's heel rise, rolling about its still ball") {
    const FootplanResult fr = eight_bars();
    const DancerFootplan& fp = fr.footplan.leader;
    const Motion m = synthesize(fp, builtin_database());
    const double dt = m.frame_time;
    double toe_path_max = 0, ankle_path_max = 0, pitch_range_max = 0;
    for (int s = 0; s < 2; ++s) {
        const FootJoints j = find_foot_joints(m.skeleton, Foot(s));
        double from = 0;
        auto stance = [&](double a, double b) {
            const int fa = int(std::ceil(a / dt - 1e-9)), fb = std::min(m.frames() - 1, int(std::floor(b / dt + 1e-9)));
            double toe = 0, ankle = 0, lo = 1e300, hi = -1e300;
            for (int f = fa; f <= fb; ++f) {
                const WorldPose w = m.world_pose(f);
                const glm::dvec3 d = w.positions[size_t(j.toe)] - w.positions[size_t(j.ankle)];
                const double pitch = std::atan2(-d.y, std::hypot(d.x, d.z)) * 180 / M_PI;
                lo = std::min(lo, pitch), hi = std::max(hi, pitch);
                if (f == fb) continue;
                const WorldPose v = m.world_pose(f + 1);
                const glm::dvec3 dt_ = v.positions[size_t(j.toe)] - w.positions[size_t(j.toe)];
                const glm::dvec3 da = v.positions[size_t(j.ankle)] - w.positions[size_t(j.ankle)];
                toe += std::hypot(dt_.x, dt_.z), ankle += std::hypot(da.x, da.z);
            }
            toe_path_max = std::max(toe_path_max, toe), ankle_path_max = std::max(ankle_path_max, ankle);
            if (fb > fa) pitch_range_max = std::max(pitch_range_max, hi - lo);
        };
        for (const Footstep& st : fp.steps) {
            if (int(st.foot) != s) continue;
            stance(from, st.lift_off);
            from = st.touch_down;
        }
    }
    MESSAGE("planted feet: pitch range up to " << pitch_range_max << " deg, ankle path up to " << ankle_path_max << " cm, ball path up to "
                                               << toe_path_max << " cm");
    // The built-in steps raise the heel before each lift-off (3.7 degrees and 0.34 cm of ankle
    // travel within these short stances); held flat, neither would change while planted.
    CHECK(pitch_range_max >= 2);
    CHECK(ankle_path_max >= 0.2);
    CHECK(toe_path_max <= 0.05);
    // The slide is the contact point's: the rolling foot does not slide.
    const DancerEvaluation e = evaluate_dancer(m, &fp, nullptr);
    CHECK(e.slide_max_cm <= 0.05);
}
