// Held hands out of reach (duet/footplan_reach.h) on a hand-made Mambo plan.
#include <doctest/doctest.h>

#include "duet/footplan_convert.h"
#include "duet/footplan_reach.h"
#include "test_plans.h"

using namespace duet;
using duet::test::make_plan;
using duet::test::steady;

namespace {
// The Mambo with the partner's hands under IK from `first` on, the couple `distance` cm apart.
std::vector<ReachWarning> warnings(double distance, int first) {
    DancePlan plan = make_plan({{"Mambo", test::mambo(), "Mambo_P", test::mambo_p()}});
    for (PlanBeat& b : plan.beats)
        if (b.partner && dance_beat(b) >= first) b.partner->ik.hand = IKHand::Both;
    FootplanOptions o;
    o.distance = distance;
    const FootplanResult r = make_footplans(plan, steady(120, 8), o);
    return held_out_of_reach(plan, r.footplan);
}
} // namespace

TEST_CASE("footplan reach: held beats whose dancers stand too far apart, joined per move") {
    CHECK(warnings(70, 1).empty());  // the usual distance: within reach
    const auto far = warnings(150, 1);
    REQUIRE(far.size() == 1);
    CHECK(far[0].move == "Mambo");
    CHECK(far[0].first_song_beat == 0);
    CHECK(far[0].last_song_beat >= 6);
    CHECK(far[0].distance > kHeldReach);
    CHECK(far[0].distance < 200);
    // Beats without IK are not held: no warning for them.
    const auto later = warnings(150, 5);
    REQUIRE(later.size() == 1);
    CHECK(later[0].first_song_beat >= 4);
}
