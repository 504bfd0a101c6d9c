// The viewer plug-in's entry. Until the viewer lands it only reports itself, so the registry
// is exercised end to end.
#include <duet/luax.h>
#include <duet/plugin.h>

namespace {

int open_viewer(lua_State* L) {
    lua_newtable(L);
    duet::lua::set_field(L, "id", "duet.viewer");
    return 1;
}

} // namespace

DUET_PLUGIN("duet.viewer", "0.1.0", "Watch the duet: window, PNG frames, footprint chart, video", "viewer", nullptr,
            nullptr, nullptr, open_viewer);
