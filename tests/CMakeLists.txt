# Tests: doctest unit tests (tests/unit/<area>), Lua scripts run by the real duet binary
# (tests/lua/*.lua), end-to-end runs (tests/e2e), benchmarks (tests/bench) and fuzz targets
# (tests/fuzz). Every test sees DUET_SOURCE_DIR and DUET_SHARED_DIR (../shared, may be absent).
find_package(doctest REQUIRED)
set(DUET_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared CACHE PATH "The shared data folder (mocap, songs, fixtures)")
set(DUET_TEST_ENV
  "DUET_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "DUET_SHARED_DIR=${DUET_SHARED_DIR}"
  "DUET_BINARY_DIR=${PROJECT_BINARY_DIR}"
  "DUET_EXE=$<TARGET_FILE:duet>"
  "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0"
  "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")

add_library(duet_doctest_main STATIC unit/doctest_main.cpp)
target_link_libraries(duet_doctest_main PUBLIC doctest::doctest libduet)
target_include_directories(duet_doctest_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/unit)

# duet_add_test(NAME SOURCES file... [LIBS target...] [LABELS label...] [NEEDS what...])
# Each NEEDS entry `what` is the doctest suite needs_<what> (cases that need data or a tool, see
# tests/unit/test_support.h): it runs as its own ctest test NAME.needs_<what>, reported skipped
# (exit 77) when what it needs is missing; the test NAME runs every other case.
function(duet_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS;NEEDS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE duet_doctest_main ${T_LIBS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  set(tests ${name})
  add_test(NAME ${name} COMMAND ${name} --test-suite-exclude=needs_* WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  foreach(need ${T_NEEDS})
    add_test(NAME ${name}.needs_${need} COMMAND ${name} --test-suite=needs_${need} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    list(APPEND tests ${name}.needs_${need})
  endforeach()
  set_tests_properties(${tests} PROPERTIES ENVIRONMENT "${DUET_TEST_ENV}" SKIP_RETURN_CODE 77)
  if(T_LABELS)
    set_tests_properties(${tests} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

# duet_add_lua_test(FILE): runs `duet FILE` from the source folder; a script that calls
# os.exit(77) is reported as skipped.
function(duet_add_lua_test file)
  get_filename_component(stem ${file} NAME_WE)
  add_test(NAME lua.${stem} COMMAND duet ${file} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(lua.${stem} PROPERTIES ENVIRONMENT "${DUET_TEST_ENV}" SKIP_RETURN_CODE 77)
endfunction()

file(GLOB DUET_LUA_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lua/*.lua)
foreach(t ${DUET_LUA_TESTS})
  duet_add_lua_test(${t})
endforeach()

# The main job's window again under Xvfb (tests/unit/viewer/run_headless.sh), so that its
# window part runs where plain lua.pipeline_view skips it for want of a display.
add_test(NAME lua.pipeline_view_window
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/viewer/run_headless.sh $<TARGET_FILE:duet> tests/lua/pipeline_view.lua
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(lua.pipeline_view_window PROPERTIES ENVIRONMENT "${DUET_TEST_ENV}" SKIP_RETURN_CODE 77)

add_subdirectory(plugins)
# DUET_TEST_AREAS picks a subset of tests/unit/<area> and tests/bench/<area> (default: all).
set(DUET_TEST_AREAS "" CACHE STRING "The tests/unit and tests/bench areas to build (empty: all)")

# duet_add_area_dirs(PARENT): adds every PARENT/<area> folder with a CMakeLists.txt whose area
# DUET_TEST_AREAS selects.
function(duet_add_area_dirs parent)
  file(GLOB dirs CONFIGURE_DEPENDS LIST_DIRECTORIES true ${parent}/*)
  foreach(dir ${dirs})
    get_filename_component(area ${dir} NAME)
    if(DUET_TEST_AREAS AND NOT area IN_LIST DUET_TEST_AREAS)
      continue()
    endif()
    if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endfunction()
duet_add_area_dirs(${CMAKE_CURRENT_SOURCE_DIR}/unit)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/CMakeLists.txt)
  add_subdirectory(e2e)
endif()
if(DUET_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(DUET_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
