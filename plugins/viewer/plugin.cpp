// The viewer plug-in: entry point and registration only.
#include <duet/plugin.h>

#include <lua.hpp>

namespace duet::viewer {
int open_module(lua_State* L);  // wrap_viewer.cpp
}

static int open_viewer(lua_State* L) { return duet::viewer::open_module(L); }

DUET_PLUGIN("duet.viewer", "0.2.0", "Watch the duet: window, PNG frames, video with its music, footprint chart", "viewer",
            nullptr, nullptr, nullptr, open_viewer);
