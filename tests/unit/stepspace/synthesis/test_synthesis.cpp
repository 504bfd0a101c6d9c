// StepSpace synthesis: the goals of the issue, measured by evaluate, on a generated plan.
#include <doctest/doctest.h>

#include "duet/bvh.h"
#include "evaluate.h"
#include "naturalness.h"
#include "duet/footplan_convert.h"
#include "test_plans.h"
#include "step_database.h"
#include "synthesis.h"
#include "test_support.h"

#include "duet/error.h"
#include "duet/files.h"

#ifdef DUET_HAVE_DANCEPLAN_CORE
#include "generate.h"
#include "moves.h"
#include "rules.h"
#include "steady_song.h"
#endif

#include <filesystem>

using namespace duet;
using namespace duet::stepspace;

namespace {

struct Job {
    Song song;
    DancePlan plan;
};

// A plan from the real generator on the project's salsa rules when it is built, else a
// hand-made sequence of the same moves.
Job make_job(int beats, uint64_t seed) {
    Job j;
#ifdef DUET_HAVE_DANCEPLAN_CORE
    const std::string dir = test::source_dir() + "/media/salsa/";
    if (std::filesystem::exists(dir + "rules.xml")) {
        j.song = danceplan::steady_song(180, beats);
        const danceplan::Rules rules = danceplan::load_rules(read_file(dir + "rules.xml"), dir + "rules.xml");
        const danceplan::MoveSet moves = danceplan::load_moves(read_file(dir + "moves.xml"), dir + "moves.xml");
        danceplan::GenerateOptions o;
        o.seed = seed;
        j.plan = danceplan::generate(j.song, rules, moves, o);
        return j;
    }
#endif
    (void)seed;
    std::vector<test::MovePair> moves;
    while (int(moves.size()) * 8 + 8 <= beats) {
        const size_t k = moves.size() % 3;
        moves.push_back(k == 0 ? test::MovePair{"Mambo", test::mambo(), "Mambo_P", test::mambo_p()}
                        : k == 1 ? test::MovePair{"TurnRight", test::turn_right(), "Mambo_P", test::mambo_p()}
                                 : test::MovePair{"Pasito", test::pasito(), "Mambo_P", test::mambo_p()});
    }
    j.plan = test::make_plan(moves);
    j.song = test::steady(180, beats, 0.5);
    return j;
}

void check_goals(const DancerEvaluation& e, const DancerFootplan& fp, double frame_time) {
    INFO("dancer " << fp.dancer);
    REQUIRE(e.steps == int(fp.steps.size()));
    CHECK(e.steps > 20);
    // Every touch-down found, each within one frame of its beat.
    CHECK(e.touchdowns_found == e.steps);
    CHECK(e.touchdowns_within_frame == e.steps);
    CHECK(e.timing_max_ms <= frame_time * 1000 + 1e-6);
    CHECK(e.placement_mean_cm <= 1.0);
    CHECK(e.placement_max_cm <= 3.0);
    CHECK(e.heading_error_max_deg <= 3.0);
    CHECK(e.slide_mean_cm <= 0.5);
}

} // namespace

TEST_CASE("synthesis with the built-in steps meets the goals on a generated plan") {
    const Job job = make_job(96, 11);
    const FootplanResult fr = make_footplans(job.plan, job.song, {});
    const StepDatabase db = builtin_database();
    REQUIRE(db.size() > 0);
    SynthesisReport rl, rp;
    const Motion leader = synthesize(fr.footplan.leader, db, {}, &rl);
    const Motion partner = synthesize(fr.footplan.partner, db, {}, &rp);
    CHECK(leader.fps() == doctest::Approx(60));
    CHECK(leader.duration() == doctest::Approx(fr.footplan.leader.duration).epsilon(0.01));
    CHECK(rl.chosen.size() == fr.footplan.leader.steps.size());
    CHECK(rl.plant.max_miss < 0.5);
    const DancerEvaluation el = evaluate_dancer(leader, &fr.footplan.leader, &job.song);
    const DancerEvaluation ep = evaluate_dancer(partner, &fr.footplan.partner, &job.song);
    check_goals(el, fr.footplan.leader, leader.frame_time);
    check_goals(ep, fr.footplan.partner, partner.frame_time);
    const CoupleEvaluation c = evaluate_couple(leader, partner);
    MESSAGE("leader: placement " << el.placement_mean_cm << " / " << el.placement_max_cm << " cm, slide " << el.slide_mean_cm
                                 << " cm, timing " << el.timing_mean_ms << " / " << el.timing_max_ms << " ms; couple: trunk "
                                 << c.trunk_min_cm << " cm, hips median " << c.hip_median_cm << " (p5 " << c.hip_p5_cm << ") cm");
    CHECK(c.trunk_min_cm >= 20);
    CHECK(c.hip_median_cm >= 55);
    CHECK(c.hip_median_cm <= 90);
    CHECK(c.hip_p5_cm >= 40);
    // The dancers stay where the plan puts them: no wandering off. A place change (media/salsa's
    // cross-body lead, dile que no) carries the partner across the slot, up to about 160 cm from
    // where she started; the leader steps out of it, about 60 cm.
    CHECK(el.root_wander_cm < 90);
    CHECK(ep.root_wander_cm < 180);
}

