// Headless rendering speed: one 1280 x 720 frame drawn and read back, with and without
// multisampling, one frame at a time and overlapped through pixel buffers as viewer.render
// reads them (frame); the PNG encoding of a frame; a frame's conversion to yuv420p; and
// viewer.render itself making 10 s of video (drawing, read-back and ffmpeg all at once:
// video_10s, with the CPU a frame costs).
#include "context.h"
#include "mannequin.h"
#include "render.h"
#include "renderer.h"
#include "test_support.h"
#include "scene.h"
#include "yuv.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>

#include <sys/resource.h>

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

// One frame drawn and read back; range(0): multisamples, range(1): 1 to read back overlapped
// through pixel buffers, as viewer.render does (frame i is collected while frame i + 1 is drawn).
void frame(benchmark::State& state) {
    const int w = 1280, h = 720, samples = int(state.range(0));
    const bool overlapped = state.range(1) != 0;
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
    int i = 0;
    for (auto _ : state) {
        Scene s = build_scene(c, t);
        Camera cam = Camera::of(CameraPreset::Follow);
        cam.target = s.focus;
        target.bind();
        r.draw(s, cam, w, h, true);
        if (overlapped) {
            target.start_read(i);
            if (i > 0) target.finish_read(i - 1, img);
        } else {
            target.read(img);
        }
        benchmark::DoNotOptimize(img.rgba.data());
        t += 1.0 / 30;
        ++i;
    }
    state.counters["frames/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
    state.SetLabel(ctx->describe());
}

// User and system CPU of this process and of its finished children (ffmpeg), in seconds.
double cpu_seconds() {
    double total = 0;
    for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
        rusage u{};
        getrusage(who, &u);
        total += double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
    }
    return total;
}

void video_10s(benchmark::State& state) {
    Couple c = couple();
    RenderOptions o;
    o.video = duet::test::temp_dir("bench-video") + "/v.mp4";
    o.to = 10;
    o.audio = false;
    int frames = 0;
    const double cpu_before = cpu_seconds();
    for (auto _ : state) {
        try {
            frames += render(c, o).frames;
        } catch (const std::exception& e) {
            state.SkipWithError(e.what());
            return;
        }
    }
    state.counters["frames/s"] = benchmark::Counter(double(frames), benchmark::Counter::kIsRate);
    // On a shared machine the wall clock says little; the CPU a frame costs, drawing, read-back,
    // conversion and ffmpeg together, says what a 2-core machine's wall time can reach.
    state.counters["cpu ms/frame"] = 1000.0 * (cpu_seconds() - cpu_before) / std::max(1, frames);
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

// A frame's conversion to the yuv420p that ffmpeg is fed (encoder.cpp, on the sink's thread).
void yuv420p(benchmark::State& state) {
    Image img(1280, 720);
    for (size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = uint8_t(i * 37 % 251);
    std::vector<uint8_t> out;
    for (auto _ : state) {
        to_yuv420p(img, out);
        benchmark::DoNotOptimize(out.data());
    }
    state.counters["frames/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

} // namespace

BENCHMARK(frame)
    ->Args({0, 0})
    ->Args({4, 0})
    ->Args({0, 1})
    ->ArgNames({"samples", "overlapped"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3);
BENCHMARK(video_10s)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(2);
BENCHMARK(png)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2);
BENCHMARK(yuv420p)->Unit(benchmark::kMillisecond)->MinTime(1);
