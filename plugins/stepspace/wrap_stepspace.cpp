// The stepspace module: require "stepspace" gives its functions; the classes' methods are in
// their wrap_<Class>.cpp files.
#include "wrap_stepspace.h"

#include "duet/luax.h"

namespace duet::stepspace {

int open_module(lua_State* L) {
    return lua::guard(L, [&] {
        define_motion_class(L);
        define_database_class(L);
        define_footplan_class(L);
        static const luaL_Reg functions[] = {
            {"load_bvh", w_load_bvh},       {"procedural_clips", w_procedural_clips},
            {"database", w_database},       {"load_database", w_load_database},
            {"footplans", w_footplans},     {"load_footplan", w_load_footplan},
            {"synthesize", w_synthesize},   {"evaluate", w_evaluate},
            {"naturalness", w_naturalness}, {nullptr, nullptr},
        };
        lua::new_module(L, functions);
        return 1;
    });
}

} // namespace duet::stepspace
