// The C face of the leg solver: double arrays in, double arrays out, no exception escapes.
#include "service.h"

#include "leg.h"

#include <exception>
#include <string>

namespace duet::ik {

namespace {

thread_local std::string g_last_error;

glm::dvec3 vec(const double v[3]) { return {v[0], v[1], v[2]}; }
glm::dquat quat(const double q[4]) { return {q[0], q[1], q[2], q[3]}; }  // w, x, y, z
void put(double out[3], const glm::dvec3& v) { out[0] = v.x, out[1] = v.y, out[2] = v.z; }
void put(double out[4], const glm::dquat& q) { out[0] = q.w, out[1] = q.x, out[2] = q.y, out[3] = q.z; }

int solve(const duet_ik_leg_in* in, duet_ik_leg_out* out) noexcept {
    if (!in || !out) {
        g_last_error = "ik leg: NULL input or output";
        return DUET_IK_LEG_BAD_INPUT;
    }
    try {
        LegInput li;
        li.hip = vec(in->hip);
        li.knee = vec(in->knee);
        li.ankle = vec(in->ankle);
        li.parent = quat(in->parent_rotation);
        li.hip_rot = quat(in->hip_rotation);
        li.knee_rot = quat(in->knee_rotation);
        li.ankle_rot = quat(in->ankle_rotation);
        li.target = vec(in->target);
        if (in->has_pole) li.pole = vec(in->pole);
        if (in->has_toe) li.toe = vec(in->toe);
        li.align_foot = in->align_foot != 0;
        li.floor_normal = vec(in->floor_normal);
        li.foot_up_local = vec(in->foot_up_local);
        LegResult r = solve_leg(li);
        put(out->knee, r.knee);
        put(out->ankle, r.ankle);
        put(out->hip_local, r.hip_local);
        put(out->knee_local, r.knee_local);
        put(out->ankle_local, r.ankle_local);
        put(out->hip_rotation, r.hip_rot);
        put(out->knee_rotation, r.knee_rot);
        put(out->ankle_rotation, r.ankle_rot);
        return r.reached ? DUET_IK_LEG_REACHED : DUET_IK_LEG_CLAMPED;
    } catch (const std::exception& e) {
        g_last_error = e.what();
    } catch (...) {
        g_last_error = "ik leg: unknown error";
    }
    return DUET_IK_LEG_BAD_INPUT;
}

const char* last_error() noexcept { return g_last_error.c_str(); }

const duet_ik_leg_v1 kLegService = {sizeof(duet_ik_leg_v1), &solve, &last_error};

} // namespace

const duet_ik_leg_v1* leg_service() { return &kLegService; }

} // namespace duet::ik
