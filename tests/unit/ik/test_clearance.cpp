// Arms clear of the bodies (plugins/ik/clearance.h): the soft push that keeps a forearm out of
// a capsule, and its pieces.
#include <doctest/doctest.h>

#include "clearance.h"

#include <cmath>
#include <initializer_list>

using namespace duet::ik;

TEST_CASE("clearance: the soft ramp starts with no jump and no kink, then follows one for one") {
    const double soft = 3;
    CHECK(soft_ramp(-1, soft) == 0);
    CHECK(soft_ramp(0, soft) == 0);
    CHECK(soft_ramp(1, soft) == doctest::Approx(1.0 / 6));
    CHECK(soft_ramp(5, soft) == doctest::Approx(3.5));
    // Continuous with a continuous slope at both joins (0 and soft).
    const double h = 1e-6;
    for (double x : {0.0, soft}) {
        CHECK(std::abs(soft_ramp(x + h, soft) - soft_ramp(x - h, soft)) < 1e-5);
        const double left = (soft_ramp(x, soft) - soft_ramp(x - h, soft)) / h, right = (soft_ramp(x + h, soft) - soft_ramp(x, soft)) / h;
        CHECK(std::abs(left - right) < 1e-4);
    }
}

TEST_CASE("clearance: closest points of two segments") {
    // Crossing at right angles, 5 apart: the middle of one, a quarter along the other.
    glm::dvec2 st = closest_params({-1, 0, 0}, {1, 0, 0}, {0, -1, 5}, {0, 3, 5});
    CHECK(st.x == doctest::Approx(0.5));
    CHECK(st.y == doctest::Approx(0.25));
    // Parallel and past the end: clamped to the ends.
    st = closest_params({0, 0, 0}, {1, 0, 0}, {3, 1, 0}, {4, 1, 0});
    CHECK(st.x == doctest::Approx(1));
    CHECK(st.y == doctest::Approx(0));
    CHECK(capsule_distance({0, 0, 0}, {1, 0, 0}, {{3, 1, 0}, {4, 1, 0}, 0.5}) == doctest::Approx(std::sqrt(5.0) - 0.5));
}

TEST_CASE("clearance: a forearm near a trunk has its wrist pushed straight out; far away, not at all") {
    const Capsule trunk{{0, 0, 0}, {0, 50, 0}, 12};
    const glm::dvec3 away{1, 0, 0};
    // A forearm level at 30 cm height, 40 cm out: beyond 12 + 8, no push.
    CHECK(glm::length(wrist_push({40, 30, -20}, {40, 30, 20}, trunk, 8, 3, away)) == 0);
    // 15 cm from the axis (3 cm off the surface, 5 inside the 8 kept): pushed out along +x, by
    // the soft ramp of 5 over the share of the forearm to its nearest point (the middle: x2).
    glm::dvec3 push = wrist_push({15, 30, -20}, {15, 30, 20}, trunk, 8, 3, away);
    CHECK(push.x == doctest::Approx(2 * soft_ramp(5, 3)));
    CHECK(std::abs(push.y) < 1e-9);
    CHECK(std::abs(push.z) < 1e-9);
    // The elbow end nearest: the wrist moves at most twice the push, not without bound.
    push = wrist_push({15, 30, 0}, {15, 30, 40}, trunk, 8, 3, away);
    CHECK(push.x == doctest::Approx(2 * soft_ramp(5, 3)));
    // Through the axis: the fallback direction.
    push = wrist_push({0, 30, -20}, {0, 30, 20}, trunk, 8, 3, {0, 0, 1});
    CHECK(push.z > 0);
    // A point, and a ball.
    CHECK(point_push({0, 60, 5}, {{0, 60, 0}, {0, 60, 0}, 10}, 8, 3, away).z == doctest::Approx(soft_ramp(13, 3)));
}

TEST_CASE("clearance: the soft cap keeps small pushes and flattens long ones") {
    const glm::dvec3 small{0.3, 0, 0.4}, long_one{0, 60, 80};
    CHECK(glm::length(soft_cap(small, 20)) == doctest::Approx(0.5).epsilon(1e-3));
    const glm::dvec3 c = soft_cap(long_one, 20);
    CHECK(glm::length(c) < 20);
    CHECK(glm::length(c) > 19);
    CHECK(glm::dot(glm::normalize(c), glm::normalize(long_one)) == doctest::Approx(1));
    CHECK(glm::length(soft_cap(glm::dvec3(0.0), 20)) == 0);
}
