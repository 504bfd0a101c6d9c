# bench_viewer: headless frames per second at 1280 x 720 on whatever OpenGL the machine has
# (Mesa's llvmpipe here). Run under xvfb-run -a when EGL surfaceless is not available.
duet_add_benchmark(bench_viewer SOURCES bench_viewer.cpp LIBS duet_viewer_core benchmark::benchmark_main)