TEST_CASE("synthesis is deterministic: same inputs and seed, the same BVH bytes") {
    const Job job = make_job(40, 5);
    const FootplanResult fr = make_footplans(job.plan, job.song, {});
    const StepDatabase db = builtin_database();
    SynthesisOptions o;
    o.seed = 9;
    o.variety = 0.5;  // let the seed matter
    const std::string a = format_bvh(synthesize(fr.footplan.leader, db, o));
    const std::string b = format_bvh(synthesize(fr.footplan.leader, db, o));
    CHECK(a == b);
    o.fps = 30;
    const Motion m30 = synthesize(fr.footplan.leader, db, o);
    CHECK(m30.fps() == doctest::Approx(30));
    CHECK(format_bvh(m30) != a);
}

TEST_CASE("a dancer without steps stands still on its neutral stance") {
    const DancePlan plan = test::make_plan({{"Pasito", test::pasito(), "Pasito_P", {}}});
    const FootplanResult fr = make_footplans(plan, test::steady(180, 8), {});
    REQUIRE(fr.footplan.partner.steps.empty());
    const Motion m = synthesize(fr.footplan.partner, builtin_database());
    const DancerEvaluation e = evaluate_dancer(m, &fr.footplan.partner, nullptr);
    CHECK(e.stances == 2);
    CHECK(e.slide_max_cm < 0.01);
    const WorldPose w = m.world_pose(m.frames() / 2);
    const int ankle = find_foot_joints(m.skeleton, Foot::Left).ankle;
    CHECK(w.positions[size_t(ankle)].x == doctest::Approx(fr.footplan.partner.left.x).epsilon(1e-6));
    CHECK(w.positions[size_t(ankle)].z == doctest::Approx(fr.footplan.partner.left.z).epsilon(1e-6));
}

TEST_CASE("bad synthesis options are refused") {
    const DancePlan plan = test::make_plan({{"Mambo", test::mambo(), "Mambo_P", test::mambo_p()}});
    const FootplanResult fr = make_footplans(plan, test::steady(180, 8), {});
    SynthesisOptions o;
    o.fps = 0;
    CHECK_THROWS_WITH_AS(synthesize(fr.footplan.leader, builtin_database(), o), doctest::Contains("fps"), Error);
    CHECK_THROWS_WITH_AS(synthesize(fr.footplan.leader, StepDatabase{}), doctest::Contains("empty"), Error);
    // Each range in one place (SynthesisOptions::validate, used by the Lua binding too), named.
    struct Case { void (*set)(SynthesisOptions&); const char* message; };
    const Case cases[] = {
        {[](SynthesisOptions& x) { x.fps = 2000; }, "synthesize: fps 2000 (expected frames per second, 0 < fps <= 1000)"},
        {[](SynthesisOptions& x) { x.candidates = 1001; }, "synthesize: candidates 1001 (expected an integer from 1 to 1000)"},
        {[](SynthesisOptions& x) { x.repetition = -1; }, "synthesize: repetition -1 (expected a number, 0 or more)"},
        {[](SynthesisOptions& x) { x.max_squeeze = 0.5; }, "synthesize: max_squeeze 0.5 (expected a number, 1 or more)"},
        {[](SynthesisOptions& x) { x.blend_time = 6; }, "synthesize: blend_time 6 (expected seconds from 0 to 5)"},
    };
    for (const Case& c : cases) {
        SynthesisOptions x;
        c.set(x);
        CHECK_THROWS_WITH_AS(x.validate(), c.message, Error);
    }
    CHECK_NOTHROW(SynthesisOptions{}.validate());
}

