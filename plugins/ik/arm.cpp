// The analytic arm solve (arm.h): reach, swivel circle, rotations.
#include "arm.h"

#include "swivel_limits.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace duet::ik {

namespace {

// Twice the area of the triangle with these sides (Kahan's formula: accurate for needles).
double twice_area(double a, double b, double c) {
    if (a < b) std::swap(a, b);
    if (a < c) std::swap(a, c);
    if (b < c) std::swap(b, c);
    double p = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
    return p > 0 ? 0.5 * std::sqrt(p) : 0.0;
}

// Distance shoulder-wrist for an elbow flexion f: d^2 = L1^2 + L2^2 + 2 L1 L2 cos f.
double reach_at(double l1, double l2, double flexion) {
    double d2 = l1 * l1 + l2 * l2 + 2 * l1 * l2 * std::cos(flexion);
    return d2 > 0 ? std::sqrt(d2) : 0.0;
}

// Unit (axis made perpendicular to n), via (n x a) x n, which keeps precision when a ~ n.
bool perpendicular_unit(const glm::dvec3& n, const glm::dvec3& a, glm::dvec3* out) {
    glm::dvec3 p = glm::cross(glm::cross(n, a), n);
    double len = glm::length(p);
    if (!(len > 1e-9 * glm::length(a))) return false;
    *out = p / len;
    return true;
}

} // namespace

SwivelCircle swivel_circle(const ArmProblem& p) {
    SwivelCircle c;
    double l1 = p.upper, l2 = p.lower;
    glm::dvec3 to = p.target - p.shoulder;
    double d = glm::length(to);
    c.n = d > 0 ? to / d : glm::normalize(p.ref_fallback);

    double fmin = 0, fmax = std::numbers::pi;
    if (p.limits) {
        fmin = std::clamp(p.limits->elbow_min, 0.0, std::numbers::pi);
        fmax = std::clamp(p.limits->elbow_max, fmin, std::numbers::pi);
    }
    // The outer reach without flexion limits is exactly L1 + L2 (no cos round trip).
    double dmax = fmin == 0 ? l1 + l2 : reach_at(l1, l2, fmin);
    double dmin = fmax == std::numbers::pi ? std::abs(l1 - l2) : reach_at(l1, l2, fmax);
    double scale = 1;
    if (d > dmax && p.max_stretch > 1) scale = std::min(d / dmax, p.max_stretch);
    l1 *= scale;
    l2 *= scale;
    dmax *= scale;
    dmin *= scale;
    c.upper = l1;
    c.lower = l2;
    c.d = std::clamp(d, dmin, dmax);

    double area2 = twice_area(l1, l2, c.d);  // = L1 d sin(a) = L1 L2 sin(flexion)
    if (c.d > 0) {
        c.cos_a = (l1 * l1 + c.d * c.d - l2 * l2) / (2 * l1 * c.d);
        c.sin_a = area2 / (l1 * c.d);
    } else {  // folded onto the shoulder: the upper arm is perpendicular to n
        c.cos_a = 0;
        c.sin_a = 1;
    }
    c.cos_f = (c.d * c.d - l1 * l1 - l2 * l2) / (2 * l1 * l2);
    c.sin_f = area2 / (l1 * l2);
    c.cos_a = std::clamp(c.cos_a, -1.0, 1.0);
    c.cos_f = std::clamp(c.cos_f, -1.0, 1.0);

    if (!perpendicular_unit(c.n, p.ref_axis, &c.u) && !perpendicular_unit(c.n, p.ref_fallback, &c.u)) {
        glm::dvec3 any = std::abs(c.n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
        perpendicular_unit(c.n, any, &c.u);
    }
    c.v = glm::cross(c.n, c.u);
    return c;
}

double swivel_of(const SwivelCircle& c, const glm::dvec3& shoulder, const glm::dvec3& point, double fallback) {
    glm::dvec3 q = point - shoulder;
    double x = glm::dot(q, c.u), y = glm::dot(q, c.v);
    if (!(std::hypot(x, y) > 1e-12 * (glm::length(q) + 1e-300))) return fallback;
    return std::atan2(y, x);
}

glm::dvec3 elbow_at(const SwivelCircle& c, const glm::dvec3& shoulder, double psi) {
    return shoulder + c.upper * upper_frame(c, psi)[0];
}

glm::dmat3 upper_frame(const SwivelCircle& c, double psi) {
    double cs = std::cos(psi), sn = std::sin(psi);
    glm::dvec3 w = cs * c.u + sn * c.v;  // unit, perpendicular to n: toward the elbow
    glm::dmat3 r;
    r[0] = c.cos_a * c.n + c.sin_a * w;   // along the upper arm
    r[1] = c.sin_a * c.n - c.cos_a * w;   // toward the forearm's side
    r[2] = sn * c.u - cs * c.v;           // hinge = w x n
    return r;
}

ArmPose solve_arm(const ArmProblem& p) {
    ArmPose out;
    SwivelCircle c = swivel_circle(p);
    out.stretch = c.upper / p.upper;
    out.reached = std::abs(c.d - glm::length(p.target - p.shoulder)) <= 1e-12 * (c.d + 1);

    double wanted = p.swivel;
    if (p.swivel_from != SwivelFrom::Angle) wanted = swivel_of(c, p.shoulder, p.swivel_point, p.swivel);
    out.wanted_swivel = wanted;
    double psi = wanted;
    if (p.limits && (p.limits->shoulder.on || (p.limits->wrist.on && p.has_hand_goal))) {
        SwivelConstraints k = swivel_constraints(*p.limits, c, p.torso, p.has_hand_goal, p.hand_goal);
        psi = nearest_feasible(k, wanted, &out.feasible);
        out.swivel_clamped = psi != wanted;
    }
    out.swivel = psi;

    out.upper = upper_frame(c, psi);
    glm::dmat3 f = out.upper;
    f[0] = c.cos_f * out.upper[0] + c.sin_f * out.upper[1];
    f[1] = -c.sin_f * out.upper[0] + c.cos_f * out.upper[1];
    out.forearm = f;
    out.flexion = std::atan2(c.sin_f, c.cos_f);
    out.elbow = p.shoulder + c.upper * out.upper[0];
    out.wrist = out.elbow + c.lower * f[0];
    out.shoulder_local = glm::transpose(p.torso) * out.upper;
    if (p.has_hand_goal) out.wrist_local = glm::transpose(f) * p.hand_goal;
    return out;
}

glm::dvec3 euler_zyx(const glm::dmat3& r) {
    // r[col][row]; m20 = -sin y, m21 = cos y sin x, m22 = cos y cos x, m10 = sin z cos y, m00 = cos z cos y.
    double y = std::asin(std::clamp(-r[0][2], -1.0, 1.0));
    double x = std::atan2(r[1][2], r[2][2]);
    double z = std::atan2(r[0][1], r[0][0]);
    return {z, y, x};
}

glm::dmat3 from_euler_zyx(const glm::dvec3& zyx) {
    double cz = std::cos(zyx.x), sz = std::sin(zyx.x);
    double cy = std::cos(zyx.y), sy = std::sin(zyx.y);
    double cx = std::cos(zyx.z), sx = std::sin(zyx.z);
    glm::dmat3 rz(cz, sz, 0, -sz, cz, 0, 0, 0, 1);
    glm::dmat3 ry(cy, 0, -sy, 0, 1, 0, sy, 0, cy);
    glm::dmat3 rx(1, 0, 0, 0, cx, sx, 0, -sx, cx);
    return rz * ry * rx;
}

} // namespace duet::ik
