// bench_stepspace: parsing every BVH file in ../shared/mocap (MB/s) and building the step
// database from them (contacts, steps, mirrors). Goal: at least 50 MB/s of BVH parsed.
//   ./build/tests/bench/bench_stepspace
#include <benchmark/benchmark.h>

#include "test_support.h"

#include "duet/bvh.h"
#include "step_database.h"

#include "duet/files.h"

#include <algorithm>
#include <filesystem>

using namespace duet;
using namespace duet::stepspace;

namespace {

std::vector<std::string> mocap_files() {
    std::vector<std::string> files;
    const std::string shared = test::shared_dir();
    if (shared.empty() || !std::filesystem::exists(shared + "/mocap")) return files;
    for (const auto& e : std::filesystem::directory_iterator(shared + "/mocap"))
        if (e.path().extension() == ".bvh") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

// Parsing only, the text already in memory.
void BM_ParseAllMocap(benchmark::State& state) {
    std::vector<std::string> texts;
    for (const auto& f : mocap_files()) texts.push_back(read_file(f));
    if (texts.empty()) {
        state.SkipWithError("../shared/mocap is absent");
        return;
    }
    size_t bytes = 0;
    for (const auto& t : texts) bytes += t.size();
    for (auto _ : state)
        for (const auto& t : texts) benchmark::DoNotOptimize(parse_bvh(t, "bench.bvh"));
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(bytes));
}
BENCHMARK(BM_ParseAllMocap)->Unit(benchmark::kMillisecond);

// Reading the files, parsing, detecting contacts, extracting and mirroring steps.
void BM_BuildDatabaseAllMocap(benchmark::State& state) {
    const auto files = mocap_files();
    if (files.empty()) {
        state.SkipWithError("../shared/mocap is absent");
        return;
    }
    size_t bytes = 0;
    for (const auto& f : files) bytes += std::filesystem::file_size(f);
    int steps = 0;
    for (auto _ : state) {
        StepDatabase db = StepDatabase::from_files(files);
        steps = db.size();
        benchmark::DoNotOptimize(db);
    }
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(bytes));
    state.counters["steps"] = steps;
    state.counters["MB"] = double(bytes) / 1e6;
}
BENCHMARK(BM_BuildDatabaseAllMocap)->Unit(benchmark::kMillisecond);

void BM_QueryBuiltin(benchmark::State& state) {
    StepDatabase db = builtin_database();
    StepParams p;
    p.f0z = -20, p.f1x = 20, p.f1z = -20, p.swing = 0.17;
    for (auto _ : state) benchmark::DoNotOptimize(db.query(p, Foot::Left, 5));
    state.counters["steps"] = db.size();
}
BENCHMARK(BM_QueryBuiltin);

} // namespace

BENCHMARK_MAIN();
