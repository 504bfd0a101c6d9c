# Unit tests of the audio beat tracker (plugins/midi/audio). The midi plug-in normally defines
# duet_audio_core; when it does not (yet), build the folder here so the tracker stays tested.
if(NOT TARGET duet_audio_core)
  add_subdirectory(${PROJECT_SOURCE_DIR}/plugins/midi/audio ${PROJECT_BINARY_DIR}/audio_core)
endif()

add_library(duet_audio_test_support STATIC test_midi.cpp render.cpp)
target_include_directories(duet_audio_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

duet_add_test(audio_tests
  SOURCES test_fft.cpp test_decode.cpp test_tracker_synthetic.cpp test_tracker_rendered.cpp
  LIBS duet_audio_core duet_audio_test_support)
