// Lua binding of the naturalness figures (naturalness.h).
//
//   stepspace.naturalness{leader = Motion, partner = Motion,
//                         reference = {{leader = Motion, partner = Motion}, ...}}
//   stepspace.naturalness{couples = {{leader =, partner =}, ...}, reference = {...}}
//       -> {couple = {...}, leader = {...}, partner = {...}, reference_windows = n}
//   Figures (snake_case, units in the names; absent when they could not be measured):
//   fid_k, fid_g, fid_i (couple only), landing_vertical_cm_s, landing_horizontal_cm_s, touchdowns,
//   hips_range_per_step_cm, foot_pitch_amp_deg, trunk_tilt_forward_deg, trunk_tilt_side_deg,
//   elbow_locked_fraction, wrist_speed_cm_s, copied_snippet_fraction, snippet_distance_median_cm,
//   mirror_rms_cm (couple), hips_accel_p99_cm_s2, accel_spike_fraction, hip_distance_std_cm (couple),
//   windows, frames. `couples` measures a set of real couples pooled (a real-vs-real baseline).
#include "naturalness.h"

#include "wrap_stepspace.h"

#include "duet/luax.h"

#include <cmath>
#include <memory>
#include <vector>

namespace duet::stepspace {

namespace {

void push_figures(lua_State* L, const NaturalnessFigures& f) {
    lua_createtable(L, 0, 24);
    lua::set_fields(L, {{"fid_k", lua::measured(f.fid_k)}, {"fid_g", lua::measured(f.fid_g)},
                        {"fid_i", lua::measured(f.fid_i)},
                        {"landing_vertical_cm_s", lua::measured(f.landing_vertical_cm_s)},
                        {"landing_horizontal_cm_s", lua::measured(f.landing_horizontal_cm_s)},
                        {"touchdowns", f.touchdowns},
                        {"hips_range_per_step_cm", lua::measured(f.hips_range_per_step_cm)},
                        {"foot_pitch_amp_deg", lua::measured(f.foot_pitch_amp_deg)},
                        {"trunk_tilt_forward_deg", lua::measured(f.trunk_tilt_forward_deg)},
                        {"trunk_tilt_side_deg", lua::measured(f.trunk_tilt_side_deg)},
                        {"elbow_locked_fraction", lua::measured(f.elbow_locked_fraction)},
                        {"wrist_speed_cm_s", lua::measured(f.wrist_speed_cm_s)},
                        {"copied_snippet_fraction", lua::measured(f.copied_snippet_fraction)},
                        {"snippet_distance_median_cm", lua::measured(f.snippet_distance_median_cm)},
                        {"mirror_rms_cm", lua::measured(f.mirror_rms_cm)},
                        {"hips_accel_p99_cm_s2", lua::measured(f.hips_accel_p99_cm_s2)},
                        {"accel_spike_fraction", lua::measured(f.accel_spike_fraction)},
                        {"hip_distance_std_cm", lua::measured(f.hip_distance_std_cm)}, {"windows", f.windows},
                        {"frames", f.frames}});
}

constexpr const char* kCoupleList = "a list of {leader = duet.Motion, partner = duet.Motion}";

// The Motion in field `key` of the table on top of the stack (kept alive in `keep`); an error
// names `option` and what it expected.
const Motion* motion_field(lua_State* L, const lua::Options& o, const char* option, const char* key, const char* expected,
                           std::vector<std::shared_ptr<Motion>>& keep) {
    lua_getfield(L, -1, key);
    auto m = lua::test_object<Motion>(L, -1);
    lua_pop(L, 1);
    if (!m) o.fail(option, expected);
    keep.push_back(m);
    return m.get();
}

// The list of couples in option `key`.
std::vector<Couple> couples_option(lua_State* L, const lua::Options& o, const char* key, std::vector<std::shared_ptr<Motion>>& keep) {
    std::vector<Couple> set;
    if (o.push(key) != LUA_TTABLE) o.fail(key, kCoupleList);
    const lua_Integer n = luaL_len(L, -1);
    for (lua_Integer i = 1; i <= n; ++i) {
        if (lua_rawgeti(L, -1, i) != LUA_TTABLE) o.fail(key, kCoupleList);
        Couple c;
        c.leader = motion_field(L, o, key, "leader", kCoupleList, keep);
        c.partner = motion_field(L, o, key, "partner", kCoupleList, keep);
        set.push_back(c);
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    if (set.empty()) o.fail(key, "at least one couple");
    return set;
}


} // namespace

int w_naturalness(lua_State* L) {
    return lua::guard(L, [&] {
        lua::Options o(L, 1, "stepspace.naturalness", {"leader", "partner", "couples", "reference"});
        std::vector<std::shared_ptr<Motion>> keep;
        std::vector<Couple> sample;
        if (o.has("couples")) {
            if (o.has("leader") || o.has("partner")) o.fail("couples", "either couples or leader and partner, not both");
            sample = couples_option(L, o, "couples", keep);
        } else {
            o.require("leader");
            o.require("partner");
            lua_pushvalue(L, 1);
            Couple c;
            c.leader = motion_field(L, o, "leader", "leader", "duet.Motion", keep);
            c.partner = motion_field(L, o, "partner", "partner", "duet.Motion", keep);
            lua_pop(L, 1);
            sample.push_back(c);
        }
        o.require("reference");
        const std::vector<Couple> reference = couples_option(L, o, "reference", keep);

        const NaturalnessResult r = measure_naturalness(sample, reference);
        lua_createtable(L, 0, 4);
        push_figures(L, r.couple);
        lua_setfield(L, -2, "couple");
        push_figures(L, r.leader);
        lua_setfield(L, -2, "leader");
        push_figures(L, r.partner);
        lua_setfield(L, -2, "partner");
        lua::set_field(L, "reference_windows", r.reference_windows);
        return 1;
    });
}

} // namespace duet::stepspace
