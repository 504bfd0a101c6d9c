// plugin.cpp: the midi plug-in's entry point. require "midi" gives load and new.
#include "wrap_midi.h"

#include "duet/luax.h"
#include "duet/plugin.h"

namespace {

const luaL_Reg kFunctions[] = {
    {"load", duet::midi::midi_load},
    {"new", duet::midi::midi_new},
    {nullptr, nullptr},
};

int open_midi(lua_State* L) {
    return duet::lua::guard(L, [&] {
        duet::midi::define_song_class(L);
        duet::midi::define_writer_class(L);
        duet::lua::new_module(L, kFunctions);
        return 1;
    });
}

} // namespace

DUET_PLUGIN("duet.midi", "1.0.0", "Standard MIDI Files: tempo map, meters, beat grid, sections; and a writer",
            "midi", nullptr, nullptr, nullptr, open_midi);