TEST_CASE("synthesis with the CMU salsa clips, leader clips for the leader and follower clips for the partner" * doctest::test_suite("needs_mocap")) {
    const std::string dir = test::require_shared("mocap/cmu_60_01_salsa_leader.bvh") + "/mocap/";
    const StepDatabase db = StepDatabase::from_files({dir + "cmu_60_02_salsa_leader.bvh", dir + "cmu_60_03_salsa_leader.bvh",
                                                      dir + "cmu_61_02_salsa_follower.bvh", dir + "cmu_61_03_salsa_follower.bvh"});
    const Job job = make_job(64, 3);
    const FootplanResult fr = make_footplans(job.plan, job.song, {});
    SynthesisReport rl, rp;
    const Motion leader = synthesize(fr.footplan.leader, db, {}, &rl);
    const Motion partner = synthesize(fr.footplan.partner, db, {}, &rp);
    CHECK(rl.role == "leader");
    CHECK(rp.role == "partner");
    for (const ChosenStep& c : rl.chosen) CHECK(db.clips()[size_t(db.steps()[size_t(c.step)].clip)].path.find("leader") != std::string::npos);
    for (const ChosenStep& c : rp.chosen) CHECK(db.clips()[size_t(db.steps()[size_t(c.step)].clip)].path.find("follower") != std::string::npos);
    const DancerEvaluation el = evaluate_dancer(leader, &fr.footplan.leader, &job.song);
    const DancerEvaluation ep = evaluate_dancer(partner, &fr.footplan.partner, &job.song);
    const CoupleEvaluation c = evaluate_couple(leader, partner);
    MESSAGE("CMU leader: placement " << el.placement_mean_cm << " / " << el.placement_max_cm << " cm, slide " << el.slide_mean_cm
                                     << " cm, timing found " << el.touchdowns_found << "/" << el.steps << " within frame "
                                     << el.touchdowns_within_frame << "; couple trunk " << c.trunk_min_cm << " hips "
                                     << c.hip_median_cm);
    check_goals(el, fr.footplan.leader, leader.frame_time);
    check_goals(ep, fr.footplan.partner, partner.frame_time);
    CHECK(c.trunk_min_cm >= 20);
}

// Issue 15's naturalness figures of a built-in duet against the CMU couples 01-08: the goals
// the built-in steps reach are asserted; the ones they do not reach yet are held at today's
// figures with a margin, so that a change making them worse fails (the goal in the comment).
TEST_CASE("naturalness of a built-in duet against the CMU couples" * doctest::test_suite("needs_mocap")) {
    const std::string dir = test::require_shared("mocap/cmu_60_08_salsa_leader.bvh") + "/mocap/";
    std::vector<Motion> clips;
    for (int i = 1; i <= 8; ++i) {
        clips.push_back(read_bvh(dir + "cmu_60_0" + std::to_string(i) + "_salsa_leader.bvh"));
        clips.push_back(read_bvh(dir + "cmu_61_0" + std::to_string(i) + "_salsa_follower.bvh"));
    }
    std::vector<Couple> reference;
    for (size_t i = 0; i < 8; ++i) reference.push_back({&clips[2 * i], &clips[2 * i + 1]});
    const StepDatabase db = builtin_database();
    for (uint64_t seed : {3, 11}) {
        INFO("plan seed " << seed);
        const Job job = make_job(128, seed);
        const FootplanResult fr = make_footplans(job.plan, job.song, {});
        const Motion leader = synthesize(fr.footplan.leader, db, {});
        const Motion partner = synthesize(fr.footplan.partner, db, {});
        const NaturalnessFigures f = measure_naturalness(std::vector<Couple>{{&leader, &partner}}, reference).couple;
        MESSAGE("built-in duet, plan seed " << seed << ": FID_k " << f.fid_k << " FID_g " << f.fid_g << " FID_i " << f.fid_i << ", landing "
                                           << f.landing_vertical_cm_s << " / " << f.landing_horizontal_cm_s << " cm/s, hips per step "
                                           << f.hips_range_per_step_cm << " cm, roll " << f.foot_pitch_amp_deg << " deg, elbows locked "
                                           << f.elbow_locked_fraction << ", wrists " << f.wrist_speed_cm_s << " cm/s, copies "
                                           << f.copied_snippet_fraction << ", mirror " << f.mirror_rms_cm << " cm, hips acc p99 "
                                           << f.hips_accel_p99_cm_s2 << ", spikes " << f.accel_spike_fraction);
        // Goals met.
        CHECK(f.hips_range_per_step_cm >= 1.2);
        CHECK(f.hips_range_per_step_cm <= 3.5);
        CHECK(f.elbow_locked_fraction <= 0.05);
        CHECK(f.wrist_speed_cm_s >= 30);
        CHECK(f.mirror_rms_cm >= 10);
        CHECK(f.hips_accel_p99_cm_s2 <= 1050);
        CHECK(f.trunk_tilt_forward_deg >= 2);  // CMU 3.9 deg
        CHECK(f.trunk_tilt_side_deg >= 2);     // CMU 4.2 deg
        // Not yet: today's figures with a margin (goals: landing <= 25 / 35 cm/s, roll >= 12 deg,
        // spikes <= 2 %; the main job measured 25-26 / 36-37 cm/s, 4.2-4.3 deg, 11-13 % for seeds
        // 3, 7, 11). The built-in swing now glides in (procedural_steps.cpp): landing was 54-55 /
        // 62-67 cm/s and spikes 17-18 %. The roll was 8.5 deg before that: the old 45 deg toe-off
        // lifted the ankle 10 cm in 0.07 s, the knees' spike after lift-off; the new toe-off shares
        // one smooth ankle rise with the ball's lift. That trade is deliberate, the margin holds it.
        CHECK(f.landing_vertical_cm_s <= 35);
        CHECK(f.landing_horizontal_cm_s <= 45);
        CHECK(f.foot_pitch_amp_deg >= 3.5);
        CHECK(f.accel_spike_fraction <= 0.16);
    }
}
