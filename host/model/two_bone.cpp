// The analytic two-bone solve (duet/two_bone.h): law of cosines in the plane of root, target
// and pole. The in-plane perpendicular comes from cross products, not from subtracting the
// projection, which keeps full precision at nearly straight joints.
#include "duet/two_bone.h"

#include "duet/error.h"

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

TwoBoneAim aim_two_bone(const glm::dvec3& upper_bone, const glm::dvec3& lower_bone, const glm::dquat& upper,
                        const glm::dquat& lower, const glm::dvec3& root, const TwoBoneResult& solved) {
    const glm::dquat turn_upper = aim_rotation(upper_bone, solved.middle - root);
    TwoBoneAim out;
    out.upper = glm::normalize(turn_upper * upper);
    const glm::dquat lower_turned = turn_upper * lower;
    out.lower = glm::normalize(aim_rotation(turn_upper * lower_bone, solved.end - solved.middle) * lower_turned);
    return out;
}

// ---- the leg -----------------------------------------------------------------------------

namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::dquat& q) { return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z); }

void check(bool ok, const char* what) {
    if (!ok) throw Error(std::string("leg: ") + what);
}

} // namespace

glm::dvec3 default_pole(const LegInput& in) {
    glm::dvec3 axis = in.ankle - in.hip;
    double len = glm::length(axis);
    glm::dvec3 n = len > 0 ? axis / len : glm::dvec3(0, -1, 0);
    glm::dvec3 bend = in.knee - in.hip;
    bend -= glm::dot(bend, n) * n;  // the knee's offset from the hip-ankle line
    glm::dvec3 pole = in.knee + bend;
    if (in.toe) {
        glm::dvec3 fwd = *in.toe - in.ankle;
        double scale = glm::length(in.knee - in.hip) * 0.01;  // matters only when the leg is ~straight
        if (glm::length(fwd) > 0) pole += scale * glm::normalize(fwd);
    }
    return pole;
}

LegResult solve_leg(const LegInput& in) {
    check(finite(in.hip) && finite(in.knee) && finite(in.ankle) && finite(in.target), "non-finite position");
    check(finite(in.parent) && finite(in.hip_rot) && finite(in.knee_rot) && finite(in.ankle_rot),
          "non-finite rotation");
    check(!in.pole || finite(*in.pole), "non-finite pole");
    check(!in.toe || finite(*in.toe), "non-finite toe");
    double l1 = glm::length(in.knee - in.hip), l2 = glm::length(in.ankle - in.knee);
    check(l1 > 1e-9 && l2 > 1e-9, "zero-length thigh or shin (hip, knee and ankle must differ)");

    TwoBoneResult tb = solve_two_bone(in.hip, l1, l2, in.target, in.pole ? *in.pole : default_pole(in));
    LegResult r;
    r.knee = tb.middle;
    r.ankle = tb.end;
    r.reached = tb.reached;

    const TwoBoneAim aim = aim_two_bone(in.knee - in.hip, in.ankle - in.knee, in.hip_rot, in.knee_rot, in.hip, tb);
    r.hip_rot = aim.upper;
    r.knee_rot = aim.lower;
    r.ankle_rot = in.ankle_rot;  // a planted foot keeps its world orientation
    if (in.align_foot && glm::length(in.floor_normal) > 0 && glm::length(in.foot_up_local) > 0) {
        glm::dvec3 up = in.ankle_rot * in.foot_up_local;
        r.ankle_rot = glm::normalize(aim_rotation(up, in.floor_normal) * in.ankle_rot);
    }
    r.hip_local = glm::normalize(glm::inverse(in.parent) * r.hip_rot);
    r.knee_local = glm::normalize(glm::inverse(r.hip_rot) * r.knee_rot);
    r.ankle_local = glm::normalize(glm::inverse(r.knee_rot) * r.ankle_rot);
    return r;
}

} // namespace duet
