// Danceplan -> footplan conversion on hand-made plans.
#include <doctest/doctest.h>

#include "duet/footplan_convert.h"
#include "test_plans.h"
#include "steps.h"

#include "duet/error.h"

#include <algorithm>
#include <cmath>

using namespace duet;
using namespace duet::stepspace;
using duet::test::make_plan;
using duet::test::steady;

namespace {
constexpr double kDeg = M_PI / 180.0;

void check_at(const FootPlacement& p, double x, double z, double yaw_deg, double tol = 1e-9) {
    CHECK(std::abs(p.x - x) <= tol);
    CHECK(std::abs(p.z - z) <= tol);
    CHECK(std::abs(wrap_angle(p.yaw - yaw_deg * kDeg)) <= tol);
}

// Where each foot stands after the last step.
void final_feet(const DancerFootplan& fp, FootPlacement& left, FootPlacement& right) {
    left = fp.left, right = fp.right;
    for (const Footstep& s : fp.steps) (s.foot == Foot::Left ? left : right) = s.f1;
}
} // namespace

TEST_CASE("both dancers start in a neutral stance, the partner facing the leader at the distance") {
    const DancePlan plan = make_plan({{"Mambo", test::mambo(), "Mambo_P", test::mambo_p()}});
    FootplanOptions o;
    o.distance = 70;
    const FootplanResult r = make_footplans(plan, steady(120, 8), o);
    check_at(r.footplan.leader.left, 0, -10, 0);
    check_at(r.footplan.leader.right, 0, 10, 0);
    // Facing -X: its right hand side is -Z, so its left foot is at +Z.
    check_at(r.footplan.partner.left, 70, 10, 180);
    check_at(r.footplan.partner.right, 70, -10, 180);
    CHECK(r.footplan.leader.dancer == "leader");
    CHECK(r.footplan.partner.dancer == "partner");
}

TEST_CASE("Mambo: relative steps accumulate as docs/formats.md says and return to neutral") {
    const DancePlan plan = make_plan({{"Mambo", test::mambo(), "Mambo_P", test::mambo_p()}});
    const FootplanResult r = make_footplans(plan, steady(120, 8), {});
    const DancerFootplan& l = r.footplan.leader;
    REQUIRE(l.steps.size() == 6);  // two pause beats
    // Beat 1: the left foot 20 forward, staying 20 left of the right foot.
    CHECK(l.steps[0].foot == Foot::Left);
    check_at(l.steps[0].f1, 20, -10, 0);
    check_at(l.steps[0].sup, 0, 10, 0);
    check_at(l.steps[0].f0, 0, -10, 0);
    // Beat 2: weight back on the right foot, 20 back and 20 right of the left.
    check_at(l.steps[1].f1, 0, 10, 0);
    check_at(l.steps[1].sup, 20, -10, 0);
    // Beat 3: the left foot closes beside the right.
    check_at(l.steps[2].f1, 0, -10, 0);
    CHECK(r.drifts.empty());
    FootPlacement left, right;
    final_feet(l, left, right);
    check_at(left, 0, -10, 0);
    check_at(right, 0, 10, 0);
    // The partner mirrors it: its right foot steps back (towards +X, away from the leader).
    const DancerFootplan& p = r.footplan.partner;
    REQUIRE(p.steps.size() == 6);
    CHECK(p.steps[0].foot == Foot::Right);
    check_at(p.steps[0].f1, 90, -10, 180);
    final_feet(p, left, right);
    check_at(left, 70, 10, 180);
    check_at(right, 70, -10, 180);
}

