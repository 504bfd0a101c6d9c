// Footprints relative to a support foot (duet/footplan.h).
#include "duet/footplan.h"

#include "duet/motion.h"

#include <algorithm>
#include <cmath>

namespace duet {

FootPlacement relative_to(const FootPlacement& s, const FootPlacement& p) {
    // Forward (cos θ, -sin θ) and right (sin θ, cos θ) of the support in (x, z).
    const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
    const double dx = p.x - s.x, dz = p.z - s.z;
    return {dx * c - dz * sn, dx * sn + dz * c, wrap_angle(p.yaw - s.yaw)};
}

FootPlacement from_relative(const FootPlacement& s, const FootPlacement& l) {
    const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
    return {s.x + l.x * c + l.z * sn, s.z - l.x * sn + l.z * c, wrap_angle(s.yaw + l.yaw)};
}

double foot_turn(const Footstep& s) { return wrap_angle(s.f1.yaw - s.f0.yaw); }

std::vector<bool> pivot_steps(const DancerFootplan& plan) {
    const size_t n = plan.steps.size();
    const double step_least = kPivotStepDegrees * M_PI / 180, run_least = 2 * kPivotRunDegrees * M_PI / 180;
    std::vector<bool> pivot(n, false);
    for (size_t i = 0; i < n;) {
        // The run of steps from i turning the same way as step i, each by at least step_least.
        const double first = foot_turn(plan.steps[i]);
        size_t end = i;
        double total = 0;
        while (end < n && std::abs(foot_turn(plan.steps[end])) >= step_least && foot_turn(plan.steps[end]) * first > 0)
            total += std::abs(foot_turn(plan.steps[end++]));
        if (end == i) { ++i; continue; }
        if (total >= run_least) std::fill(pivot.begin() + long(i), pivot.begin() + long(end), true);
        i = end;
    }
    return pivot;
}

} // namespace duet
