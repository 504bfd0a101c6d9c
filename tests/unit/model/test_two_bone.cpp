// The analytic two-bone solve (duet/two_bone.h).
#include <doctest/doctest.h>

#include "duet/two_bone.h"

#include <initializer_list>

using namespace duet;

TEST_CASE("two-bone: reachable targets are hit exactly, bones keep their lengths") {
    const glm::dvec3 hip(0, 90, 0), pole(0, 60, 50);
    for (double y : {10.0, 30.0, 50.0}) {
        for (double z : {-20.0, 0.0, 25.0}) {
            glm::dvec3 target(5, y, z);
            TwoBoneResult r = solve_two_bone(hip, 45, 45, target, pole);
            CHECK(r.reached);
            CHECK(glm::length(r.end - target) < 1e-9);
            CHECK(glm::length(r.middle - hip) == doctest::Approx(45));
            CHECK(glm::length(r.end - r.middle) == doctest::Approx(45));
            CHECK(r.middle.z > glm::mix(hip, target, 0.5).z - 1e-9);  // bends toward the pole
        }
    }
}

TEST_CASE("two-bone: out of reach is clamped and reported") {
    TwoBoneResult r = solve_two_bone({0, 0, 0}, 10, 10, {0, -50, 0}, {0, 0, 1});
    CHECK_FALSE(r.reached);
    CHECK(glm::length(r.end) < 20);
    CHECK(glm::length(r.end) > 19.99);
}

TEST_CASE("aim_rotation turns one direction onto another") {
    glm::dvec3 a(1, 2, 3), b(-3, 0.5, 1);
    glm::dvec3 turned = aim_rotation(a, b) * glm::normalize(a);
    CHECK(glm::length(turned - glm::normalize(b)) < 1e-12);
    glm::dvec3 back = aim_rotation(a, -a) * glm::normalize(a);
    CHECK(glm::length(back + glm::normalize(a)) < 1e-12);
}
