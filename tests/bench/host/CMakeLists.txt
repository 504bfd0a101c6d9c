duet_add_benchmark(bench_host SOURCES bench_startup.cpp)
target_compile_definitions(bench_host PRIVATE DUET_EXE="$<TARGET_FILE:duet>")
add_dependencies(bench_host duet)
