// Properties of the analytic arm (plugins/ik/arm.h) over many random targets.
#include <doctest/doctest.h>

#include "arm.h"
#include "ik_test_util.h"

#include <algorithm>
#include <cmath>

using namespace duet::ik;
using namespace duet::ik::test;

namespace {

constexpr int kTrials = 100000;

struct Case {
    ArmProblem p;
    double d = 0;
};

// A random arm (lengths 15-45 cm, anywhere in a 2 m cube) and a target at distance in [lo, hi]
// as fractions between the inner and the outer reach.
Case random_case(duet::Random& r, double lo, double hi) {
    Case c;
    c.p.shoulder = {uniform(r, -100, 100), uniform(r, -100, 100), uniform(r, -100, 100)};
    c.p.upper = uniform(r, 15, 45);
    c.p.lower = uniform(r, 15, 45);
    double inner = std::abs(c.p.upper - c.p.lower), outer = c.p.upper + c.p.lower;
    c.d = inner + (outer - inner) * uniform(r, lo, hi);
    c.p.target = c.p.shoulder + c.d * unit(r);
    c.p.swivel = uniform(r, -std::numbers::pi, std::numbers::pi);
    return c;
}

// Where the wrist ends by forward kinematics of the solution's rotations.
glm::dvec3 fk_wrist(const ArmProblem& p, const ArmPose& a) {
    return p.shoulder + p.upper * a.stretch * a.upper[0] + p.lower * a.stretch * a.forearm[0];
}

bool orthonormal(const glm::dmat3& m, double tol) {
    return max_diff(glm::transpose(m) * m, glm::dmat3(1.0)) < tol && glm::determinant(m) > 0;
}

} // namespace

TEST_CASE("arm: reachable targets are reached to 1e-9 with unchanged bones") {
    duet::Random rng(1);
    double worst_err = 0, worst_bone = 0;
    int reached = 0;
    for (int i = 0; i < kTrials; ++i) {
        Case c = random_case(rng, 0.0, 1.0);
        ArmPose a = solve_arm(c.p);
        worst_err = std::max(worst_err, glm::length(fk_wrist(c.p, a) - c.p.target));
        worst_err = std::max(worst_err, glm::length(a.wrist - c.p.target));
        worst_bone = std::max(worst_bone, std::abs(glm::length(a.elbow - c.p.shoulder) - c.p.upper));
        worst_bone = std::max(worst_bone, std::abs(glm::length(a.wrist - a.elbow) - c.p.lower));
        reached += a.reached;
        REQUIRE(orthonormal(a.upper, 1e-12));
        REQUIRE(orthonormal(a.forearm, 1e-12));
        // The elbow is a hinge: both frames share the Z axis, the flexion is in [0, pi].
        REQUIRE(glm::length(a.upper[2] - a.forearm[2]) < 1e-12);
        REQUIRE(a.flexion >= 0);
        REQUIRE(a.flexion <= std::numbers::pi);
    }
    MESSAGE("worst end-effector error " << worst_err << " cm, worst bone change " << worst_bone << " cm");
    CHECK(worst_err < 1e-9);
    CHECK(worst_bone < 1e-9);
    CHECK(reached == kTrials);
}

TEST_CASE("arm: nearly straight and nearly folded elbows keep full precision") {
    duet::Random rng(2);
    double worst = 0;
    for (int i = 0; i < 20000; ++i) {
        // Bends of 1e-9 .. 1e-2 rad from straight, and the same from fully folded.
        Case c = random_case(rng, 0, 1);
        double bend = std::pow(10.0, uniform(rng, -9, -2));
        bool fold = i % 2;
        double l1 = c.p.upper, l2 = c.p.lower;
        double flex = fold ? std::numbers::pi - bend : bend;
        double d = std::sqrt(l1 * l1 + l2 * l2 + 2 * l1 * l2 * std::cos(flex));
        c.p.target = c.p.shoulder + d * glm::normalize(c.p.target - c.p.shoulder);
        ArmPose a = solve_arm(c.p);
        worst = std::max(worst, glm::length(fk_wrist(c.p, a) - c.p.target));
    }
    MESSAGE("worst error near the singular bends " << worst << " cm");
    CHECK(worst < 1e-9);
}

TEST_CASE("arm: unreachable targets end on the clamped point of the ray") {
    duet::Random rng(3);
    double worst = 0;
    for (int i = 0; i < kTrials; ++i) {
        bool far = i % 2 == 0;
        Case c = random_case(rng, 0, 1);
        glm::dvec3 n = glm::normalize(c.p.target - c.p.shoulder);
        double outer = c.p.upper + c.p.lower, inner = std::abs(c.p.upper - c.p.lower);
        double d = far ? outer * uniform(rng, 1.0001, 3) : inner * uniform(rng, 0.01, 0.9999);
        c.p.target = c.p.shoulder + d * n;
        ArmPose a = solve_arm(c.p);
        glm::dvec3 expected = c.p.shoulder + (far ? outer : inner) * n;
        worst = std::max(worst, glm::length(a.wrist - expected));
        worst = std::max(worst, glm::length(fk_wrist(c.p, a) - expected));
        REQUIRE_FALSE(a.reached);
        REQUIRE(std::abs(glm::length(a.elbow - c.p.shoulder) - c.p.upper) < 1e-9);
    }
    CHECK(worst < 1e-9);
}

