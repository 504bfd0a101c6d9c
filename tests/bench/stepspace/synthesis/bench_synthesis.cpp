// Synthesis of both dancers for a 3-minute song at 60 fps, on the built-in steps and (with
// ../shared/mocap) on the CMU clips, leader clips for the leader and follower clips for the
// partner; the counter "x_realtime" is song seconds per second of synthesis on one core (issue
// 15: at least 500).
// Naturalness of that duet against the CMU salsa couples 01-08 (issue 15: at most 2 s), or,
// without ../shared/mocap, against the duet itself (the counter "cmu_reference" says which).
#include "duet/bvh.h"
#include "evaluate.h"
#include "duet/footplan_convert.h"
#include "test_plans.h"
#include "step_database.h"
#include "naturalness.h"
#include "synthesis.h"

#include "test_support.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>

using namespace duet;
using namespace duet::stepspace;

namespace {

// 3 minutes at 180 bpm: 540 beats of the appendix's moves, in turn.
FootplanResult three_minutes() {
    std::vector<test::MovePair> moves;
    while (moves.size() * 8 < 536) {
        const size_t k = moves.size() % 3;
        moves.push_back(k == 0 ? test::MovePair{"Mambo", test::mambo(), "Mambo_P", test::mambo_p()}
                        : k == 1 ? test::MovePair{"TurnRight", test::turn_right(), "Mambo_P", test::mambo_p()}
                                 : test::MovePair{"Pasito", test::pasito(), "Mambo_P", test::mambo_p()});
    }
    return make_footplans(test::make_plan(moves), test::steady(180, 540, 0.0), {});
}

void BM_SynthesizeCouple(benchmark::State& state) {
    const FootplanResult fr = three_minutes();
    const StepDatabase db = builtin_database();
    for (auto _ : state) {
        Motion l = synthesize(fr.footplan.leader, db);
        Motion p = synthesize(fr.footplan.partner, db);
        benchmark::DoNotOptimize(l.rotations.data());
        benchmark::DoNotOptimize(p.rotations.data());
    }
    state.counters["song_s"] = fr.footplan.leader.duration;
    state.counters["x_realtime"] =
        benchmark::Counter(fr.footplan.leader.duration * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SynthesizeCouple)->Unit(benchmark::kMillisecond);

// The CMU clips of ../shared/mocap (all of them, as the main job's --mocap takes them), or none.
std::vector<std::string> cmu_clips() {
    std::vector<std::string> paths;
    const std::string dir = test::shared_dir().empty() ? "" : test::shared_dir() + "/mocap";
    if (dir.empty() || !std::filesystem::is_directory(dir)) return paths;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.path().extension() == ".bvh") paths.push_back(e.path().string());
    std::sort(paths.begin(), paths.end());
    return paths;
}

void BM_SynthesizeCoupleCMU(benchmark::State& state) {
    const std::vector<std::string> paths = cmu_clips();
    if (paths.empty()) {
        state.SkipWithError("no ../shared/mocap: the CMU clips are not here");
        return;
    }
    const FootplanResult fr = three_minutes();
    const StepDatabase db = StepDatabase::from_files(paths);
    SynthesisOptions lo, po;
    lo.role = "leader", po.role = "partner";
    for (auto _ : state) {
        Motion l = synthesize(fr.footplan.leader, db, lo);
        Motion p = synthesize(fr.footplan.partner, db, po);
        benchmark::DoNotOptimize(l.rotations.data());
        benchmark::DoNotOptimize(p.rotations.data());
    }
    state.counters["song_s"] = fr.footplan.leader.duration;
    state.counters["x_realtime"] =
        benchmark::Counter(fr.footplan.leader.duration * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SynthesizeCoupleCMU)->Unit(benchmark::kMillisecond);

void BM_EvaluateCouple(benchmark::State& state) {
    const FootplanResult fr = three_minutes();
    const StepDatabase db = builtin_database();
    const Motion l = synthesize(fr.footplan.leader, db), p = synthesize(fr.footplan.partner, db);
    for (auto _ : state) {
        benchmark::DoNotOptimize(evaluate_dancer(l, &fr.footplan.leader, nullptr).slide_mean_cm);
        benchmark::DoNotOptimize(evaluate_dancer(p, &fr.footplan.partner, nullptr).slide_mean_cm);
        benchmark::DoNotOptimize(evaluate_couple(l, p).hip_median_cm);
    }
}
BENCHMARK(BM_EvaluateCouple)->Unit(benchmark::kMillisecond);

void BM_NaturalnessCouple(benchmark::State& state) {
    const FootplanResult fr = three_minutes();
    const StepDatabase db = builtin_database();
    const Motion l = synthesize(fr.footplan.leader, db), p = synthesize(fr.footplan.partner, db);
    std::vector<Motion> clips;
    const std::string dir = test::shared_dir() + "/mocap/";
    const bool cmu = !test::shared_dir().empty() && std::filesystem::exists(dir + "cmu_60_08_salsa_leader.bvh");
    for (int i = 1; cmu && i <= 8; ++i) {
        const std::string nn = "0" + std::to_string(i);
        clips.push_back(read_bvh(dir + "cmu_60_" + nn + "_salsa_leader.bvh"));
        clips.push_back(read_bvh(dir + "cmu_61_" + nn + "_salsa_follower.bvh"));
    }
    std::vector<Couple> reference;
    for (size_t i = 0; i + 1 < clips.size(); i += 2) reference.push_back({&clips[i], &clips[i + 1]});
    if (!cmu) reference.push_back({&l, &p});
    for (auto _ : state) benchmark::DoNotOptimize(measure_naturalness(std::vector<Couple>{{&l, &p}}, reference).couple.fid_k);
    state.counters["song_s"] = fr.footplan.leader.duration;
    state.counters["cmu_reference"] = cmu ? 1 : 0;
}
BENCHMARK(BM_NaturalnessCouple)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
