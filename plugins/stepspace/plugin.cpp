// The stepspace plug-in: entry point and registration only.
#include <duet/plugin.h>

#include <lua.hpp>

namespace duet::stepspace {
int open_module(lua_State* L);  // wrap_Motion.cpp
int open_synthesis_api(lua_State* L);  // wrap_synthesis.cpp: adds its functions to the module table on top
}

static int open_stepspace(lua_State* L) {
    const int results = duet::stepspace::open_module(L);
    duet::stepspace::open_synthesis_api(L);
    return results;
}

DUET_PLUGIN("duet.stepspace", "0.1.0", "Motion files, footstep detection, the step database and step synthesis",
            "stepspace", nullptr, nullptr, nullptr, open_stepspace);