TEST_CASE("arm: stretch reaches a little further, scaling both bones alike") {
    duet::Random rng(4);
    for (int i = 0; i < 10000; ++i) {
        Case c = random_case(rng, 0, 1);
        glm::dvec3 n = glm::normalize(c.p.target - c.p.shoulder);
        double outer = c.p.upper + c.p.lower;
        double d = outer * uniform(rng, 1.001, 1.4);
        c.p.target = c.p.shoulder + d * n;
        c.p.max_stretch = 1.2;
        ArmPose a = solve_arm(c.p);
        double s = std::min(d / outer, 1.2);
        REQUIRE(a.stretch == doctest::Approx(s).epsilon(1e-12));
        REQUIRE(a.reached == (d <= 1.2 * outer));
        REQUIRE(glm::length(a.wrist - (c.p.shoulder + s * outer * n)) < 1e-9);
        REQUIRE(glm::length(a.elbow - c.p.shoulder) == doctest::Approx(s * c.p.upper).epsilon(1e-12));
    }
}

TEST_CASE("arm: the swivel angle round-trips through the elbow and the pole") {
    duet::Random rng(5);
    double worst = 0;
    for (int i = 0; i < kTrials; ++i) {
        Case c = random_case(rng, 0.01, 0.99);
        ArmPose a = solve_arm(c.p);
        SwivelCircle circle = swivel_circle(c.p);
        // The elbow lies on the circle.
        glm::dvec3 from_centre = a.elbow - circle.center(c.p.shoulder);
        REQUIRE(std::abs(glm::dot(from_centre, circle.n)) < 1e-9);
        REQUIRE(std::abs(glm::length(from_centre) - circle.radius()) < 1e-9);
        double back = swivel_of(circle, c.p.shoulder, a.elbow, NAN);
        worst = std::max(worst, std::abs(std::remainder(back - c.p.swivel, 2 * std::numbers::pi)));
        // Driving the solve by that elbow, or by a pole beyond it, gives the same pose.
        ArmProblem q = c.p;
        q.swivel = 0;
        q.swivel_from = i % 2 ? SwivelFrom::Elbow : SwivelFrom::Pole;
        q.swivel_point = i % 2 ? a.elbow : a.elbow + uniform(rng, 0.5, 5) * (a.elbow - circle.center(c.p.shoulder));
        ArmPose b = solve_arm(q);
        REQUIRE(max_diff(a.upper, b.upper) < 1e-8);
    }
    MESSAGE("worst swivel round trip " << worst << " rad");
    CHECK(worst < 1e-9);
}

TEST_CASE("arm: psi = 0 puts the elbow toward the reference axis") {
    duet::Random rng(6);
    for (int i = 0; i < 1000; ++i) {
        Case c = random_case(rng, 0.05, 0.95);
        SwivelCircle circle = swivel_circle(c.p);
        glm::dvec3 e0 = elbow_at(circle, c.p.shoulder, 0);
        // No other angle puts the elbow lower (further along the "down" reference axis).
        for (int k = 1; k < 36; ++k) {
            glm::dvec3 e = elbow_at(circle, c.p.shoulder, k * std::numbers::pi / 18);
            REQUIRE(glm::dot(e - e0, c.p.ref_axis) <= 1e-9);
        }
    }
}

TEST_CASE("arm: a small move of the target gives a small change of the joints") {
    duet::Random rng(7);
    const double delta = 1e-6;  // cm
    double worst_ratio = 0;
    for (int i = 0; i < kTrials; ++i) {
        Case c = random_case(rng, 0.1, 0.9);
        glm::dvec3 n = glm::normalize(c.p.target - c.p.shoulder);
        if (std::abs(glm::dot(n, c.p.ref_axis)) > std::cos(0.2)) continue;  // the ref-axis switch
        ArmPose a = solve_arm(c.p);
        ArmProblem q = c.p;
        q.target += delta * unit(rng);
        ArmPose b = solve_arm(q);
        double change = angle_between(a.upper, b.upper) + std::abs(a.flexion - b.flexion);
        worst_ratio = std::max(worst_ratio, change / delta);
    }
    MESSAGE("worst joint change per cm of target motion " << worst_ratio << " rad/cm");
    // Arms of >= 15 cm, 10% away from the reach limits, 0.2 rad away from the reference axis:
    // a few radians per cm at most; a flip of the swivel would show as ~1e6.
    CHECK(worst_ratio < 10);
}

TEST_CASE("arm: sweeping the target around the shoulder never flips the swivel") {
    // IKAN flips the swivel circle when the target passes behind the shoulder; we must not.
    ArmProblem p;
    p.upper = 30;
    p.lower = 28;
    p.swivel = 0.4;
    double worst = 0;
    glm::dmat3 prev{0.0};
    const int steps = 20000;
    for (int k = 0; k <= steps; ++k) {
        double t = 2 * std::numbers::pi * k / steps;
        // A horizontal circle (never near the down axis) that passes in front and behind.
        p.target = 45.0 * glm::dvec3(std::cos(t), 0.3 * std::sin(3 * t), std::sin(t));
        ArmPose a = solve_arm(p);
        if (k > 0) worst = std::max(worst, angle_between(prev, a.upper));
        prev = a.upper;
    }
    MESSAGE("largest joint step along the sweep " << worst << " rad");
    CHECK(worst < 0.01);
}

TEST_CASE("arm: Euler helpers are inverse to each other") {
    duet::Random rng(8);
    for (int i = 0; i < 10000; ++i) {
        glm::dvec3 e(uniform(rng, -3.1, 3.1), uniform(rng, -1.5, 1.5), uniform(rng, -3.1, 3.1));
        glm::dvec3 back = euler_zyx(from_euler_zyx(e));
        REQUIRE(glm::length(back - e) < 1e-9);
    }
    // Rz alone turns +X toward +Y (a right-handed rotation about Z).
    glm::dmat3 rz = from_euler_zyx({std::numbers::pi / 2, 0, 0});
    CHECK(glm::length(rz * glm::dvec3(1, 0, 0) - glm::dvec3(0, 1, 0)) < 1e-12);
}
