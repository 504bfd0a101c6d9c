// Steps in the support foot's frame (steps.h).
#include <doctest/doctest.h>

#include "procedural_steps.h"
#include "steps.h"

#include <cmath>

using namespace duet;
using namespace duet::stepspace;

TEST_CASE("relative_to and from_relative are inverses; +X forward, +Z right") {
    FootPlacement sup{10, -5, 0.7};
    FootPlacement local{20, -15, -0.3};
    FootPlacement world = from_relative(sup, local);
    FootPlacement back = relative_to(sup, world);
    CHECK(back.x == doctest::Approx(local.x));
    CHECK(back.z == doctest::Approx(local.z));
    CHECK(back.yaw == doctest::Approx(local.yaw));
    // A support facing +X: forward is +X, right is +Z.
    FootPlacement f = relative_to({0, 0, 0}, {3, 4, 0});
    CHECK(f.x == doctest::Approx(3));
    CHECK(f.z == doctest::Approx(4));
    // A support turned left by 90 degrees faces -Z; a point at -Z is straight ahead.
    FootPlacement g = relative_to({0, 0, M_PI / 2}, {0, -7, 0});
    CHECK(g.x == doctest::Approx(7));
    CHECK(g.z == doctest::Approx(0).epsilon(1e-9));
}

TEST_CASE("steps of the mambo clip reproduce the planned X, Z, Rot") {
    ProceduralClip clip = make_builtin_clips()[0];
    StepExtraction ex = extract_steps(clip.motion, clip.contacts);
    CHECK(ex.rejected == 0);
    REQUIRE(ex.steps.size() == 6);
    const double want[6][3] = {{20, -20, 0}, {-20, 20, 0}, {0, -20, 0}, {-20, 20, 0}, {20, -20, 0}, {0, 20, 0}};
    const int foot[6] = {0, 1, 0, 1, 0, 1};
    for (int i = 0; i < 6; ++i) {
        const Step& s = ex.steps[size_t(i)];
        CHECK(int(s.foot) == foot[i]);
        CHECK(s.params.f1x == doctest::Approx(want[i][0]).epsilon(1e-6));
        CHECK(s.params.f1z == doctest::Approx(want[i][1]).epsilon(1e-6));
        CHECK(s.params.swing == doctest::Approx(0.35 * 0.5).epsilon(0.2));
        CHECK(s.params.stance_before >= 0);
        CHECK(s.params.stance_after >= 0);
    }
}

TEST_CASE("stance sorting: one long stance supports several steps of the other foot") {
    ProceduralClip clip = make_builtin_clips()[4];  // pasito: four left steps over one right stance
    StepExtraction ex = extract_steps(clip.motion, clip.contacts);
    int left_on_first_right = 0;
    for (const Step& s : ex.steps)
        if (s.foot == Foot::Left && std::abs(s.sup.x) < 1e-6 && std::abs(s.sup.z - 10) < 1e-6) ++left_on_first_right;
    CHECK(left_on_first_right == 4);
    // Rot of a turn: cumbia's first step turns the left foot 90 degrees left.
    StepExtraction cumbia = extract_steps(make_builtin_clips()[2].motion, make_builtin_clips()[2].contacts);
    CHECK(cumbia.steps[0].params.f1yaw == doctest::Approx(M_PI / 2));
}

TEST_CASE("mirroring swaps the feet and negates lateral offsets and yaws") {
    ProceduralClip clip = make_builtin_clips()[2];
    StepExtraction ex = extract_steps(clip.motion, clip.contacts);
    const Step& s = ex.steps[0];
    Step m = mirrored(s);
    CHECK(m.foot == other_foot(s.foot));
    CHECK(m.mirrored);
    CHECK(m.params.f1z == doctest::Approx(-s.params.f1z));
    CHECK(m.params.f1yaw == doctest::Approx(-s.params.f1yaw));
    CHECK(m.params.f1x == doctest::Approx(s.params.f1x));
    CHECK(m.params.swing == doctest::Approx(s.params.swing));
    Step mm = mirrored(m);
    CHECK_FALSE(mm.mirrored);
    CHECK(mm.params.f1z == doctest::Approx(s.params.f1z));
}
