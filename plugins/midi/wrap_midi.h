// wrap_midi.h: the midi plug-in's Lua bindings, as wrap_midi.cpp registers them. Module
// functions are w_<name>; the class files (wrap_Song.cpp, wrap_MidiWriter.cpp) define their
// methods (w_<Class>_<method>) and a define_*_class.
#pragma once

#include "midi_writer.h"

#include "duet/lua_classes.h"

#include <lua.hpp>

#include <memory>

// The plug-in's own Lua class (duet/luax.h's class_name<T>); duet.Song is a vocabulary type.
namespace duet::lua {
template <> inline constexpr const char* class_name<midi::MidiWriter> = "duet.MidiWriter";
} // namespace duet::lua

namespace duet::midi {

int open_module(lua_State* L);            // require "midi"

void define_song_class(lua_State* L);     // duet.Song
void push_song(lua_State* L, std::shared_ptr<Song> song);
void define_writer_class(lua_State* L);   // duet.MidiWriter

int w_load(lua_State* L);  // midi.load(path [, options]): a MIDI file, or an audio file through the beat tracker
int w_new(lua_State* L);   // midi.new{ppq = 480, format = 1} or {smpte_fps = 25, ticks_per_frame = 40}

} // namespace duet::midi
