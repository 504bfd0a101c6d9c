# Unit tests of the audio beat tracker (plugins/midi/audio).
add_library(duet_audio_test_support STATIC test_midi.cpp render.cpp)
target_include_directories(duet_audio_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

duet_add_test(audio_tests
  SOURCES test_fft.cpp test_decode.cpp test_tracker_synthetic.cpp test_tracker_rendered.cpp
  LIBS duet_audio_core duet_audio_test_support
  NEEDS fluidsynth fluidsynth_songs)
