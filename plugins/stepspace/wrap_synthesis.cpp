// Lua binding of synthesis and evaluation.
//
//   stepspace.synthesize(footplan, db [, {fps = 60, seed = 0, role = "leader"|"partner",
//                        candidates = 8, continuity = 0.3, variety = 0.05, timing_weight = 2,
//                        fit_weight = 0.25, max_stretch = 2.5, max_squeeze = 1, min_clearance = 4, repetition = 0.5,
//                        blend_time = 0.6}])
//       -> Motion, report     report: {role=, steps=, max_miss= (cm), max_drop= (cm), plants=,
//                                      ik_correction_mean_cm=, ik_correction_max_cm= (leg_plant.h),
//                                      clips = {path per step}, distance = mean query distance}
//   stepspace.evaluate{leader = Motion, partner = Motion, footplans = {fl, fp}, song = Song,
//                      synthesis = {leader_report, partner_report}}
//       -> {leader = {...}, partner = {...}, couple = {...}}   (evaluate.h; figures that could
//          not be measured are absent). footplans and song are optional (reference clips);
//          partner is optional (no couple figures then). Per dancer, timing_ms lists each
//          planned step's touch-down found minus planned (false: none found). With the
//          synthesis reports: plants, ik_correction_mean_cm, ik_correction_max_cm (how far leg
//          IK pulled each planted foot, leg_plant.h), per dancer and pooled for the couple.
#include "evaluate.h"
#include "synthesis.h"

#include "wrap_stepspace.h"

#include "duet/luax.h"

#include <climits>
#include <cmath>

