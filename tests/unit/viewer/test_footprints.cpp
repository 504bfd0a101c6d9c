// Footprints of a plan, through the model's one conversion (docs/formats.md's worked Mambo example).
#include <doctest/doctest.h>

#include "footprints.h"
#include "plans.h"

#include <cmath>
#include <numbers>

using namespace duet;
using namespace duet::viewer;

TEST_CASE("the leader's Mambo lands where docs/formats.md's worked example says") {
    DancePlan plan = plans::mambo_plan();
    Footprints f = footprints_of(plan);
    REQUIRE(f.stance.size() == 4);
    REQUIRE(f.steps.size() == size_t(plans::moving_steps(plan)));
    std::vector<Footprint> leader;
    for (const auto& p : f.steps)
        if (p.dancer == Dancer::Leader) leader.push_back(p);
    REQUIRE(leader.size() == 6);
    // Beat 1: left 20 forward, 20 left of the right foot (which stands at z = +10).
    CHECK(leader[0].foot == Foot::Left);
    CHECK(leader[0].x == doctest::Approx(20));
    CHECK(leader[0].z == doctest::Approx(-10));
    CHECK(leader[0].song_beat == 0);
    // Beat 2: right back onto its place, 20 back and 20 right of the left.
    CHECK(leader[1].foot == Foot::Right);
    CHECK(leader[1].x == doctest::Approx(0));
    CHECK(leader[1].z == doctest::Approx(10));
    // Beat 3: left closes beside the right.
    CHECK(leader[2].x == doctest::Approx(0));
    CHECK(leader[2].z == doctest::Approx(-10));
    CHECK(leader[2].song_beat == 2);
    // Beat 4 is the pause: the next print is beat 5.
    CHECK(leader[3].song_beat == 4);
}

TEST_CASE("the partner starts 70 cm away facing the leader, and her steps are in her own frame") {
    DancePlan plan;
    PlanBeat b;
    b.song_beat = 0;
    b.partner = plans::step("Forward_P", 1, kFootLeft, 20, -20);  // 20 forward, 20 to her left
    plan.beats.push_back(b);
    FootplanOptions no_correction;  // a one-step move that does not return: keep where it goes
    no_correction.correct_drift = false;
    Footprints f = footprints_of(plan, nullptr, no_correction);
    const Footprint* right = nullptr;
    for (const auto& p : f.stance)
        if (p.dancer == Dancer::Partner && p.foot == Foot::Right) right = &p;
    REQUIRE(right);
    CHECK(right->x == doctest::Approx(duet::kPartnerDistance));
    CHECK(right->z == doctest::Approx(-(duet::kStanceWidth / 2)));  // facing -X, her right is world -Z
    CHECK(std::abs(right->yaw) == doctest::Approx(std::numbers::pi));
    REQUIRE(f.steps.size() == 1);
    // Forward for her is towards the leader (-X), and the left foot lands beside her right.
    CHECK(f.steps[0].x == doctest::Approx(duet::kPartnerDistance - 20));
    CHECK(f.steps[0].z == doctest::Approx((duet::kStanceWidth / 2)));
}

TEST_CASE("a step's Rot turns the foot relative to the support foot, and later steps follow it") {
    DancePlan plan;
    PlanBeat b1, b2;
    b1.song_beat = 0;
    b1.leader = plans::step("Turn", 1, kFootLeft, 0, -20, 90);  // left turns a quarter to the left
    b2.song_beat = 1;
    b2.leader = plans::step("Turn", 2, kFootRight, 30, 0, 0);   // right steps 30 along the left's heading
    plan.beats = {b1, b2};
    FootplanOptions no_correction;  // the move turns on purpose: keep its drift
    no_correction.correct_drift = false;
    Footprints f = footprints_of(plan, nullptr, no_correction);
    REQUIRE(f.steps.size() == 2);
    CHECK(f.steps[0].yaw == doctest::Approx(std::numbers::pi / 2));
    // Heading π/2 faces -Z on the floor (duet/motion.h): 30 forward from the left foot at z = -10.
    CHECK(f.steps[1].x == doctest::Approx(0).epsilon(1e-9));
    CHECK(f.steps[1].z == doctest::Approx(-40));
    CHECK(f.steps[1].yaw == doctest::Approx(std::numbers::pi / 2));
}

TEST_CASE("a footplan's placements are used as they are, in time order") {
    Footplan fp;
    fp.leader.left = {0, -10, 0};
    fp.leader.right = {0, 10, 0};
    Footstep s;
    s.foot = Foot::Left;
    s.f1 = {25, -12, 0.1};
    s.touch_down = 1.0;
    s.beat = 2;
    s.move = "Mambo";
    fp.leader.steps.push_back(s);
    s.foot = Foot::Right;
    s.f1 = {60, 5, 3.0};
    s.touch_down = 0.5;
    s.beat = 1;
    fp.partner.steps.push_back(s);
    Footprints f = footprints_from_footplan(fp);
    REQUIRE(f.steps.size() == 2);
    CHECK(f.steps[0].dancer == Dancer::Partner);
    CHECK(f.steps[0].song_beat == 1);
    CHECK(f.steps[1].x == doctest::Approx(25));
    CHECK(f.steps[1].yaw == doctest::Approx(0.1));
}
