# StepSpace synthesis speed: both dancers of a 3-minute song at 60 fps (goal: 500x real time, issue 15).
duet_add_benchmark(bench_synthesis SOURCES bench_synthesis.cpp LIBS duet_stepspace_core)
target_include_directories(bench_synthesis PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