TEST_CASE("times come from the beat grid: touch-down on the beat, stance and swing by stance_ratio") {
    const DancePlan plan = make_plan({{"Mambo", test::mambo(), "Mambo_P", test::mambo_p()}});
    const Song song = steady(120, 8, 0.5);  // beats every 0.5 s from 0.5 s
    for (double ratio : {0.5, 0.25}) {
        FootplanOptions o;
        o.stance_ratio = ratio;
        const DancerFootplan l = make_footplans(plan, song, o).footplan.leader;
        REQUIRE(l.steps.size() == 6);
        const int beats[6] = {0, 1, 2, 4, 5, 6};  // 0-based song beats with a step
        for (size_t i = 0; i < 6; ++i) {
            const Footstep& s = l.steps[i];
            CHECK(s.beat == beats[i]);
            CHECK(s.touch_down == doctest::Approx(song.beats[size_t(beats[i])].time));
            // The lift-off is `ratio` of the way from the previous beat (extrapolated before beat 1).
            CHECK(s.lift_off == doctest::Approx(s.touch_down - 0.5 + ratio * 0.5));
            CHECK(s.start == doctest::Approx(i == 0 ? 0.0 : l.steps[i - 1].touch_down));
            if (i + 1 < 6) CHECK(s.end == doctest::Approx(l.steps[i + 1].lift_off));
            CHECK(s.move == "Mambo");
        }
        CHECK(l.steps.back().end == doctest::Approx(l.duration));
    }
}

TEST_CASE("a null step keeps both feet planted: no footstep, a longer stance before the next") {
    const DancePlan plan = make_plan({{"Mambo", test::mambo(), "Mambo_P", test::mambo_p()}});
    const Song song = steady(120, 8, 0.5);
    const DancerFootplan l = make_footplans(plan, song, {}).footplan.leader;
    // Beat 4 (index 3) is the pause: the step of beat 5 follows the one of beat 3.
    REQUIRE(l.steps.size() == 6);
    CHECK(l.steps[2].beat == 2);
    CHECK(l.steps[3].beat == 4);
    for (const Footstep& s : l.steps) CHECK(s.beat != 3);
    // Both feet stay where beat 3 put them until beat 5's lift-off, half a beat before it.
    CHECK(l.steps[3].start == doctest::Approx(song.beats[2].time));
    CHECK(l.steps[3].stance_before() == doctest::Approx(0.75));
    check_at(l.steps[3].f0, 0, 10, 0);
    check_at(l.steps[3].sup, 0, -10, 0);
}

TEST_CASE("a run of steps by the same foot is one long stance of the other") {
    const DancePlan plan = make_plan({{"Pasito", test::pasito(), "Pasito_P", {}}});
    const DancerFootplan l = make_footplans(plan, steady(120, 8), {}).footplan.leader;
    REQUIRE(l.steps.size() == 8);
    for (int i = 0; i < 4; ++i) {
        CHECK(l.steps[size_t(i)].foot == Foot::Left);
        check_at(l.steps[size_t(i)].sup, 0, 10, 0);  // the right foot never moves
        if (i > 0) check_at(l.steps[size_t(i)].f0, l.steps[size_t(i - 1)].f1.x, l.steps[size_t(i - 1)].f1.z, 0);
    }
    check_at(l.steps[0].f1, 20, 20, 0);   // (20, 10) from the right foot at z = 10
    check_at(l.steps[1].f1, 20, -20, 0);
    check_at(l.steps[3].f1, 0, -10, 0);   // closes: back to neutral
    for (int i = 4; i < 8; ++i) {
        CHECK(l.steps[size_t(i)].foot == Foot::Right);
        check_at(l.steps[size_t(i)].sup, 0, -10, 0);
    }
    CHECK(make_footplans(plan, steady(120, 8), {}).drifts.empty());
    // The partner has no steps at all: no footsteps, its feet stay in the neutral stance.
    CHECK(make_footplans(plan, steady(120, 8), {}).footplan.partner.steps.empty());
}

