// bench_danceplan: the plan for a 60-minute song (180 bpm, 10800 beats) from the project's
// salsa rules and moves. Goals: generation in 5 ms or less; loading a 2 MB plan file in 20 ms or
// less (BM_load_2MB_plan; BM_parse_2MB_plan_tinyxml2 is the tinyxml2 reader alone, what every
// load cost before plan_scan.h). Run from the source folder:
//   build/tests/bench/bench_danceplan
#include <benchmark/benchmark.h>

#include "duet/files.h"
#include "generate.h"
#include "plan_xml.h"
#include "steady_song.h"

namespace {

using namespace duet;
using namespace duet::danceplan;

struct Salsa {
    Rules rules = load_rules(read_file("media/salsa/rules.xml"), "media/salsa/rules.xml");
    MoveSet moves = load_moves(read_file("media/salsa/moves.xml"), "media/salsa/moves.xml");
    Song song = steady_song(180, 180 * 60);
};

const Salsa& salsa() {
    static const Salsa s;
    return s;
}

GenerateOptions options(uint64_t seed) {
    GenerateOptions o;
    o.seed = seed;
    o.combination_chance = 0.4;
    o.parts = {{"Intro", 0.1}, {"Verse", 0.3}, {"Montuno", 0.85}};
    return o;
}

void BM_generate_60min(benchmark::State& state) {
    const Salsa& s = salsa();
    uint64_t seed = 0;
    for (auto _ : state) {
        DancePlan p = generate(s.song, s.rules, s.moves, options(seed++));
        benchmark::DoNotOptimize(p.beats.data());
    }
    state.counters["beats"] = double(s.song.beats.size());
}
BENCHMARK(BM_generate_60min)->Unit(benchmark::kMillisecond);

void BM_generate_and_save_60min(benchmark::State& state) {
    const Salsa& s = salsa();
    uint64_t seed = 0;
    size_t bytes = 0;
    for (auto _ : state) {
        std::string xml = save_plan(generate(s.song, s.rules, s.moves, options(seed++)));
        bytes = xml.size();
        benchmark::DoNotOptimize(xml.data());
    }
    state.counters["file_bytes"] = double(bytes);
}
BENCHMARK(BM_generate_and_save_60min)->Unit(benchmark::kMillisecond);

void BM_load_60min_plan(benchmark::State& state) {
    const Salsa& s = salsa();
    std::string xml = save_plan(generate(s.song, s.rules, s.moves, options(1)));
    for (auto _ : state) {
        DancePlan p = load_plan(xml, "plan.xml");
        benchmark::DoNotOptimize(p.beats.data());
    }
}
BENCHMARK(BM_load_60min_plan)->Unit(benchmark::kMillisecond);

// The saved plan of a steady 60-minute song at 180 bpm: a 2.1 MB file.
const std::string& plan_2mb() {
    static const std::string xml = [] {
        const Salsa& s = salsa();
        Song song = steady_song(180, 180 * 60);
        song.path = "media/songs/steady.mid";
        return save_plan(generate(song, s.rules, s.moves, options(1)));
    }();
    return xml;
}

void BM_load_2MB_plan(benchmark::State& state) {
    const std::string& xml = plan_2mb();
    for (auto _ : state) {
        DancePlan p = load_plan(xml, "plan.xml");
        benchmark::DoNotOptimize(p.beats.data());
    }
    state.counters["file_bytes"] = double(xml.size());
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(xml.size()));
}
BENCHMARK(BM_load_2MB_plan)->Unit(benchmark::kMillisecond);

void BM_parse_2MB_plan_tinyxml2(benchmark::State& state) {
    const std::string& xml = plan_2mb();
    for (auto _ : state) {
        DancePlan p = parse_plan(xml, "plan.xml");
        benchmark::DoNotOptimize(p.beats.data());
    }
    state.counters["file_bytes"] = double(xml.size());
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(xml.size()));
}
BENCHMARK(BM_parse_2MB_plan_tinyxml2)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
