// The .glb of a 3-minute duet at 60 fps (gltf_export.h): the goal is at most 1 s to write it
// (issue 19). encode: the bodies, the animation and tinygltf's binary writer, in memory;
// save: the same written atomically to a file (temp file, fsync, rename); body_mesh: one body.
#include "test_support.h"
#include "duet/body_mesh.h"
#include "duet/builtin_skeleton.h"
#include "viewer/gltf_duet.h"

#include <benchmark/benchmark.h>

#include <filesystem>

using namespace duet;
using namespace duet::viewer;

namespace {

struct Duet : MannequinDuet {
    Duet() : MannequinDuet(180) {}
};

void encode_3min(benchmark::State& state) {
    const Duet d;
    size_t bytes = 0;
    for (auto _ : state) bytes = encode_glb(d.dancers(), "duet.glb").size();
    state.counters["MB"] = double(bytes) / 1e6;
    state.counters["frames"] = d.leader.frames();
}

void save_3min(benchmark::State& state) {
    const Duet d;
    const std::string path = test::temp_dir("bench-gltf") + "/duet.glb";
    for (auto _ : state) benchmark::DoNotOptimize(save_glb(path, d.dancers()).bytes);
    state.counters["MB"] = double(std::filesystem::file_size(path)) / 1e6;
}

// One body from the built-in skeleton (duet/body_mesh.h): a part of each export, and of each
// viewer.render / viewer.show start.
void body_mesh(benchmark::State& state) {
    const Skeleton sk = builtin_skeleton();
    int vertices = 0;
    for (auto _ : state) vertices = make_body_mesh(sk).vertices();
    state.counters["vertices"] = vertices;
}

} // namespace

BENCHMARK(body_mesh)->Unit(benchmark::kMillisecond);
BENCHMARK(encode_3min)->Unit(benchmark::kMillisecond);
BENCHMARK(save_3min)->Unit(benchmark::kMillisecond);
