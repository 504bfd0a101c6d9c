// Joint limits as feasible swivel intervals (plugins/ik/swivel_limits.h), checked against the Euler
// angles of the solved rotations themselves (an independent test of the trig formulation).
#include <doctest/doctest.h>

#include "arm.h"
#include "ik_test_util.h"
#include "swivel_limits.h"

#include <algorithm>
#include <cmath>

using namespace duet::ik;
using namespace duet::ik::test;

namespace {

constexpr double kPi = std::numbers::pi;

AngleRange random_range(duet::Random& r, double lo_max, double hi_max) {
    return {-uniform(r, 0.2, lo_max), uniform(r, 0.2, hi_max)};
}

EulerLimits random_limits(duet::Random& r) {
    EulerLimits l;
    l.on = true;
    l.z = random_range(r, 2.5, 2.5);
    l.y = random_range(r, 1.4, 1.4);
    l.x = random_range(r, 2.5, 2.5);
    return l;
}

// The angles in the limits (tolerance in radians).
bool within(const EulerLimits& l, const glm::dmat3& m, double tol) {
    glm::dvec3 e = euler_zyx(m);
    return angle_in(e.x, l.z.lo, l.z.hi, tol) && e.y >= l.y.lo - tol && e.y <= l.y.hi + tol &&
           angle_in(e.z, l.x.lo, l.x.hi, tol);
}

struct Setup {
    ArmProblem p;
    ArmLimits limits;
};

// A random arm with random limits on shoulder, elbow and (for with_wrist) wrist, arranged so that
// some swivel angle is feasible: the torso and the hand goal are built from a pose at a random
// psi0 with angles inside the limits.
Setup random_setup(duet::Random& r, bool with_wrist) {
    Setup s;
    s.p.shoulder = {uniform(r, -50, 50), uniform(r, 80, 150), uniform(r, -50, 50)};
    s.p.upper = uniform(r, 20, 35);
    s.p.lower = uniform(r, 20, 35);
    s.limits.shoulder = random_limits(r);
    s.limits.elbow_min = uniform(r, 0, 0.3);
    s.limits.elbow_max = uniform(r, 2.0, 2.8);
    double flex = uniform(r, s.limits.elbow_min, s.limits.elbow_max);
    double d = std::sqrt(s.p.upper * s.p.upper + s.p.lower * s.p.lower + 2 * s.p.upper * s.p.lower * std::cos(flex));
    s.p.target = s.p.shoulder + d * unit(r);
    s.p.limits = &s.limits;
    SwivelCircle c = swivel_circle(s.p);
    double psi0 = uniform(r, -kPi, kPi);
    glm::dmat3 u0 = upper_frame(c, psi0);
    auto inside = [&](const EulerLimits& l) {
        return glm::dvec3(uniform(r, l.z.lo, l.z.hi), uniform(r, l.y.lo, l.y.hi), uniform(r, l.x.lo, l.x.hi));
    };
    s.p.torso = u0 * glm::transpose(from_euler_zyx(inside(s.limits.shoulder)));
    if (with_wrist) {
        s.limits.wrist = random_limits(r);
        ArmProblem at0 = s.p;
        at0.limits = nullptr;
        at0.swivel = psi0;
        ArmPose a0 = solve_arm(at0);
        s.p.has_hand_goal = true;
        s.p.hand_goal = a0.forearm * from_euler_zyx(inside(s.limits.wrist));
    }
    s.p.swivel = uniform(r, -kPi, kPi);
    return s;
}

bool pose_within(const Setup& s, const ArmPose& a, double tol) {
    bool ok = within(s.limits.shoulder, a.shoulder_local, tol) && a.flexion >= s.limits.elbow_min - tol &&
              a.flexion <= s.limits.elbow_max + tol;
    if (s.limits.wrist.on) ok = ok && within(s.limits.wrist, a.wrist_local, tol);
    return ok;
}

} // namespace

