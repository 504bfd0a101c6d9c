# bench_midi: load, tempo map and beat grid of a 3 MB, million-event file (goal: 50 ms or less).
duet_add_benchmark(bench_midi SOURCES bench_midi.cpp LIBS duet_midi_core)
