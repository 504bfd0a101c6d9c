# bench_audio: how much faster than real time the beat tracker runs, stage by stage.
# Reuses the audio unit tests' MIDI writer and FluidSynth renderer (tests/unit/midi/audio).
if(NOT TARGET duet_audio_test_support)
  add_library(duet_audio_test_support STATIC
    ${PROJECT_SOURCE_DIR}/tests/unit/midi/audio/test_midi.cpp ${PROJECT_SOURCE_DIR}/tests/unit/midi/audio/render.cpp)
  target_include_directories(duet_audio_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests/unit/midi/audio)
endif()
if(NOT TARGET duet_audio_core)
  add_subdirectory(${PROJECT_SOURCE_DIR}/plugins/midi/audio ${PROJECT_BINARY_DIR}/audio_core_bench)
endif()
if(COMMAND duet_add_benchmark)
  duet_add_benchmark(bench_audio SOURCES bench_audio.cpp LIBS duet_audio_core duet_audio_test_support)
else()
  find_package(benchmark REQUIRED)
  add_executable(bench_audio bench_audio.cpp)
  target_link_libraries(bench_audio PRIVATE duet_audio_core duet_audio_test_support benchmark::benchmark)
endif()
