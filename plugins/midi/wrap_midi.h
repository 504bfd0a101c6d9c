// wrap_midi.h: the midi plug-in's Lua bindings, as plugin.cpp registers them.
#pragma once

#include <lua.hpp>

#include <memory>

namespace duet {
struct Song;
}

namespace duet::midi {

void define_song_class(lua_State* L);      // duet.Song
void push_song(lua_State* L, std::shared_ptr<Song> song);
int midi_load(lua_State* L);               // midi.load(path [, options])

void define_writer_class(lua_State* L);    // duet.MidiWriter
int midi_new(lua_State* L);                // midi.new{ppq = 480, format = 1} or {smpte_fps = 25, ticks_per_frame = 40}

} // namespace duet::midi
