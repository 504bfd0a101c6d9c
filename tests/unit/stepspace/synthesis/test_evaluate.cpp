// evaluate: the figures react to the errors they measure.
#include <doctest/doctest.h>

#include <cmath>

#include "evaluate.h"
#include "duet/footplan_convert.h"
#include "test_plans.h"
#include "step_database.h"
#include "synthesis.h"

using namespace duet;
using namespace duet::stepspace;

TEST_CASE("segment distance") {
    using glm::dvec3;
    CHECK(segment_distance(dvec3(0, 0, 0), dvec3(10, 0, 0), dvec3(0, 5, 0), dvec3(10, 5, 0)) == doctest::Approx(5));
    CHECK(segment_distance(dvec3(-5, 0, 0), dvec3(5, 0, 0), dvec3(0, -5, 3), dvec3(0, 5, 3)) == doctest::Approx(3));
    CHECK(segment_distance(dvec3(0, 0, 0), dvec3(1, 0, 0), dvec3(4, 4, 0), dvec3(4, 8, 0)) == doctest::Approx(5));
    CHECK(segment_distance(dvec3(1, 1, 1), dvec3(1, 1, 1), dvec3(1, 1, 3), dvec3(1, 1, 3)) == doctest::Approx(2));
}

namespace {
struct Synth {
    FootplanResult fr;
    Motion leader;
};
Synth small_job() {
    const DancePlan plan = test::make_plan({{"Mambo", test::mambo(), "Mambo_P", test::mambo_p()},
                                            {"Mambo", test::mambo(), "Mambo_P", test::mambo_p()}});
    Synth s;
    s.fr = make_footplans(plan, test::steady(180, 16), {});
    s.leader = synthesize(s.fr.footplan.leader, builtin_database());
    return s;
}
} // namespace

TEST_CASE("placement and slide errors show in the figures") {
    const Synth s = small_job();
    const DancerFootplan& fp = s.fr.footplan.leader;
    const DancerEvaluation good = evaluate_dancer(s.leader, &fp, nullptr);
    CHECK(good.placement_max_cm < 0.5);
    // The whole dancer 2 cm off: every touch-down 2 cm off, no slide added.
    Motion shifted = s.leader;
    for (auto& r : shifted.root_positions) r.x += 2;
    const DancerEvaluation off = evaluate_dancer(shifted, &fp, nullptr);
    CHECK(off.placement_mean_cm == doctest::Approx(2).epsilon(0.1));
    CHECK(off.slide_mean_cm == doctest::Approx(good.slide_mean_cm).epsilon(0.01));
    // A steady skate of 10 cm/s: each stance slides 10 cm per second of stance.
    Motion skating = s.leader;
    for (int f = 0; f < skating.frames(); ++f) skating.root_positions[size_t(f)].z += 10 * f * skating.frame_time;
    const DancerEvaluation skate = evaluate_dancer(skating, &fp, nullptr);
    CHECK(skate.slide_mean_cm > good.slide_mean_cm + 1);
    CHECK(skate.root_drift_cm > good.root_drift_cm + 10);
    // Late by 3 frames: the timing says so.
    Motion late = s.leader;
    const size_t nj = size_t(late.joints());
    late.root_positions.insert(late.root_positions.begin(), 3, late.root_positions.front());
    late.rotations.insert(late.rotations.begin(), late.rotations.begin(), late.rotations.begin() + std::ptrdiff_t(3 * nj));
    const DancerEvaluation l = evaluate_dancer(late, &fp, nullptr);
    CHECK(l.timing_mean_ms >= good.timing_mean_ms + 30);
    CHECK(l.touchdowns_within_frame == 0);
}

TEST_CASE("couple figures of a translated copy") {
    const Synth s = small_job();
    Motion other = s.leader;
    for (auto& r : other.root_positions) r.x += 70;
    const CoupleEvaluation c = evaluate_couple(s.leader, other);
    CHECK(c.frames == s.leader.frames());
    CHECK(c.hip_median_cm == doctest::Approx(70));
    CHECK(c.hip_min_cm == doctest::Approx(70));
    // Parallel trunks 70 cm apart: their closest points are 70 cm apart where the trunks stand
    // upright, 70 cos(lean) where they lean along the offset (the built-in steps' trunks tilt,
    // forward by up to about 10 degrees).
    CHECK(c.trunk_min_cm <= 70 + 1e-6);
    CHECK(c.trunk_min_cm >= 70 * std::cos(15 * M_PI / 180));
    CHECK(c.legs_min_cm < 71);
    CHECK(c.facing_fraction == doctest::Approx(0));  // both face +X: one looks away
}

TEST_CASE("reference clips without a footplan: stances from contacts, contacts against beats") {
    const Synth s = small_job();
    const Song song = test::steady(180, 16);
    const DancerEvaluation e = evaluate_dancer(s.leader, nullptr, &song);
    CHECK(e.steps == 0);
    CHECK(e.stances > 4);
    CHECK(e.contact_to_beat_median_ms < 20);
    CHECK(std::isnan(e.placement_mean_cm));
    const DancerEvaluation both = combine(e, e);
    CHECK(both.stances == 2 * e.stances);
    CHECK(both.slide_mean_cm == doctest::Approx(e.slide_mean_cm));
}
