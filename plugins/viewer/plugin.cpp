// The viewer plug-in: entry point and registration only.
#include <duet/plugin.h>

#include "plugin_log.h"

#include <lua.hpp>

namespace duet::viewer {

int open_module(lua_State* L);  // wrap_viewer.cpp

namespace {
PluginLog g_log("viewer");
}

const PluginLog& plugin_log() { return g_log; }

} // namespace duet::viewer

namespace {

int init(const duet_host* host, char*, size_t) {
    duet::viewer::g_log.attach(host);
    return 0;
}

void deinit() { duet::viewer::g_log.detach(); }

int open_viewer(lua_State* L) { return duet::viewer::open_module(L); }

} // namespace

DUET_PLUGIN("duet.viewer", "0.2.0", "Watch the duet: window, PNG frames, video with its music, footprint chart", "viewer",
            nullptr, init, deinit, open_viewer);
