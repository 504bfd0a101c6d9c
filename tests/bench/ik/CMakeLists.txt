duet_add_benchmark(bench_ik SOURCES bench_arm.cpp LIBS duet_ik_core benchmark::benchmark_main)
