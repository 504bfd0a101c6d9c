// test_label_spots.cpp: labels placed by free_spot never cover one another, and stay as near
// their own place as the free rings allow.
#include <doctest/doctest.h>

#include "label_spots.h"

#include <cmath>

using duet::viewer::free_spot;
using duet::viewer::PlacedBoxes;

namespace {
bool overlap(const glm::vec4& a, const glm::vec4& b) {
    return std::abs(a.x - b.x) < a.z + b.z && std::abs(a.y - b.y) < a.w + b.w;
}
} // namespace

TEST_CASE("labels on one spot (steps in place) are moved apart, the first kept where it is") {
    PlacedBoxes placed;
    const glm::vec2 c{100, 50};
    const glm::vec2 first = free_spot(placed, c, 10, 6);
    CHECK(first.x == c.x);
    CHECK(first.y == c.y);
    for (int i = 0; i < 8; ++i) free_spot(placed, c, 10, 6);
    REQUIRE(placed.size() == 9);
    for (size_t i = 0; i < placed.size(); ++i)
        for (size_t j = i + 1; j < placed.size(); ++j) CHECK_FALSE(overlap(placed[i], placed[j]));
    // The second goes to the first ring: right above, one box height and a gap away.
    CHECK(placed[1].x == doctest::Approx(100));
    CHECK(placed[1].y == doctest::Approx(50 - (2 * 6 + 2)));
}

TEST_CASE("a label with room at its own place stays there") {
    PlacedBoxes placed;
    free_spot(placed, {0, 0}, 10, 6);
    const glm::vec2 far = free_spot(placed, {100, 0}, 10, 6);
    CHECK(far.x == 100);
    CHECK(far.y == 0);
}
