# libFuzzer targets (DUET_FUZZ=ON with clang: `cmake --preset fuzz`). Each target is one entry
# file, fuzz_<name>.cpp defining LLVMFuzzerTestOneInput, linked with its plug-in's core library.
# tests/fuzz/run.sh builds and runs them; tests/unit/reliability replays their crash files
# through the same entry functions in the ordinary build.
include(${CMAKE_CURRENT_SOURCE_DIR}/instrument.cmake)

# The fuzz targets and the core library each one exercises (kept in step with
# tests/unit/reliability/CMakeLists.txt and run.sh).
set(DUET_FUZZ_TARGETS
  "midi:duet_midi_core"
  "rules:duet_danceplan_core"
  "moves:duet_danceplan_core"
  "danceplan:duet_danceplan_core"
  "bvh:duet_stepspace_core"
  "footplan:duet_stepspace_core")

set(DUET_FUZZ_BUILT "")
foreach(entry ${DUET_FUZZ_TARGETS})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 core)
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)
  # An entry file lands with its reader; a plug-in left out of DUET_PLUGINS has no core target.
  if(NOT EXISTS ${source} OR NOT TARGET ${core})
    message(STATUS "fuzz_${name}: skipped (needs ${source} and target ${core})")
    continue()
  endif()
  add_executable(fuzz_${name} ${source})
  target_link_libraries(fuzz_${name} PRIVATE ${core})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  list(APPEND DUET_FUZZ_BUILT fuzz_${name})
endforeach()

# `cmake --build build-fuzz --target fuzz` builds every fuzz target there is.
if(DUET_FUZZ_BUILT)
  add_custom_target(fuzz DEPENDS ${DUET_FUZZ_BUILT})
endif()
