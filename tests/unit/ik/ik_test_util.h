// Random geometry for the ik property tests (deterministic: duet::Random).
#pragma once

#include "duet/random.h"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace duet::ik::test {

inline double uniform(Random& r, double lo, double hi) { return lo + (hi - lo) * r.uniform(); }

// A uniformly distributed unit vector.
inline glm::dvec3 unit(Random& r) {
    double z = uniform(r, -1, 1), a = uniform(r, -std::numbers::pi, std::numbers::pi);
    double s = std::sqrt(1 - z * z);
    return {s * std::cos(a), s * std::sin(a), z};
}

inline glm::dmat3 rotation(Random& r) {
    glm::dquat q(uniform(r, -1, 1), uniform(r, -1, 1), uniform(r, -1, 1), uniform(r, -1, 1));
    return glm::mat3_cast(glm::normalize(q));
}

// Largest |a - b| over the entries.
inline double max_diff(const glm::dmat3& a, const glm::dmat3& b) {
    double m = 0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) m = std::max(m, std::abs(a[c][r] - b[c][r]));
    return m;
}

// The angle of the rotation a^T b (how far apart two frames are).
inline double angle_between(const glm::dmat3& a, const glm::dmat3& b) {
    glm::dmat3 d = glm::transpose(a) * b;
    double c = (d[0][0] + d[1][1] + d[2][2] - 1) / 2;
    return std::acos(std::clamp(c, -1.0, 1.0));
}

// angle within [lo, hi] modulo 2 pi, with a tolerance.
inline bool angle_in(double a, double lo, double hi, double tol) {
    if (hi - lo >= 2 * std::numbers::pi) return true;
    double t = std::remainder(a - lo, 2 * std::numbers::pi);
    if (t < -tol) t += 2 * std::numbers::pi;
    return t <= hi - lo + tol;
}

} // namespace duet::ik::test
