// Blend weights and IK keys from a plan (plugins/ik/blend.h, hands.h).
#include <doctest/doctest.h>

#include "blend.h"
#include "hands.h"

#include <cmath>

using namespace duet::ik;

TEST_CASE("blend: the weight rises and falls smoothly around the switches") {
    std::vector<HandSpan> spans;
    add_span(spans, 1.0, 2.0, "Opposite");
    add_span(spans, 2.0, 3.0, "Opposite");  // touching, same target: merged
    REQUIRE(spans.size() == 1);
    const double blend = 0.2, fps = 60;
    CHECK(ik_weight(spans, 0.5, blend) == 0);
    CHECK(ik_weight(spans, 0.9, blend) == 0);
    CHECK(ik_weight(spans, 1.0, blend) == doctest::Approx(0.5));
    CHECK(ik_weight(spans, 1.1, blend) == 1);
    CHECK(ik_weight(spans, 2.0, blend) == 1);
    CHECK(ik_weight(spans, 3.1, blend) == 0);
    double worst = 0, prev = 0;
    for (int f = 0; f <= 4 * fps; ++f) {
        double w = ik_weight(spans, f / fps, blend);
        worst = std::max(worst, std::abs(w - prev));
        prev = w;
    }
    // The smoothstep's steepest slope is 1.5 per window.
    CHECK(worst <= 1.5 / (blend * fps) + 1e-12);
    CHECK(worst > 1.0 / (blend * fps));
    // No window: a step.
    CHECK(ik_weight(spans, 0.999, 0) == 0);
    CHECK(ik_weight(spans, 1.0, 0) == 1);
    CHECK(ik_weight(spans, 3.0, 0) == 0);
    CHECK(switch_times(spans) == std::vector<double>{1.0, 3.0});
}

TEST_CASE("blend: a span shorter than the window never reaches full weight, and a target change is a switch") {
    std::vector<HandSpan> spans;
    add_span(spans, 1.0, 1.1, "Opposite");
    double peak = 0;
    for (int k = 0; k <= 1000; ++k) peak = std::max(peak, ik_weight(spans, 0.8 + k * 0.0005, 0.4));
    CHECK(peak < 1);
    CHECK(peak > 0);
    add_span(spans, 1.1, 2.0, "Shoulder");
    CHECK(spans.size() == 2);
    CHECK(switch_times(spans) == std::vector<double>{1.0, 1.1, 2.0});
    CHECK(span_at(spans, 1.5, 0.2)->target == "Shoulder");
}

TEST_CASE("blend: a change of hold lets go before the switch and takes the new hold after it") {
    std::vector<HandSpan> spans;
    add_span(spans, 1.0, 2.0, "Opposite", duet::Grip::Palm);
    add_span(spans, 2.0, 3.0, "Opposite", duet::Grip::Closed);  // touching, another grip: two spans
    REQUIRE(spans.size() == 2);
    const double blend = 0.2;
    CHECK(ik_weight(spans, 1.5, blend) == 1);
    CHECK(ik_weight(spans, 1.8, blend) == 1);    // full until the window before the switch
    CHECK(ik_weight(spans, 1.9, blend) == doctest::Approx(0.5));
    CHECK(ik_weight(spans, 2.0, blend) == doctest::Approx(0).epsilon(1e-9));  // let go on the switch: no contact jumps
    CHECK(ik_weight(spans, 2.1, blend) == doctest::Approx(0.5));
    CHECK(span_at(spans, 2.1, blend)->grip == duet::Grip::Closed);
    CHECK(ik_weight(spans, 2.2, blend) == 1);
    // The outer ends keep their windows centred on the switch.
    CHECK(ik_weight(spans, 1.0, blend) == doctest::Approx(0.5));
    CHECK(ik_weight(spans, 3.0, blend) == doctest::Approx(0.5));
}

TEST_CASE("keys: the plan's IK states become spans per dancer and hand") {
    duet::DancePlan plan;
    plan.beats_per_second = 2;  // a beat every 0.5 s from beat 1 at 0
    for (int b = 1; b <= 8; ++b) {
        duet::PlanBeat beat;
        beat.song_beat = b - 1;
        duet::PlanStep step;
        step.foot = duet::kFootLeft;
        beat.leader = step;
        if (b >= 3 && b <= 5) step.ik.hand = duet::IKHand::Both;
        if (b == 7) {
            step.ik.hand = duet::IKHand::Right;
            step.ik.target = "Shoulder";
        }
        beat.partner = step;
        plan.beats.push_back(beat);
    }
    PlanKeys k = keys_from_plan(plan);
    CHECK(k.leader.hand[0].empty());
    CHECK(k.leader.hand[1].empty());
    REQUIRE(k.partner.hand[0].size() == 1);
    CHECK(k.partner.hand[0][0].start == doctest::Approx(plan.time_of(plan.beats[2])));
    CHECK(k.partner.hand[0][0].end == doctest::Approx(plan.time_of(plan.beats[5])));
    REQUIRE(k.partner.hand[1].size() == 2);
    CHECK(k.partner.hand[1][1].target == "Shoulder");
    CHECK(k.partner.hand[1][1].start == doctest::Approx(plan.time_of(plan.beats[6])));
    CHECK(k.partner.hand[1][1].end == doctest::Approx(plan.time_of(plan.beats[7])));
}

TEST_CASE("keys: a pause inside a hold keeps the hold; a pause between different holds or after one lets go") {
    duet::DancePlan plan;
    plan.beats_per_second = 2;
    // Beats 1-3 cup, 4 a pause (no IK of its own), 5-7 cup, 8 a pause, 9 closed, 10 a pause, 11 none.
    for (int b = 1; b <= 11; ++b) {
        duet::PlanBeat beat;
        beat.song_beat = b - 1;
        duet::PlanStep step;
        step.foot = b == 4 || b == 8 || b == 10 ? duet::kFootNone : duet::kFootLeft;
        beat.leader = step;
        if (step.foot != duet::kFootNone && b <= 7) step.ik.hand = duet::IKHand::Right, step.ik.grip = duet::Grip::Cup;
        if (b == 9) step.ik.hand = duet::IKHand::Right, step.ik.grip = duet::Grip::Closed;
        beat.partner = step;
        plan.beats.push_back(beat);
    }
    PlanKeys k = keys_from_plan(plan);
    const auto& spans = k.partner.hand[1];
    // One cup span over beats 1-7 (held through the 4), then the closed hold on beat 9 alone.
    REQUIRE(spans.size() == 2);
    CHECK(spans[0].grip == duet::Grip::Cup);
    CHECK(spans[0].start == doctest::Approx(plan.time_of(plan.beats[0])));
    CHECK(spans[0].end == doctest::Approx(plan.time_of(plan.beats[7])));
    CHECK(spans[1].grip == duet::Grip::Closed);
    CHECK(spans[1].start == doctest::Approx(plan.time_of(plan.beats[8])));
    CHECK(spans[1].end == doctest::Approx(plan.time_of(plan.beats[9])));
    CHECK(ik_weight(spans, plan.time_of(plan.beats[3]) + 0.25, 0.2) == 1);  // holding on the 4
    CHECK(k.leader.hand[1].empty());
}
