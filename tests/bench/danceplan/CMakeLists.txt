# bench_danceplan: generating (and saving) the plan for a 60-minute song (goal: <= 5 ms) and
# loading its 2 MB file (goal: <= 20 ms).
duet_add_benchmark(bench_danceplan SOURCES bench_danceplan.cpp LIBS duet_danceplan_core)
