# The midi plug-in: where songs come from (docs/architecture.md). Two parts behind one module,
# require "midi":
#  - midi/: Standard MIDI Files in (a bounds-checked reader of our own) and out, and the song they
#    describe (tempo map, meters, beat grid, bars, sections) as a duet::Song;
#  - audio/: songs from audio files (WAV, FLAC, OGG, MP3) through our own beat tracker.
# Domain code in duet_midi_core and duet_audio_core (Lua-free); the plug-in module holds the
# entry (plugin.cpp) and the Lua bindings (wrap_midi.cpp holds the module table).
add_library(duet_midi_core STATIC midi/midi_reader.cpp midi/song_builder.cpp midi/midi_writer.cpp)
target_link_libraries(duet_midi_core PUBLIC libduet)
target_include_directories(duet_midi_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/midi)

add_subdirectory(audio)

duet_add_plugin(midi SOURCES plugin.cpp wrap_midi.cpp wrap_Song.cpp wrap_MidiWriter.cpp LIBS duet_midi_core duet_audio_core)
