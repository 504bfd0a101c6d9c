// Headless rendering speed: one 1280 x 720 frame drawn and read back (what viewer.render does
// per frame before ffmpeg), with and without multisampling; and the PNG encoding of a frame.
#include "context.h"
#include "mannequin.h"
#include "renderer.h"
#include "scene.h"

#include <benchmark/benchmark.h>

#include <memory>

using namespace duet;
using namespace duet::viewer;

namespace {

Couple couple() {
    Couple c;
    c.leader = std::make_shared<Motion>(mannequin_motion(0, 0, 0, 10, 60, 1));
    c.partner = std::make_shared<Motion>(mannequin_motion(duet::kPartnerDistance, 0, 3.14159265, 10, 60, 1));
    c.finish();
    return c;
}

void frame(benchmark::State& state) {
    const int w = 1280, h = 720, samples = int(state.range(0));
    std::unique_ptr<GlContext> ctx;
    try {
        ctx = make_headless_context();
    } catch (const std::exception& e) {
        state.SkipWithError(e.what());
        return;
    }
    Renderer r;
    Offscreen target(w, h, samples);
    Couple c = couple();
    Image img;
    double t = 0;
    for (auto _ : state) {
        Scene s = build_scene(c, t);
        Camera cam = Camera::of(CameraPreset::Follow);
        cam.target = s.focus;
        target.bind();
        r.draw(s, cam, w, h, true);
        target.read(img);
        benchmark::DoNotOptimize(img.rgba.data());
        t += 1.0 / 30;
    }
    state.counters["frames/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
    state.SetLabel(ctx->describe());
}

void png(benchmark::State& state) {
    auto ctx = make_headless_context();
    Renderer r;
    Offscreen target(1280, 720, 0);
    Couple c = couple();
    Scene s = build_scene(c, 0.5);
    target.bind();
    r.draw(s, Camera::of(CameraPreset::Front), 1280, 720, true);
    Image img;
    target.read(img);
    for (auto _ : state) benchmark::DoNotOptimize(encode_png(img, 1));
    state.counters["frames/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

} // namespace

BENCHMARK(frame)->Arg(0)->Arg(4)->ArgName("samples")->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3);
BENCHMARK(png)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2);
