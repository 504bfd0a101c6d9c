// Turns under the arm (plugins/ik/turn_lift.h): the turning weight of a motion, the lift
// schedule of a joined pair (ahead of the turn, never while the hold blends in or out, bounded
// per frame), and the contact's path (up first, then across).
#include <doctest/doctest.h>

#include "turn_lift.h"

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace duet;
using namespace duet::ik;

namespace {

constexpr double kFrame = 1.0 / 60;

// A root-only motion that spins a full turn (about +Y) over [start, start + length] seconds.
Motion spinning(int frames, double start, double length) {
    Motion m;
    Joint root;
    root.name = "Hips";
    m.skeleton.joints = {root};
    m.frame_time = kFrame;
    m.resize(frames);
    for (int f = 0; f < frames; ++f) {
        double u = std::clamp((f * kFrame - start) / length, 0.0, 1.0);
        m.rotation(f, 0) = glm::angleAxis(2 * std::numbers::pi * smoothstep(u), glm::dvec3(0, 1, 0));
    }
    return m;
}

} // namespace

TEST_CASE("turn lift: a spin turns, standing still does not") {
    std::vector<double> w = turn_weights(spinning(300, 2.0, 1.0));
    REQUIRE(w.size() == 300);
    CHECK(w[60] == 0);   // 1 s: still
    CHECK(w[150] == 1);  // 2.5 s: mid-spin, 180+ degrees within half a second
    CHECK(w[280] == 0);  // after it
    std::vector<double> still = turn_weights(spinning(300, 10.0, 1.0));
    CHECK(*std::max_element(still.begin(), still.end()) == 0);
}

TEST_CASE("turn lift: ahead of the turn, only while fully held and settled, at most a ramp's worth a frame") {
    const int n = 360;
    std::vector<double> turning(n, 0.0), held(n, 0.0);
    for (int f = 150; f < 210; ++f) turning[f] = 1;                 // 2.5-3.5 s: turning
    for (int f = 60; f < 300; ++f) held[f] = f < 66 || f >= 294 ? 0.5 : 1;  // 1-5 s, blended at the ends
    const double ramp = 0.35, settle = 0.2;
    std::vector<double> lift = turn_lift(turning, held, kFrame, ramp, settle);
    REQUIRE(lift.size() == n);
    CHECK(lift[180] == 1);                 // mid-turn: up
    CHECK(lift[150] == 1);                 // up as the turn begins ...
    CHECK(lift[140] > 0.5);                // ... on the way up before it
    CHECK(lift[100] == 0);                 // well before it: as animated
    for (int f = 0; f < n; ++f)
        if (held[f] < 1) CHECK(lift[f] == 0);  // never while the hold blends in or out
    double fastest = 0;
    for (int f = 1; f < n; ++f) fastest = std::max(fastest, std::abs(lift[f] - lift[f - 1]));
    CHECK(fastest <= 1.5 * kFrame / ramp + 1e-9);  // the smoothstep's steepest slope over the ramp
    // A turn right at the end of a hold: the hands are down again when the hold lets go.
    std::vector<double> late(n, 0.0);
    for (int f = 280; f < 320; ++f) late[f] = 1;
    std::vector<double> end = turn_lift(late, held, kFrame, ramp, settle);
    CHECK(end[294] == 0);
    CHECK(end[282] == 0);   // down a settling 0.2 s before the let-go begins
    CHECK(end[270] > 0.5);  // rising ahead of the turn ...
    CHECK(end[285] < 0.5);  // ... and coming down before the hold ends
}

TEST_CASE("turn lift: the contact rises first, then moves across over the head") {
    const glm::dvec3 c(30, 120, 0), over(0, 185, 5);
    CHECK(glm::length(lifted_contact(c, over, 0) - c) == 0);
    CHECK(glm::length(lifted_contact(c, over, 1) - over) < 1e-9);
    glm::dvec3 half = lifted_contact(c, over, 0.5);
    CHECK(half.y == doctest::Approx(185));      // up ...
    CHECK(half.x == doctest::Approx(30));       // ... before across
    glm::dvec3 low(0, 200, 5);                  // a contact already above the point stays up
    CHECK(lifted_contact(low, over, 1).y == doctest::Approx(200));
}

TEST_CASE("turn lift: the follower rises to a step without overshoot, and a lift of 0 stays 0") {
    LiftFollower still{20};
    for (int f = 0; f < 30; ++f) CHECK(glm::length(still.follow(glm::dvec3(0.0), f, kFrame)) == 0);
    LiftFollower up{20};
    CHECK(up.follow({0, 0, 0}, 0, kFrame).y == 0);
    double last = 0, worst_accel = 0, prev_step = 0;
    for (int f = 1; f <= 60; ++f) {
        const double y = up.follow({0, 40, 0}, f, kFrame).y;
        CHECK(y >= last);   // critically damped: never back down ...
        CHECK(y <= 40.0);   // ... nor past the wanted height
        worst_accel = std::max(worst_accel, std::abs((y - last) - prev_step));
        prev_step = y - last, last = y;
        if (f == 24) CHECK(y > 39);  // there within 0.4 s
    }
    CHECK(worst_accel < 5);  // the step itself is 40 cm in a frame
    // Not followed the frame before: at the wanted offset at once (the schedule is 0 at a hold's ends).
    CHECK(up.follow({5, 6, 7}, 100, kFrame).z == 7);
}
