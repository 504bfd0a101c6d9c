// The stepspace plug-in: entry point and registration only.
#include <duet/plugin.h>

#include <lua.hpp>

namespace duet::stepspace {
int open_module(lua_State* L);  // wrap_Motion.cpp
}

static int open_stepspace(lua_State* L) { return duet::stepspace::open_module(L); }

DUET_PLUGIN("duet.stepspace", "0.1.0", "Motion files, footstep detection, the step database and step synthesis",
            "stepspace", nullptr, nullptr, nullptr, open_stepspace);