TEST_CASE("a turn: the half turns land as planned; the two degrees it drifts are reported and taken out") {
    const DancePlan plan = make_plan({{"TurnRight", test::turn_right(), "Mambo_P", test::mambo_p()},
                                      {"TurnRight", test::turn_right(), "Mambo_P", test::mambo_p()}});
    FootplanOptions keep;
    keep.correct_drift = false;
    const FootplanResult raw = make_footplans(plan, steady(120, 16), keep);
    REQUIRE(raw.drifts.size() == 2);
    CHECK(raw.drifts[0].dancer == "leader");
    CHECK(raw.drifts[0].move == "TurnRight");
    CHECK(raw.drifts[0].first_song_beat == 0);
    CHECK(raw.drifts[0].last_song_beat == 7);
    CHECK(raw.drifts[0].degrees == doctest::Approx(2.0).epsilon(0.01));
    CHECK_FALSE(raw.drifts[0].corrected);
    const DancerFootplan& l = raw.footplan.leader;
    // Beat 2: the right foot lands turned by -179 degrees; beat 3 the left follows it round.
    check_at(l.steps[1].f1, 0, 10, -179, 1e-9);
    CHECK(std::abs(wrap_angle(l.steps[2].f1.yaw - 2 * kDeg)) < 1e-9);
    // Uncorrected, the second turn starts 2 degrees off and ends 4 degrees off.
    FootPlacement left, right;
    final_feet(l, left, right);
    CHECK(std::abs(wrap_angle(left.yaw)) / kDeg == doctest::Approx(4).epsilon(0.01));

    const FootplanResult fixed = make_footplans(plan, steady(120, 16), {});
    REQUIRE(fixed.drifts.size() == 2);
    CHECK(fixed.drifts[0].corrected);
    final_feet(fixed.footplan.leader, left, right);
    check_at(left, 0, -10, 0, 1e-9);
    check_at(right, 0, 10, 0, 1e-9);
    // The turn itself is still there, one step's share of the correction off at most.
    CHECK(std::abs(wrap_angle(fixed.footplan.leader.steps[1].f1.yaw + 179 * kDeg)) < 1.0 * kDeg);
    // The partner danced Mambo_P, which returns by itself: the couple keeps its placement.
    for (const MoveDrift& d : fixed.drifts) CHECK(d.dancer == "leader");
}

// A turn that drifts by 30 degrees: the half turns of TurnRight made -165 degrees instead of -179.
// Each foot is placed three times; the k-th placement is corrected by k/3 of the rigid motion that
// takes the foot's end back onto its start (footplan_convert.cpp, place_steps): rotated by -k/3 x 30
// degrees about the foot's raw end point, then moved k/3 of the way from that end to the start.
// The values below were computed by hand from the raw placements (from_relative, step by step from
// left (0, -10, 0) and right (0, 10, 0)), independently of the code: e.g. the left foot's first
// placement, raw (20, -10, 0), end (-5.17638, -9.31852, 30 deg): offset (25.17638, -0.68148) turned
// by -10 degrees is (24.91223, 3.70070); plus the end and 1/3 of (end -> start) gives
// (21.46131, -5.84498), yaw 0 - 10 = -10 degrees.
TEST_CASE("drift correction: every corrected placement of a 30-degree drifting turn, against hand-computed values") {
    const std::vector<test::S> turn30 = {{0, 20, -20}, {1, -20, 20, -165}, {0, 0, 20, -165}, {2},
                                         {1, -20, 20},  {0, 20, -20},       {1, 0, 20},        {2}};
    const DancePlan plan = make_plan({{"TurnRight", turn30, "Mambo_P", test::mambo_p()}});
    FootplanOptions keep;
    keep.correct_drift = false;
    const FootplanResult raw = make_footplans(plan, steady(120, 8), keep);
    REQUIRE(raw.drifts.size() == 1);
    CHECK(raw.drifts[0].degrees == doctest::Approx(30.0).epsilon(1e-9));
    const std::vector<Footstep>& r = raw.footplan.leader.steps;
    REQUIRE(r.size() == 6);
    check_at(r[0].f1, 20, -10, 0);
    check_at(r[1].f1, 0, 10, -165);
    check_at(r[2].f1, -5.176380902, -9.318516526, 30, 1e-8);
    check_at(r[3].f1, -12.496888978, 18.001991550, 30, 1e-8);
    check_at(r[4].f1, -5.176380902, -9.318516526, 30, 1e-8);
    check_at(r[5].f1, 4.823619098, 8.001991550, 30, 1e-8);

    const FootplanResult fixed = make_footplans(plan, steady(120, 8), {});
    REQUIRE(fixed.drifts.size() == 1);
    CHECK(fixed.drifts[0].corrected);
    const std::vector<Footstep>& c = fixed.footplan.leader.steps;
    REQUIRE(c.size() == 6);
    struct Want { Foot foot; double x, z, yaw_deg; };
    const Want want[6] = {{Foot::Left, 21.461312867, -5.844975229, -10},   {Foot::Right, -1.881541946, 9.798035913, -175},
                          {Foot::Left, -1.725460301, -9.772838842, 10},    {Foot::Right, -18.088282028, 12.806960737, 10},
                          {Foot::Left, 0, -10, 0},                         {Foot::Right, 0, 10, 0}};
    for (size_t i = 0; i < 6; ++i) {
        INFO("placement " << i + 1);
        CHECK(c[i].foot == want[i].foot);
        check_at(c[i].f1, want[i].x, want[i].z, want[i].yaw_deg, 1e-8);
        // Each step starts where that foot last stood, on the other foot's corrected placement.
        if (i >= 2) check_at(c[i].f0, want[i - 2].x, want[i - 2].z, want[i - 2].yaw_deg, 1e-8);
        if (i >= 1) check_at(c[i].sup, want[i - 1].x, want[i - 1].z, want[i - 1].yaw_deg, 1e-8);
    }
}

