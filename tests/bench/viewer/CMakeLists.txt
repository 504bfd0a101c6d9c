# bench_viewer: headless frames per second at 1280 x 720 on whatever OpenGL the machine has
# (Mesa's llvmpipe here). Run under xvfb-run -a when EGL surfaceless is not available.
duet_add_benchmark(bench_viewer SOURCES bench_viewer.cpp LIBS duet_viewer_core benchmark::benchmark_main)
# bench_chart: the chart of a 30-minute song, SVG and PNG pages (no OpenGL).
duet_add_benchmark(bench_chart SOURCES bench_chart.cpp LIBS duet_viewer_core duet_danceplan_core benchmark::benchmark_main)
