// The midi module: require "midi" gives load and new; the classes' methods are in their
// wrap_<Class>.cpp files.
#include "wrap_midi.h"

#include "duet/luax.h"

namespace duet::midi {

int open_module(lua_State* L) {
    return lua::guard(L, [&] {
        define_song_class(L);
        define_writer_class(L);
        static const luaL_Reg functions[] = {{"load", w_load}, {"new", w_new}, {nullptr, nullptr}};
        lua::new_module(L, functions);
        return 1;
    });
}

} // namespace duet::midi
