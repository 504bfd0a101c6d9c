// Start-up of the duet executable: `duet -e ''`, and with all five plug-ins loaded
// (`duet.plugins()`). Goal: under 20 ms median on the 2-core CI machine.
// Run: ./build/tests/bench/bench_host --benchmark_repetitions=20 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <spawn.h>
#include <sys/wait.h>

#include <vector>

extern char** environ;

namespace {

void run(const std::vector<const char*>& args) {
    pid_t pid;
    std::vector<char*> argv;
    for (const char* a : args) argv.push_back(const_cast<char*>(a));
    argv.push_back(nullptr);
    if (posix_spawn(&pid, DUET_EXE, nullptr, nullptr, argv.data(), environ) != 0) std::abort();
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) std::abort();
}

void BM_StartEmpty(benchmark::State& state) {
    for (auto _ : state) run({DUET_EXE, "-e", ""});
}
BENCHMARK(BM_StartEmpty)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_StartAllPlugins(benchmark::State& state) {
    for (auto _ : state)
        run({DUET_EXE, "-e", "for _, p in ipairs(duet.plugins()) do assert(p.status == 'loaded', p.error) end"});
}
BENCHMARK(BM_StartAllPlugins)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
