# Benchmarks (Google Benchmark): not tests; run them by hand, e.g.
#   ./build/tests/bench/bench_host --benchmark_min_time=2
# Each tests/bench/<area>/ folder with a CMakeLists.txt adds its own executables.
find_package(benchmark REQUIRED)
function(duet_add_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE benchmark::benchmark libduet ${B_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/bench)
endfunction()
duet_add_area_dirs(${CMAKE_CURRENT_SOURCE_DIR})
