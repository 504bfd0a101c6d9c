// Pivots on the ball of the foot (issue 17, item 3): a one-move plan with a spin (media/salsa's
// TurnRight, the leader's 360 over 1-and-2-and-3), synthesized from the built-in steps. In each pivot stance (duet::pivot_steps) the
// heel stays up, the ball (the toe joint) stays still, and the foot's heading turns through the
// stance to f1's; the evaluation measures such a stance at the ball and meets the report's goals.
#include <doctest/doctest.h>

#include "contacts.h"
#include "evaluate.h"
#include "leg_plant.h"
#include "duet/footplan_convert.h"
#include "test_plans.h"
#include "step_database.h"
#include "synthesis.h"
#include "test_support.h"

#include "duet/files.h"

#ifdef DUET_HAVE_DANCEPLAN_CORE
#include "generate.h"
#include "moves.h"
#include "rules.h"
#include "steady_song.h"
#endif

#include <algorithm>
#include <cmath>

using namespace duet;
using namespace duet::stepspace;

namespace {

struct FootAt {
    glm::dvec3 ankle, toe;
};
FootAt foot_at(const Motion& m, const FootJoints& j, int f) {
    const WorldPose w = m.world_pose(f);
    return {w.positions[size_t(j.ankle)], w.positions[size_t(j.toe)]};
}
int frame_of(double t, double dt) { return int(std::lround(t / dt)); }

} // namespace

#ifdef DUET_HAVE_DANCEPLAN_CORE
TEST_CASE("a pivot stance keeps the heel up and the ball still while the heading turns to f1's") {
    const std::string dir = test::source_dir() + "/media/salsa/";
    const Song song = danceplan::steady_song(180, 12);
    const danceplan::Rules rules = danceplan::load_rules(read_file(dir + "rules.xml"), dir + "rules.xml");
    const danceplan::MoveSet moves = danceplan::load_moves(read_file(dir + "moves.xml"), dir + "moves.xml");
    danceplan::GenerateOptions o;
    o.first = "TurnRight";
    const FootplanResult fr = make_footplans(danceplan::generate(song, rules, moves, o), song, {});
    const DancerFootplan& fp = fr.footplan.leader;
    const std::vector<bool> pivot = pivot_steps(fp);
    REQUIRE(std::count(pivot.begin(), pivot.end(), true) >= 2);
    const Motion m = synthesize(fp, builtin_database());
    const double dt = m.frame_time;
    const FootJoints legs[2] = {find_foot_joints(m.skeleton, Foot::Left), find_foot_joints(m.skeleton, Foot::Right)};

    // The flat foot's ankle-over-toe height: each foot's first non-pivot stance just after its
    // touch-down (held flat until mid-stance).
    double flat[2] = {kNotMeasured, kNotMeasured};
    for (size_t i = 0; i < fp.steps.size(); ++i) {
        const int s = int(fp.steps[i].foot);
        if (pivot[i] || !std::isnan(flat[s])) continue;
        const FootAt a = foot_at(m, legs[s], frame_of(fp.steps[i].touch_down, dt) + 1);
        flat[s] = a.ankle.y - a.toe.y;
    }
    REQUIRE(!std::isnan(flat[0]));
    REQUIRE(!std::isnan(flat[1]));
    int measured = 0;
    for (size_t i = 0; i < fp.steps.size(); ++i) {
        if (!pivot[i]) continue;
        const Footstep& st = fp.steps[i];
        const int s = int(st.foot);
        double end_t = (m.frames() - 1) * dt;
        for (size_t k = i + 1; k < fp.steps.size(); ++k)
            if (fp.steps[k].foot == st.foot) { end_t = fp.steps[k].lift_off; break; }
        const int a = frame_of(st.touch_down, dt) + 1, b = frame_of(end_t, dt) - 1;
        REQUIRE(b > a + 5);
        const FootAt first = foot_at(m, legs[s], a);
        double heel_least = 1e300, ball_off = 0;
        double heading = yaw_of(first.toe - first.ankle), turned = 0;
        for (int f = a; f <= b; ++f) {
            const FootAt x = foot_at(m, legs[s], f);
            heel_least = std::min(heel_least, (x.ankle.y - x.toe.y) - flat[s]);
            ball_off = std::max(ball_off, glm::length(x.toe - first.toe));
            const double h = yaw_of(x.toe - x.ankle);
            const double step = wrap_angle(h - heading);
            // The turn goes one way, the step's: never back.
            CHECK(step * foot_turn(st) >= -1e-6);
            turned += step, heading = h;
        }
        const FootAt last = foot_at(m, legs[s], b);
        const double start_off = std::abs(wrap_angle(yaw_of(first.toe - first.ankle) - st.f1.yaw)) * 180 / M_PI;
        const double end_off = std::abs(wrap_angle(yaw_of(last.toe - last.ankle) - st.f1.yaw)) * 180 / M_PI;
        const double floor_turn = std::abs(pivot_floor_turn(st)) * 180 / M_PI;
        MESSAGE("pivot step " << i << ": heel up at least " << heel_least << " cm over flat, ball moved " << ball_off
                              << " cm, heading " << start_off << " deg off f1 at touch-down, " << end_off
                              << " deg at the end (floor turn " << floor_turn << " deg)");
        CHECK(heel_least >= 2);                        // the heel stays up (a few cm) all through
        CHECK(ball_off <= 0.1);                        // the ball does not move
        CHECK(start_off >= 0.8 * floor_turn);          // it lands short of f1's heading ...
        CHECK(end_off <= 2);                           // ... and turns to it over the stance
        CHECK(std::abs(turned) * 180 / M_PI >= 0.8 * floor_turn);
        ++measured;
    }
    CHECK(measured >= 2);

    // Measured at the ball, the pivots meet the report's goals.
    const DancerEvaluation e = evaluate_dancer(m, &fp, nullptr);
    CHECK(e.touchdowns_within_frame == e.steps);
    CHECK(e.placement_max_cm <= 1);
    CHECK(e.slide_max_cm <= 0.5);
    CHECK(e.heading_error_max_deg <= 2);
}
#endif