TEST_CASE("bad options and plans are refused with a message") {
    const DancePlan plan = make_plan({{"Mambo", test::mambo(), "Mambo_P", test::mambo_p()}});
    FootplanOptions o;
    o.stance_ratio = 1.0;
    CHECK_THROWS_WITH_AS(make_footplans(plan, steady(120, 8), o), doctest::Contains("stance_ratio"), Error);
    DancePlan bad = plan;
    bad.source = "x.xml";
    bad.beats[3].song_beat = 1;  // DanceBeat 2, after beat 3
    bad.beats[3].line = 12;
    CHECK_THROWS_WITH_AS(make_footplans(bad, steady(120, 8), {}), doctest::Contains("x.xml:12"), Error);
}

// media/salsa's CrossBodyLead and CrossBodyLead_P, resolved: he steps out of the slot and turns
// 180 degrees; she walks past him and turns 180 degrees.
TEST_CASE("a place change: a move ending in a half turn is kept as written, both in each other's place") {
    const std::vector<test::S> lead = {{0, 15, -20}, {1, -20, 20}, {0, -5, -50, 90}, {2}, {1, 10, 20}, {0, -20, 10, 90}, {1, 0, 20}, {2}};
    const std::vector<test::S> follow = {{1, -20, 20},         {0, 20, -20},    {1, 30, 20, 30}, {2},
                                         {0, 38.5, -6.7, 60}, {1, -45.1, 60, 90}, {0, 0, -20},   {2}};
    const DancePlan plan = make_plan({{"CrossBodyLead", lead, "CrossBodyLead_P", follow}});
    const FootplanResult r = make_footplans(plan, steady(120, 8), {});
    CHECK(r.drifts.empty());  // a half turn is no drift: nothing reported, nothing taken out
    FootPlacement left, right;
    final_feet(r.footplan.leader, left, right);
    // He faces -X, 40 cm to his old left: the slot moved with him.
    check_at(left, 20, -30, 180, 1e-9);
    check_at(right, 20, -50, 180, 1e-9);
    // She stands 70 cm in front of him, facing him (+X): where he was, in the moved slot.
    final_feet(r.footplan.partner, left, right);
    check_at(left, -50, -50, 0, 0.1);
    check_at(right, -50, -30, 0, 0.1);
    // Without the half turn, the same travel is a drift and goes back (the old behaviour).
    std::vector<test::S> no_turn = lead;
    no_turn[5].rot = 0;
    const FootplanResult back = make_footplans(make_plan({{"NotAPlaceChange", no_turn, "Mambo_P", test::mambo_p()}}), steady(120, 8), {});
    REQUIRE(back.drifts.size() == 1);
    CHECK(back.drifts[0].corrected);
    final_feet(back.footplan.leader, left, right);
    check_at(left, 0, -10, 0, 1e-9);
    check_at(right, 0, 10, 0, 1e-9);
}