namespace duet::stepspace {

namespace {

void push_dancer(lua_State* L, const DancerEvaluation& e) {
    lua_createtable(L, 0, 20);
    lua::set_fields(L, {{"steps", e.steps}, {"placement_mean_cm", lua::measured(e.placement_mean_cm)},
                        {"placement_max_cm", lua::measured(e.placement_max_cm)},
                        {"heading_error_mean_deg", lua::measured(e.heading_error_mean_deg)},
                        {"heading_error_max_deg", lua::measured(e.heading_error_max_deg)},
                        {"touchdowns_found", e.touchdowns_found}, {"touchdowns_within_frame", e.touchdowns_within_frame},
                        {"timing_mean_ms", lua::measured(e.timing_mean_ms)},
                        {"timing_max_ms", lua::measured(e.timing_max_ms)}, {"stances", e.stances},
                        {"slide_mean_cm", lua::measured(e.slide_mean_cm)},
                        {"slide_max_cm", lua::measured(e.slide_max_cm)},
                        {"contact_to_beat_mean_ms", lua::measured(e.contact_to_beat_mean_ms)},
                        {"contact_to_beat_median_ms", lua::measured(e.contact_to_beat_median_ms)},
                        {"root_drift_cm", e.root_drift_cm}, {"root_wander_cm", e.root_wander_cm},
                        {"heading_drift_deg", e.heading_drift_deg}, {"frame_ms", lua::measured(e.frame_time * 1000)},
                        {"plants", e.plants}, {"ik_correction_mean_cm", lua::measured(e.ik_correction_mean_cm)},
                        {"ik_correction_max_cm", lua::measured(e.ik_correction_max_cm)}});
    lua_createtable(L, int(e.timing_ms.size()), 0);
    for (size_t i = 0; i < e.timing_ms.size(); ++i) {
        if (std::isfinite(e.timing_ms[i])) lua_pushnumber(L, e.timing_ms[i]);
        else lua_pushboolean(L, 0);  // missed
        lua_rawseti(L, -2, lua_Integer(i + 1));
    }
    lua_setfield(L, -2, "timing_ms");
}

// The footplan value at the top of the stack, or nullptr for nil.
std::shared_ptr<DancerFootplan> footplan_at(lua_State* L, int idx, const lua::Options& o) {
    if (lua_isnil(L, idx)) return nullptr;
    auto fp = lua::test_object<DancerFootplan>(L, idx);
    if (!fp) o.fail("footplans", "{leader, partner} of duet.Footplan");
    return fp;
}



} // namespace

int w_synthesize(lua_State* L) {
    return lua::guard(L, [&] {
        const auto& fp = lua::check_object<DancerFootplan>(L, 1);
        const auto& db = lua::check_object<StepDatabase>(L, 2);
        SynthesisOptions so;
        if (!lua_isnoneornil(L, 3)) {
            lua::Options o(L, 3, "stepspace.synthesize", {"fps", "seed", "role", "candidates", "continuity", "variety", "timing_weight",
                                                          "fit_weight", "max_stretch", "min_clearance", "repetition", "blend_time", "max_squeeze"});
            so.fps = o.number("fps", so.fps);
            const long long seed = o.integer("seed", 0);
            if (seed < 0) o.fail("seed", "an integer, 0 or more");  // a Lua integer, before it becomes a uint64_t
            so.seed = uint64_t(seed);
            if (o.has("role")) so.role = o.choice("role", "leader", {"leader", "partner"});
            const long long k = o.integer("candidates", so.candidates);
            if (k < INT_MIN || k > INT_MAX) o.fail("candidates", "an integer from 1 to 1000");  // before it becomes an int
            so.candidates = int(k);
            so.continuity = o.number("continuity", so.continuity);
            so.variety = o.number("variety", so.variety);
            so.timing_weight = o.number("timing_weight", so.timing_weight);
            so.fit_weight = o.number("fit_weight", so.fit_weight);
            so.max_stretch = o.number("max_stretch", so.max_stretch);
            so.min_clearance = o.number("min_clearance", so.min_clearance);
            so.repetition = o.number("repetition", so.repetition);
            so.max_squeeze = o.number("max_squeeze", so.max_squeeze);
            so.blend_time = o.number("blend_time", so.blend_time);
        }
        so.validate();  // the ranges are the domain's (synthesis.h)
        SynthesisReport report;
        auto motion = std::make_shared<Motion>(synthesize(*fp, *db, so, &report));
        lua::push_object(L, std::move(motion));
        lua_createtable(L, 0, 6);
        lua::set_fields(L, {{"role", report.role}, {"steps", int(report.chosen.size())},
                            {"max_miss", report.plant.max_miss}, {"max_drop", report.plant.max_drop},
                            {"plants", report.plant.plants}, {"ik_correction_mean_cm", report.plant.correction_mean_cm},
                            {"ik_correction_max_cm", report.plant.correction_max_cm}});
        double sum = 0;
        lua_createtable(L, int(report.chosen.size()), 0);
        for (size_t i = 0; i < report.chosen.size(); ++i) {
            const Step& s = db->steps()[size_t(report.chosen[i].step)];
            lua_pushstring(L, (db->clips()[size_t(s.clip)].path + (s.mirrored ? " (mirrored)" : "")).c_str());
            lua_rawseti(L, -2, lua_Integer(i + 1));
            sum += report.chosen[i].distance;
        }
        lua_setfield(L, -2, "clips");
        lua::set_field(L, "distance", report.chosen.empty() ? 0.0 : sum / double(report.chosen.size()));
        return 2;
    });
}

int w_evaluate(lua_State* L) {
    return lua::guard(L, [&] {
        lua::Options o(L, 1, "stepspace.evaluate", {"leader", "partner", "footplans", "song", "synthesis"});
        auto leader = o.object<Motion>("leader", true);
        auto partner = o.object<Motion>("partner");
        std::shared_ptr<DancerFootplan> plans[2];
        const int t = o.push("footplans");
        if (t == LUA_TTABLE) {
            for (int i = 0; i < 2; ++i) {
                lua_rawgeti(L, -1, i + 1);
                plans[i] = footplan_at(L, -1, o);
                lua_pop(L, 1);
            }
        } else if (t != LUA_TNIL) {
            o.fail("footplans", "{leader, partner} of duet.Footplan");
        }
        lua_pop(L, 1);
        auto song = o.object<Song>("song");

        DancerEvaluation el = evaluate_dancer(*leader, plans[0].get(), song.get());
        DancerEvaluation ep = partner ? evaluate_dancer(*partner, plans[1].get(), song.get()) : DancerEvaluation{};
        // The synthesis reports ({leader, partner} of stepspace.synthesize): their IK corrections.
        const int ts = o.push("synthesis");
        if (ts == LUA_TTABLE) {
            DancerEvaluation* dancers[2] = {&el, &ep};
            for (int i = 0; i < 2; ++i) {
                if (lua_rawgeti(L, -1, i + 1) == LUA_TTABLE) {
                    lua_getfield(L, -1, "plants");
                    lua_getfield(L, -2, "ik_correction_mean_cm");
                    lua_getfield(L, -3, "ik_correction_max_cm");
                    if (!lua_isinteger(L, -3) || !lua_isnumber(L, -2) || !lua_isnumber(L, -1))
                        o.fail("synthesis", "{leader, partner} reports of stepspace.synthesize");
                    add_plant_report(*dancers[i], int(lua_tointeger(L, -3)), lua_tonumber(L, -2), lua_tonumber(L, -1));
                    lua_pop(L, 3);
                } else if (!lua_isnil(L, -1)) {
                    o.fail("synthesis", "{leader, partner} reports of stepspace.synthesize");
                }
                lua_pop(L, 1);
            }
        } else if (ts != LUA_TNIL) {
            o.fail("synthesis", "{leader, partner} reports of stepspace.synthesize");
        }
        lua_pop(L, 1);
        lua_createtable(L, 0, 3);
        push_dancer(L, el);
        lua_setfield(L, -2, "leader");
        if (partner) {
            push_dancer(L, ep);
            lua_setfield(L, -2, "partner");
            const CoupleEvaluation c = evaluate_couple(*leader, *partner);
            push_dancer(L, combine(el, ep));
            lua::set_fields(L, {{"frames", c.frames}, {"trunk_min_cm", lua::measured(c.trunk_min_cm)},
                                {"legs_min_cm", lua::measured(c.legs_min_cm)},
                                {"hip_median_cm", lua::measured(c.hip_median_cm)},
                                {"hip_p5_cm", lua::measured(c.hip_p5_cm)}, {"hip_min_cm", lua::measured(c.hip_min_cm)},
                                {"hip_max_cm", lua::measured(c.hip_max_cm)},
                                {"facing_fraction", lua::measured(c.facing_fraction)}});
            lua_setfield(L, -2, "couple");
        }
        return 1;
    });
}

} // namespace duet::stepspace
