// Lua binding of duet.StepDatabase.
//
//   stepspace.database{ "a.bvh", "b.bvh", ... } -> StepDatabase   (from BVH clips)
//   stepspace.database()                        -> the built-in example steps
//   stepspace.load_database(path)               -> from a cache file written by :save
//   db:size()  db:clips() -> paths  db:save(path)
//   db:query{foot="left", f0x=, f0z=, f0yaw=, f1x=, f1z=, f1yaw=, stance_before=, swing=,
//            stance_after=, root_yaw=, k=1} -> { {step=, distance=, clip=, mirrored=,
//            lift_off=, touch_down= (seconds in the clip)}, ... }  nearest first
//   Lengths in cm, angles in radians, times in seconds; missing parameters count as 0.
#include "step_database.h"

#include "wrap_stepspace.h"

#include "duet/luax.h"

namespace duet::stepspace {

namespace {

const std::shared_ptr<StepDatabase>& self(lua_State* L) { return lua::check_object<StepDatabase>(L, 1); }



int w_StepDatabase_size(lua_State* L) {
    return lua::guard(L, [&] { lua_pushinteger(L, self(L)->size()); return 1; });
}

int w_StepDatabase_clips(lua_State* L) {
    return lua::guard(L, [&] {
        const auto& c = self(L)->clips();
        lua_createtable(L, int(c.size()), 0);
        for (size_t i = 0; i < c.size(); ++i) {
            lua_pushstring(L, c[i].path.c_str());
            lua_rawseti(L, -2, lua_Integer(i + 1));
        }
        return 1;
    });
}

int w_StepDatabase_save(lua_State* L) {
    return lua::guard(L, [&] { self(L)->save(lua::check_string(L, 2)); return 0; });
}

int w_StepDatabase_query(lua_State* L) {
    return lua::guard(L, [&] {
        const StepDatabase& db = *self(L);
        lua::Options o(L, 2, "StepDatabase:query", {"foot", "k", "f0x", "f0z", "f0yaw", "f1x", "f1z", "f1yaw",
                                                   "stance_before", "swing", "stance_after", "root_yaw"});
        const Foot foot = o.choice("foot", "left", {"left", "right"}) == "left" ? Foot::Left : Foot::Right;
        const long long k = o.integer("k", 1);
        if (k < 1) o.fail("k", "a positive integer");
        StepParams p;
        p.f0x = o.number("f0x", 0), p.f0z = o.number("f0z", 0), p.f0yaw = o.number("f0yaw", 0);
        p.f1x = o.number("f1x", 0), p.f1z = o.number("f1z", 0), p.f1yaw = o.number("f1yaw", 0);
        p.stance_before = o.number("stance_before", 0), p.swing = o.number("swing", 0), p.stance_after = o.number("stance_after", 0);
        p.root_yaw = o.number("root_yaw", 0);
        std::vector<StepMatch> found = db.query(p, foot, int(std::min<long long>(k, 1 << 30)));
        lua_createtable(L, int(found.size()), 0);
        for (size_t i = 0; i < found.size(); ++i) {
            const Step& s = db.steps()[size_t(found[i].step)];
            const double dt = db.clips()[size_t(s.clip)].frame_time;
            lua_createtable(L, 0, 8);
            lua::set_fields(L, {{"step", found[i].step + 1}, {"distance", found[i].distance},
                                {"clip", db.clips()[size_t(s.clip)].path}, {"foot", foot_name(s.foot)},
                                {"mirrored", lua::boolean(s.mirrored)}, {"lift_off", s.lift_off * dt},
                                {"touch_down", s.touch_down * dt}, {"f1x", s.params.f1x}, {"f1z", s.params.f1z},
                                {"f1yaw", s.params.f1yaw}});
            lua_rawseti(L, -2, lua_Integer(i + 1));
        }
        return 1;
    });
}

} // namespace

int w_database(lua_State* L) {
    return lua::guard(L, [&] {
        if (lua_isnoneornil(L, 1)) {
            lua::push_object(L, std::make_shared<StepDatabase>(builtin_database()));
            return 1;
        }
        lua::check_table(L, 1);
        std::vector<std::string> paths;
        const lua_Integer n = luaL_len(L, 1);
        for (lua_Integer i = 1; i <= n; ++i) {
            if (lua_rawgeti(L, 1, i) != LUA_TSTRING) {
                std::string got = luaL_typename(L, -1);
                lua_pop(L, 1);
                throw lua::ArgError("stepspace.database: entry " + std::to_string(i) + ": a BVH path (string) expected, got " + got);
            }
            paths.push_back(lua_tostring(L, -1));
            lua_pop(L, 1);
        }
        if (paths.empty()) throw lua::ArgError("stepspace.database: an empty list (expected BVH paths, or no argument for the built-in set)");
        lua::push_object(L, std::make_shared<StepDatabase>(StepDatabase::from_files(paths)));
        return 1;
    });
}

int w_load_database(lua_State* L) {
    return lua::guard(L, [&] {
        lua::push_object(L, std::make_shared<StepDatabase>(StepDatabase::load(lua::check_string(L, 1))));
        return 1;
    });
}

void define_database_class(lua_State* L) {
    static const luaL_Reg methods[] = {{"size", w_StepDatabase_size}, {"clips", w_StepDatabase_clips}, {"save", w_StepDatabase_save},
                                       {"query", w_StepDatabase_query}, {nullptr, nullptr}};
    lua::define_class<StepDatabase>(L, methods);
}

} // namespace duet::stepspace
