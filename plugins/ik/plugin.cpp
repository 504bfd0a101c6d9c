// The ik plug-in: entry point and registration only.
#include <duet/plugin.h>

#include <lua.hpp>

namespace duet::ik {
int open_module(lua_State* L);  // wrap_ik.cpp
}

static int open_ik(lua_State* L) { return duet::ik::open_module(L); }

DUET_PLUGIN("duet.ik", "0.1.0", "Analytic arm and leg IK; partners' hands joined from the danceplan, blended", "ik",
            nullptr, nullptr, nullptr, open_ik);
