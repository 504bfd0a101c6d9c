// Lua binding of duet.Footplan (one dancer's footplan) and the conversion from a danceplan.
//
//   stepspace.footplans(plan, song [, {distance = 70, stance_ratio = 0.5, stance_width = 20,
//                       correct_drift = true, reach = 130}]) -> leader, partner, drifts, out_of_reach
//       plan: duet.DancePlan; song: duet.Song. drifts: { {dancer=, move=, first_beat=,
//       last_beat=, distance= (cm), degrees=, corrected=}, ... } for moves whose footprints
//       do not return to where the move began. out_of_reach: { {move=, first_beat=, last_beat=,
//       distance= (cm)}, ... } for beats under hand IK whose footprints put the dancers' centres
//       more than `reach` cm apart (held hands out of reach; duet/footplan_reach.h).
//   stepspace.load_footplan(path) -> Footplan            (the CSV file of footplan_csv.h)
//   fp:save(path)  fp:dancer()  fp:duration()  fp:size()
//   fp:steps() -> { {foot="left"|"right", beat= (1-based song beat, 0 if none), move=,
//                    start=, lift_off=, touch_down=, ["end"]= (seconds),
//                    f0={x=, z=, yaw=}, f1=..., sup=... (cm, radians),
//                    pivot= (a turn step, danced on the ball of the foot: duet/footplan.h)}, ... }
//   fp:start() -> {left={x=, z=, yaw=}, right=...}       (the feet at time 0)
#include "duet/footplan_convert.h"
#include "duet/footplan_reach.h"
#include "footplan_csv.h"

#include "duet/danceplan.h"
#include "wrap_stepspace.h"

#include "duet/luax.h"
#include "duet/song.h"

namespace duet::stepspace {

namespace {

const std::shared_ptr<DancerFootplan>& self(lua_State* L) { return lua::check_object<DancerFootplan>(L, 1); }

void push_placement(lua_State* L, const char* key, const FootPlacement& p) {
    lua_createtable(L, 0, 3);
    lua::set_field(L, "x", p.x), lua::set_field(L, "z", p.z), lua::set_field(L, "yaw", p.yaw);
    lua_setfield(L, -2, key);
}



int w_Footplan_save(lua_State* L) {
    return lua::guard(L, [&] { write_footplan_csv(lua::check_string(L, 2), *self(L)); return 0; });
}
int w_Footplan_dancer(lua_State* L) {
    return lua::guard(L, [&] { lua_pushstring(L, self(L)->dancer.c_str()); return 1; });
}
int w_Footplan_duration(lua_State* L) {
    return lua::guard(L, [&] { lua_pushnumber(L, self(L)->duration); return 1; });
}
int w_Footplan_size(lua_State* L) {
    return lua::guard(L, [&] { lua_pushinteger(L, lua_Integer(self(L)->steps.size())); return 1; });
}

int w_Footplan_start(lua_State* L) {
    return lua::guard(L, [&] {
        const DancerFootplan& fp = *self(L);
        lua_createtable(L, 0, 2);
        push_placement(L, "left", fp.left);
        push_placement(L, "right", fp.right);
        return 1;
    });
}

int w_Footplan_steps(lua_State* L) {
    return lua::guard(L, [&] {
        const DancerFootplan& fp = *self(L);
        const std::vector<bool> pivots = pivot_steps(fp);
        lua_createtable(L, int(fp.steps.size()), 0);
        for (size_t i = 0; i < fp.steps.size(); ++i) {
            const Footstep& s = fp.steps[i];
            lua_createtable(L, 0, 12);
            lua::set_fields(L, {{"foot", foot_name(s.foot)}, {"beat", s.beat + 1}, {"move", s.move}, {"start", s.start},
                                {"lift_off", s.lift_off}, {"touch_down", s.touch_down}, {"end", s.end}});
            lua::set_field_bool(L, "pivot", pivots[i]);
            push_placement(L, "f0", s.f0), push_placement(L, "f1", s.f1), push_placement(L, "sup", s.sup);
            lua_rawseti(L, -2, lua_Integer(i + 1));
        }
        return 1;
    });
}

} // namespace

int w_footplans(lua_State* L) {
    return lua::guard(L, [&] {
        const auto& plan = lua::check_object<DancePlan>(L, 1);
        const auto& song = lua::check_object<Song>(L, 2);
        FootplanOptions o;
        double reach = kHeldReach;
        if (!lua_isnoneornil(L, 3)) {
            lua::Options opt(L, 3, "stepspace.footplans", {"distance", "stance_ratio", "stance_width", "correct_drift", "reach"});
            o.distance = opt.number("distance", o.distance);
            o.stance_ratio = opt.number("stance_ratio", o.stance_ratio);
            o.stance_width = opt.number("stance_width", o.stance_width);
            o.correct_drift = opt.boolean("correct_drift", o.correct_drift);
            reach = opt.number("reach", reach);
        }  // the ranges are the domain's (make_footplans, held_out_of_reach)
        FootplanResult r = make_footplans(*plan, *song, o);
        const std::vector<ReachWarning> far = held_out_of_reach(*plan, r.footplan, reach);
        lua::push_object(L, std::make_shared<DancerFootplan>(std::move(r.footplan.leader)));
        lua::push_object(L, std::make_shared<DancerFootplan>(std::move(r.footplan.partner)));
        lua_createtable(L, int(r.drifts.size()), 0);
        for (size_t i = 0; i < r.drifts.size(); ++i) {
            const MoveDrift& d = r.drifts[i];
            lua::push_fields(L, {{"dancer", d.dancer}, {"move", d.move}, {"first_beat", d.first_song_beat + 1},
                                 {"last_beat", d.last_song_beat + 1}, {"distance", d.distance}, {"degrees", d.degrees},
                                 {"corrected", lua::boolean(d.corrected)}});
            lua_rawseti(L, -2, lua_Integer(i + 1));
        }
        lua_createtable(L, int(far.size()), 0);
        for (size_t i = 0; i < far.size(); ++i) {
            lua::push_fields(L, {{"move", far[i].move}, {"distance", far[i].distance}, {"first_beat", far[i].first_song_beat + 1},
                                 {"last_beat", far[i].last_song_beat + 1}});
            lua_rawseti(L, -2, lua_Integer(i + 1));
        }
        return 4;
    });
}

int w_load_footplan(lua_State* L) {
    return lua::guard(L, [&] {
        lua::push_object(L, std::make_shared<DancerFootplan>(read_footplan_csv(lua::check_string(L, 1))));
        return 1;
    });
}

void define_footplan_class(lua_State* L) {
    static const luaL_Reg methods[] = {{"save", w_Footplan_save},   {"dancer", w_Footplan_dancer}, {"duration", w_Footplan_duration},
                                       {"size", w_Footplan_size},   {"start", w_Footplan_start},   {"steps", w_Footplan_steps},
                                       {nullptr, nullptr}};
    lua::define_class<DancerFootplan>(L, methods);
}

} // namespace duet::stepspace
