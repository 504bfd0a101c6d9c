// The ik module: ik.solve_arm{...}, ik.solve_leg{...}, ik.hands{...}, ik.popping{...}.
// Vectors are Lua arrays {x, y, z} (cm), quaternions {w, x, y, z}, angles radians.
#include "arm.h"
#include "hands.h"

#include "duet/danceplan.h"
#include "duet/lua_classes.h"
#include "duet/luax.h"
#include "duet/motion.h"
#include "duet/two_bone.h"

#include <cmath>
#include <memory>
#include <string>

namespace duet::ik {

namespace {


// n numbers from the array at the top of the stack (popped); false if it is not one.
bool read_numbers(lua_State* L, double* out, int n) {
    bool ok = lua_type(L, -1) == LUA_TTABLE && lua_rawlen(L, -1) == size_t(n);
    for (int i = 0; ok && i < n; ++i) {
        lua_rawgeti(L, -1, i + 1);
        int isnum = 0;
        out[i] = lua_tonumberx(L, -1, &isnum);
        ok = isnum && std::isfinite(out[i]);
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    return ok;
}

glm::dvec3 vec3(lua_State* L, const lua::Options& o, const char* key, glm::dvec3 def) {
    if (o.push(key) == LUA_TNIL) {
        lua_pop(L, 1);
        return def;
    }
    double v[3];
    if (!read_numbers(L, v, 3)) o.fail(key, "array of 3 finite numbers {x, y, z}");
    return {v[0], v[1], v[2]};
}

glm::dvec3 vec3(lua_State* L, const lua::Options& o, const char* key) {
    o.require(key);
    return vec3(L, o, key, glm::dvec3(0.0));
}

glm::dquat quat(lua_State* L, const lua::Options& o, const char* key) {
    if (o.push(key) == LUA_TNIL) {
        lua_pop(L, 1);
        return {1, 0, 0, 0};
    }
    double v[4];
    if (!read_numbers(L, v, 4)) o.fail(key, "quaternion {w, x, y, z}");
    glm::dquat q(v[0], v[1], v[2], v[3]);
    if (!(glm::length(q) > 1e-12)) o.fail(key, "non-zero quaternion {w, x, y, z}");
    return glm::normalize(q);
}

void push_vec(lua_State* L, const glm::dvec3& v) {
    lua_createtable(L, 3, 0);
    for (int i = 0; i < 3; ++i) {
        lua_pushnumber(L, v[i]);
        lua_rawseti(L, -2, i + 1);
    }
}

void push_quat(lua_State* L, const glm::dquat& q) {
    lua_createtable(L, 4, 0);
    double v[4] = {q.w, q.x, q.y, q.z};
    for (int i = 0; i < 4; ++i) {
        lua_pushnumber(L, v[i]);
        lua_rawseti(L, -2, i + 1);
    }
}

void set_vec(lua_State* L, const char* key, const glm::dvec3& v) {
    push_vec(L, v);
    lua_setfield(L, -2, key);
}

void set_quat(lua_State* L, const char* key, const glm::dquat& q) {
    push_quat(L, q);
    lua_setfield(L, -2, key);
}

// A range {lo, hi} (radians) at the top of the stack, popped.
AngleRange read_range(lua_State* L, const std::string& what) {
    double v[2];
    if (!read_numbers(L, v, 2) || !(v[0] <= v[1]))
        throw lua::ArgError("ik.solve_arm: limits." + what + ": {lo, hi} with lo <= hi (radians) expected");
    return {v[0], v[1]};
}

EulerLimits read_euler(lua_State* L, const lua::Options& o, const char* key) {
    EulerLimits e;
    if (o.push(key) == LUA_TNIL) {
        lua_pop(L, 1);
        return e;
    }
    lua::Options lim(L, -1, "ik.solve_arm: limits." + std::string(key), {"z", "y", "x"});
    e.on = true;
    for (const char* axis : {"z", "y", "x"}) {
        if (lim.push(axis) == LUA_TNIL) {
            lua_pop(L, 1);
            continue;
        }
        AngleRange r = read_range(L, std::string(key) + "." + axis);
        (axis[0] == 'z' ? e.z : axis[0] == 'y' ? e.y : e.x) = r;
    }
    lua_pop(L, 1);
    return e;
}

int w_solve_arm(lua_State* L) {
    return lua::guard(L, [&] {
        lua::Options o(L, 1, "ik.solve_arm",
                       {"shoulder", "target", "upper", "lower", "swivel", "elbow", "pole", "ref_axis", "stretch",
                        "limits"});
        ArmProblem p;
        p.shoulder = vec3(L, o, "shoulder", glm::dvec3(0.0));
        p.target = vec3(L, o, "target");
        o.require("upper");
        o.require("lower");
        p.upper = o.number("upper", 1);
        p.lower = o.number("lower", 1);
        if (!(p.upper > 0)) o.fail("upper", "length > 0");
        if (!(p.lower > 0)) o.fail("lower", "length > 0");
        p.swivel = o.number("swivel", 0);
        if (o.has("elbow") && o.has("pole")) throw lua::ArgError("ik.solve_arm: give 'elbow' or 'pole', not both");
        if (o.has("elbow")) p.swivel_from = SwivelFrom::Elbow, p.swivel_point = vec3(L, o, "elbow");
        if (o.has("pole")) p.swivel_from = SwivelFrom::Pole, p.swivel_point = vec3(L, o, "pole");
        p.ref_axis = vec3(L, o, "ref_axis", p.ref_axis);
        if (!(glm::length(p.ref_axis) > 0)) o.fail("ref_axis", "non-zero vector");
        p.max_stretch = o.number("stretch", 1);
        if (!(p.max_stretch >= 1)) o.fail("stretch", "factor >= 1");
        ArmLimits limits;
        if (o.push("limits") != LUA_TNIL) {
            lua::Options lo(L, -1, "ik.solve_arm: limits", {"shoulder", "elbow"});
            limits.shoulder = read_euler(L, lo, "shoulder");
            if (lo.push("elbow") != LUA_TNIL) {
                AngleRange r = read_range(L, "elbow");
                limits.elbow_min = r.lo;
                limits.elbow_max = r.hi;
            } else {
                lua_pop(L, 1);
            }
            p.limits = &limits;
        }
        lua_pop(L, 1);
        ArmPose a = solve_arm(p);
        lua_createtable(L, 0, 10);
        set_vec(L, "elbow", a.elbow);
        set_vec(L, "wrist", a.wrist);
        lua::set_fields(L, {{"swivel", a.swivel}, {"flexion", a.flexion}, {"stretch", a.stretch},
                            {"reached", lua::boolean(a.reached)}, {"clamped", lua::boolean(a.swivel_clamped)},
                            {"feasible", lua::boolean(a.feasible)}});
        set_quat(L, "upper_rotation", glm::quat_cast(a.upper));
        set_quat(L, "forearm_rotation", glm::quat_cast(a.forearm));
        return 1;
    });
}

int w_solve_leg(lua_State* L) {
    return lua::guard(L, [&] {
        lua::Options o(L, 1, "ik.solve_leg",
                       {"hip", "knee", "ankle", "target", "pole", "toe", "align_foot", "floor_normal", "foot_up",
                        "parent_rotation", "hip_rotation", "knee_rotation", "ankle_rotation"});
        LegInput in;
        in.hip = vec3(L, o, "hip");
        in.knee = vec3(L, o, "knee");
        in.ankle = vec3(L, o, "ankle");
        in.target = vec3(L, o, "target");
        if (o.has("pole")) in.pole = vec3(L, o, "pole");
        if (o.has("toe")) in.toe = vec3(L, o, "toe");
        in.align_foot = o.boolean("align_foot", false);
        in.floor_normal = vec3(L, o, "floor_normal", in.floor_normal);
        in.foot_up_local = vec3(L, o, "foot_up", in.foot_up_local);
        in.parent = quat(L, o, "parent_rotation");
        in.hip_rot = quat(L, o, "hip_rotation");
        in.knee_rot = quat(L, o, "knee_rotation");
        in.ankle_rot = quat(L, o, "ankle_rotation");
        LegResult r = solve_leg(in);
        lua_createtable(L, 0, 9);
        set_vec(L, "knee", r.knee);
        set_vec(L, "ankle", r.ankle);
        lua::set_field_bool(L, "reached", r.reached);
        set_quat(L, "hip_local", r.hip_local);
        set_quat(L, "knee_local", r.knee_local);
        set_quat(L, "ankle_local", r.ankle_local);
        set_quat(L, "hip_rotation", r.hip_rot);
        set_quat(L, "knee_rotation", r.knee_rot);
        set_quat(L, "ankle_rotation", r.ankle_rot);
        return 1;
    });
}

// The keys for ik.hands / ik.popping: the plan's states, or the closed setup.
PlanKeys read_keys(lua_State* L, const lua::Options& o, const Motion& leader, const Motion& partner) {
    std::string setup = o.choice("setup", "hands", {"hands", "closed"});
    if (setup == "closed") return closed_keys(std::max(leader.duration(), partner.duration()));
    auto plan = o.object<DancePlan>("plan", true);
    return keys_from_plan(*plan, o.object<Song>("song").get());
}

int w_hands(lua_State* L) {
    return lua::guard(L, [&] {
        lua::Options o(L, 1, "ik.hands", {"leader", "partner", "plan", "song", "blend", "setup", "swivel"});
        auto leader = o.object<Motion>("leader", true), partner = o.object<Motion>("partner", true);
        if (leader == partner) throw lua::ArgError("ik.hands: leader and partner must be two different motions");
        HandsOptions opt;
        opt.blend = o.number("blend", opt.blend);
        if (!(opt.blend >= 0)) o.fail("blend", "seconds >= 0");
        if (o.push("swivel") == LUA_TNUMBER) {
            opt.swivel_from_elbow = false;
            opt.swivel = lua_tonumber(L, -1);
        } else if (lua_type(L, -1) != LUA_TNIL && o.string("swivel", "elbow") != "elbow") {
            o.fail("swivel", "\"elbow\" or an angle in radians");
        }
        lua_pop(L, 1);
        PlanKeys keys = read_keys(L, o, *leader, *partner);
        HandsReport r = join_hands(*leader, *partner, keys, opt);
        o.push("leader");  // the very objects passed in, changed in place
        o.push("partner");
        lua_createtable(L, 0, 19);
        lua::set_fields(L, {{"frames", r.frames}, {"solved_arms", r.solved_arms}, {"short_of_target", r.short_of_target},
                            {"worst_joined_gap", r.worst_joined_gap}, {"held_frames", r.held_frames},
                            {"held_wrist_median", r.held_wrist_median}, {"held_pairs", r.held_pairs},
                            {"palms_facing", r.palms_facing}, {"contact_within_2cm", r.contact_within_2cm},
                            {"elbow_frames", r.elbow_frames}, {"elbow_backwards", r.elbow_backwards},
                            {"elbow_off_hinge", r.elbow_off_hinge}, {"elbow_straight", r.elbow_straight},
                            {"near_head_frames", r.near_head_frames},
                            {"near_other_trunk_frames", r.near_other_trunk_frames},
                            {"near_own_trunk_frames", r.near_own_trunk_frames}, {"turn_held_pairs", r.turn_held_pairs},
                            {"turn_over_head", r.turn_over_head}});
        return 3;
    });
}

// ik.popping{motion = m, leader = m1, partner = m2, plan = plan, setup = ..., blend = ...}: the
// popping measure of `motion` at the switches of the plan's keys (all four hands).
int w_popping(lua_State* L) {
    return lua::guard(L, [&] {
        lua::Options o(L, 1, "ik.popping", {"motion", "leader", "partner", "plan", "song", "blend", "setup"});
        auto m = o.object<Motion>("motion", true);
        auto leader = o.object<Motion>("leader", true), partner = o.object<Motion>("partner", true);
        double blend = o.number("blend", 0.2);
        PlanKeys keys = read_keys(L, o, *leader, *partner);
        std::vector<double> switches;
        for (const DancerKeys* d : {&keys.leader, &keys.partner})
            for (const auto& spans : d->hand)
                for (double t : switch_times(spans)) switches.push_back(t);
        PopReport r = measure_popping(*m, switches, blend);
        lua::push_fields(L, {{"p99", r.p99}, {"worst_switch", r.worst_switch}, {"worst_time", r.worst_time},
                             {"switches", r.switches}});
        return 1;
    });
}

const luaL_Reg kFunctions[] = {{"solve_arm", w_solve_arm},
                               {"solve_leg", w_solve_leg},
                               {"hands", w_hands},
                               {"popping", w_popping},
                               {nullptr, nullptr}};

} // namespace

int open_module(lua_State* L) {
    return lua::guard(L, [&] {
        lua::new_module(L, kFunctions);
        return 1;
    });
}

} // namespace duet::ik
