// The leg solve (leg.h): two-bone positions from libduet, rotations by shortest arcs.
#include "leg.h"

#include "duet/error.h"
#include "duet/two_bone.h"

#include <cmath>

namespace duet::ik {

namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::dquat& q) { return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z); }

void check(bool ok, const char* what) {
    if (!ok) throw Error(std::string("ik leg: ") + what);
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

    glm::dquat dh = aim_rotation(in.knee - in.hip, r.knee - in.hip);
    r.hip_rot = glm::normalize(dh * in.hip_rot);
    glm::dquat dk = aim_rotation(dh * (in.ankle - in.knee), r.ankle - r.knee);
    r.knee_rot = glm::normalize(dk * dh * in.knee_rot);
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

} // namespace duet::ik
