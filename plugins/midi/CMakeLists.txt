# The midi plug-in: Standard MIDI Files in (a bounds-checked reader of our own) and out, and the
# song they describe (tempo map, meters, beat grid, bars, sections) as a duet::Song.
add_library(duet_midi_core STATIC midi_reader.cpp song_builder.cpp midi_writer.cpp)
target_link_libraries(duet_midi_core PUBLIC libduet)
target_include_directories(duet_midi_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# Songs from audio (a beat tracker written beside this in audio/), when it is there.
option(DUET_MIDI_AUDIO "midi.load reads audio files through the beat tracker in plugins/midi/audio" ON)
if(DUET_MIDI_AUDIO AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/audio/CMakeLists.txt)
  add_subdirectory(audio)
endif()

duet_add_plugin(midi SOURCES plugin.cpp wrap_Song.cpp wrap_MidiWriter.cpp LIBS duet_midi_core)
if(TARGET duet_audio_core)
  target_link_libraries(duet_plugin_midi PRIVATE duet_audio_core)
  target_compile_definitions(duet_plugin_midi PRIVATE DUET_HAVE_AUDIO)
endif()
