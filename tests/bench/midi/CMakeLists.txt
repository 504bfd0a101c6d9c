# The midi plug-in's two parts (plugins/midi/midi, plugins/midi/audio), as tests/unit/midi.
add_subdirectory(midi)
add_subdirectory(audio)
