// Arms clear of the bodies (clearance.h).
#include "clearance.h"

#include <algorithm>
#include <cmath>

namespace duet::ik {

glm::dvec2 closest_params(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& q0, const glm::dvec3& q1) {
    const glm::dvec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
    const double a = glm::dot(d1, d1), e = glm::dot(d2, d2), f = glm::dot(d2, r);
    double s = 0, t = 0;
    if (a < 1e-12 && e < 1e-12) return {0, 0};
    if (a < 1e-12) return {0, std::clamp(f / e, 0.0, 1.0)};
    const double c = glm::dot(d1, r);
    if (e < 1e-12) return {std::clamp(-c / a, 0.0, 1.0), 0};
    const double b = glm::dot(d1, d2), den = a * e - b * b;
    s = den > 1e-12 ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
    t = (b * s + f) / e;
    if (t < 0) t = 0, s = std::clamp(-c / a, 0.0, 1.0);
    else if (t > 1) t = 1, s = std::clamp((b - c) / a, 0.0, 1.0);
    return {s, t};
}

double capsule_distance(const glm::dvec3& p0, const glm::dvec3& p1, const Capsule& c) {
    const glm::dvec2 st = closest_params(p0, p1, c.a, c.b);
    return glm::length(p0 + st.x * (p1 - p0) - (c.a + st.y * (c.b - c.a))) - c.radius;
}

glm::dvec3 soft_cap(const glm::dvec3& v, double most) {
    const double len = glm::length(v);
    return len > 1e-9 && most > 0 ? v * (most * std::tanh(len / most) / len) : glm::dvec3(0.0);
}

double soft_ramp(double x, double soft) {
    if (x <= 0) return 0;
    if (soft <= 0 || x >= soft) return x - soft / 2;
    return x * x / (2 * soft);
}

namespace {

// The push of a point p whose nearest axis point is q.
glm::dvec3 push_from(const glm::dvec3& p, const glm::dvec3& q, const Capsule& c, double keep, double soft, const glm::dvec3& away) {
    const glm::dvec3 out = p - q;
    const double len = glm::length(out), push = soft_ramp(c.radius + keep - len, soft);
    if (push <= 0) return glm::dvec3(0.0);
    return (len > 1e-6 ? out / len : away) * push;
}

} // namespace

glm::dvec3 point_push(const glm::dvec3& x, const Capsule& c, double keep, double soft, const glm::dvec3& away) {
    const glm::dvec2 st = closest_params(x, x, c.a, c.b);
    return push_from(x, c.a + st.y * (c.b - c.a), c, keep, soft, away);
}

glm::dvec3 wrist_push(const glm::dvec3& elbow, const glm::dvec3& wrist, const Capsule& c, double keep, double soft,
                      const glm::dvec3& away) {
    const glm::dvec2 st = closest_params(elbow, wrist, c.a, c.b);
    const glm::dvec3 p = elbow + st.x * (wrist - elbow);
    return push_from(p, c.a + st.y * (c.b - c.a), c, keep, soft, away) / std::max(st.x, 0.5);
}

} // namespace duet::ik
