// The analytic two-bone solve (duet/two_bone.h): law of cosines in the plane of root, target
// and pole. The in-plane perpendicular comes from cross products, not from subtracting the
// projection, which keeps full precision at nearly straight joints.
#include "duet/two_bone.h"

#include <algorithm>
#include <cmath>

namespace duet {

static glm::dvec3 any_perpendicular(const glm::dvec3& n) {
    glm::dvec3 a = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    return glm::normalize(glm::cross(glm::cross(n, a), n));
}

TwoBoneResult solve_two_bone(const glm::dvec3& root, double l1, double l2, const glm::dvec3& target,
                             const glm::dvec3& pole) {
    TwoBoneResult r;
    glm::dvec3 to = target - root;
    double d = glm::length(to);
    glm::dvec3 n = d > 1e-12 ? to / d : glm::dvec3(0, -1, 0);
    const double max_reach = (l1 + l2) * 0.99999, min_reach = std::abs(l1 - l2) * 1.00001;
    double dc = std::clamp(d, min_reach, max_reach);
    r.reached = dc == d;
    // Unit vector toward the pole, perpendicular to n: (n x pole) x n.
    glm::dvec3 side = glm::cross(glm::cross(n, pole - root), n);
    double side_len = glm::length(side);
    glm::dvec3 u = side_len > 1e-12 ? side / side_len : any_perpendicular(n);
    double cos_a = std::clamp((l1 * l1 + dc * dc - l2 * l2) / (2 * l1 * dc), -1.0, 1.0);
    double sin_a = std::sqrt(std::max(0.0, 1 - cos_a * cos_a));
    r.middle = root + l1 * (cos_a * n + sin_a * u);
    r.end = root + dc * n;
    return r;
}

glm::dquat aim_rotation(const glm::dvec3& from, const glm::dvec3& to) {
    glm::dvec3 a = glm::normalize(from), b = glm::normalize(to);
    double c = glm::dot(a, b);
    if (c < -1 + 1e-12) {  // opposite: a half turn about any perpendicular axis
        glm::dvec3 axis = any_perpendicular(a);
        return glm::dquat(0, axis.x, axis.y, axis.z);
    }
    glm::dvec3 axis = glm::cross(a, b);
    glm::dquat q(1 + c, axis.x, axis.y, axis.z);
    return glm::normalize(q);
}

} // namespace duet