TEST_CASE("limits: after clamping every joint is inside its limits") {
    duet::Random rng(11);
    const int trials = 100000;
    int clamped = 0, infeasible = 0;
    double worst_err = 0;
    for (int i = 0; i < trials; ++i) {
        Setup s = random_setup(rng, i % 2 == 1);
        ArmPose a = solve_arm(s.p);
        REQUIRE(a.feasible);  // psi0 is feasible by construction
        clamped += a.swivel_clamped;
        infeasible += !a.feasible;
        REQUIRE(pose_within(s, a, 1e-9));
        // Clamping moves the swivel only: the target is still reached exactly.
        worst_err = std::max(worst_err, glm::length(a.wrist - s.p.target));
        if (!a.swivel_clamped) REQUIRE(a.swivel == s.p.swivel);
    }
    MESSAGE(clamped << " of " << trials << " wanted swivel angles were clamped");
    CHECK(clamped > trials / 10);  // the test exercises clamping, not only the fast path
    CHECK(worst_err < 1e-9);
}

TEST_CASE("limits: the feasible arcs match a brute-force scan, and the nearest angle is chosen") {
    duet::Random rng(12);
    const int grid = 3600;
    for (int i = 0; i < 2000; ++i) {
        Setup s = random_setup(rng, i % 2 == 1);
        SwivelCircle c = swivel_circle(s.p);
        SwivelConstraints k = swivel_constraints(s.limits, c, s.p.torso, s.p.has_hand_goal, s.p.hand_goal);
        std::vector<Arc> arcs = feasible_arcs(k);
        ArmPose chosen = solve_arm(s.p);
        double best_dist = INFINITY;
        for (int g = 0; g < grid; ++g) {
            double psi = -kPi + 2 * kPi * (g + 0.5) / grid;
            ArmProblem q = s.p;
            q.limits = nullptr;
            q.swivel = psi;
            ArmPose a = solve_arm(q);
            bool truth = pose_within(s, a, 0);
            bool in_arcs = false;
            double near_edge = INFINITY;
            for (const Arc& arc : arcs) {
                if (angle_in(psi, arc.lo, arc.hi, 0)) in_arcs = true;
                near_edge = std::min({near_edge, std::abs(std::remainder(psi - arc.lo, 2 * kPi)),
                                      std::abs(std::remainder(psi - arc.hi, 2 * kPi))});
            }
            if (near_edge > 1e-6) REQUIRE(truth == in_arcs);
            if (truth) best_dist = std::min(best_dist, std::abs(std::remainder(psi - s.p.swivel, 2 * kPi)));
        }
        // No feasible grid angle is nearer to the wanted one than the chosen (up to a grid step).
        double chosen_dist = std::abs(std::remainder(chosen.swivel - s.p.swivel, 2 * kPi));
        REQUIRE(chosen_dist <= best_dist + 2 * kPi / grid);
    }
}

TEST_CASE("limits: the elbow limits clamp the reach") {
    ArmLimits lim;
    lim.elbow_min = 0.5;  // never straighter than 0.5 rad
    lim.elbow_max = 2.0;
    ArmProblem p;
    p.upper = 30;
    p.lower = 25;
    p.limits = &lim;
    p.target = {0, -100, 0};
    ArmPose far = solve_arm(p);
    CHECK_FALSE(far.reached);
    CHECK(far.flexion == doctest::Approx(0.5));
    CHECK(glm::length(far.wrist - glm::dvec3(0, -glm::length(far.wrist), 0)) < 1e-9);
    p.target = {0, -1, 0};
    ArmPose near = solve_arm(p);
    CHECK(near.flexion == doctest::Approx(2.0));
}

TEST_CASE("limits: with no feasible swivel the least violating one is used and reported") {
    ArmLimits lim;
    lim.shoulder.on = true;
    lim.shoulder.y = {0.5, 0.6};   // a narrow band of the middle angle...
    lim.shoulder.z = {-0.01, 0.01};
    lim.shoulder.x = {-0.01, 0.01};  // ...with the outer angles nearly locked
    ArmProblem p;
    p.upper = 30;
    p.lower = 25;
    p.limits = &lim;
    p.target = {0, 0, 50};  // needs the arm along +Z: impossible with those limits
    ArmPose a = solve_arm(p);
    CHECK_FALSE(a.feasible);
    CHECK(glm::length(a.wrist - p.target) < 1e-9);  // the target is still reached
}