namespace {
// A footplan of one dancer whose steps turn the active foot by these angles (degrees), feet
// alternating from the left; only the yaws matter to pivot_steps.
DancerFootplan turning(const std::vector<double>& turns_deg) {
    DancerFootplan fp;
    double yaw[2] = {0, 0};
    for (size_t i = 0; i < turns_deg.size(); ++i) {
        Footstep s;
        const int f = int(i % 2);
        s.foot = Foot(f);
        s.f0.yaw = wrap_angle(yaw[f]);
        yaw[f] += turns_deg[i] * kDeg;
        s.f1.yaw = wrap_angle(yaw[f]);
        fp.steps.push_back(s);
    }
    return fp;
}
} // namespace

TEST_CASE("pivots: every step of a spin or a half turn, not the cumbia's turned-out steps nor swivels") {
    using V = std::vector<bool>;
    // A full turn clockwise in steps of up to 150 degrees (as media/salsa's spins), then straight.
    CHECK(pivot_steps(turning({-60, -120, -150, -150, -90, 0})) == V{true, true, true, true, true, false});
    // The copa's half turn right and back: two steps each way, 250 and 260 degrees of foot turns.
    CHECK(pivot_steps(turning({0, -80, -170, -10, 170, 90})) == V{false, true, true, false, true, true});
    // The cumbia: out 90 on 1, back on 3 and the other foot out on 5 (the body turns a quarter,
    // 180 degrees of foot turns), back on 7: no pivot.
    CHECK(pivot_steps(turning({90, 0, -90, -90, 0, 90})) == V(6, false));
    // The diagonal's swivels: 45 degrees one way, two steps the other, ...
    CHECK(pivot_steps(turning({-45, 45, 45, -45, -45, 45, 45, -45})) == V(8, false));
    // The thresholds: each step of the run turns at least kPivotStepDegrees, the run in all
    // twice kPivotRunDegrees.
    CHECK(pivot_steps(turning({kPivotStepDegrees - 1, 150, 150})) == V{false, true, true});
    CHECK(pivot_steps(turning({kPivotStepDegrees, 150, 150})) == V{true, true, true});
    CHECK(pivot_steps(turning({120, 2 * kPivotRunDegrees - 120 - 1})) == V{false, false});
    CHECK(pivot_steps(turning({120, 2 * kPivotRunDegrees - 120})) == V{true, true});
    // The turn is the wrapped f0 -> f1: a foot turning from 170 to -170 degrees turns 20, not -340.
    Footstep s;
    s.f0.yaw = 170 * kDeg, s.f1.yaw = -170 * kDeg;
    CHECK(foot_turn(s) / kDeg == doctest::Approx(20));
    CHECK(pivot_steps(DancerFootplan{}).empty());
}

TEST_CASE("pivots in a converted plan: the basic has none") {
    const DancePlan plan = make_plan({{"Mambo", test::mambo(), "Mambo_P", test::mambo_p()}});
    const FootplanResult r = make_footplans(plan, steady(120, 8), {});
    for (const DancerFootplan* d : {&r.footplan.leader, &r.footplan.partner}) {
        const std::vector<bool> p = pivot_steps(*d);
        CHECK(p.size() == d->steps.size());
        CHECK(std::none_of(p.begin(), p.end(), [](bool b) { return b; }));
    }
}
