// bench_audio: the tracker's speed on a 3-minute salsa rendered with FluidSynth (or, without
// FluidSynth, on synthetic clicks). The "x_realtime" counter is seconds of audio per second.
#include "audio_decode.h"
#include "audio_song.h"
#include "beat_track.h"
#include "onset.h"
#include "render.h"
#include "tempo.h"
#include "test_midi.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

namespace {

struct Input {
    std::string wav;                    // "" when synthetic
    duet::audio::DecodedAudio audio;
};

const Input& input() {
    static Input in = [] {
        Input r;
        if (duet::test::fluidsynth_missing().empty()) {
            auto dir = std::filesystem::temp_directory_path() / ("duet-bench-audio-" + std::to_string(::getpid()));
            std::filesystem::create_directories(dir);
            auto song = duet::test::make_song(duet::test::constant_tempo(180, 540), "salsa");  // 3 minutes
            r.wav = duet::test::render_midi(song.midi, dir.string(), "salsa_180_3min");
            r.audio = duet::audio::decode_audio(r.wav);
        } else {
            std::fprintf(stderr, "fluidsynth not installed: benchmarking synthetic clicks\n");
            r.audio.sample_rate = 44100;
            r.audio.channels = 1;
            r.audio.mono.assign(size_t(180 * 44100), 0.0f);
            for (size_t beat = 0; beat * 14700 < r.audio.mono.size(); ++beat)
                for (size_t i = 0; i < 1000 && beat * 14700 + i < r.audio.mono.size(); ++i)
                    r.audio.mono[beat * 14700 + i] = float(std::sin(double(i)) * std::exp(-double(i) / 200.0));
        }
        return r;
    }();
    return in;
}

void report(benchmark::State& state) {
    state.counters["x_realtime"] =
        benchmark::Counter(input().audio.duration() * double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_decode(benchmark::State& state) {
    if (input().wav.empty()) { state.SkipWithError("no rendered file (fluidsynth missing)"); return; }
    for (auto _ : state) benchmark::DoNotOptimize(duet::audio::decode_audio(input().wav));
    report(state);
}

void BM_onsets(benchmark::State& state) {
    for (auto _ : state)
        benchmark::DoNotOptimize(duet::audio::compute_onsets(input().audio.mono, input().audio.sample_rate));
    report(state);
}

void BM_tempo(benchmark::State& state) {
    auto f = duet::audio::compute_onsets(input().audio.mono, input().audio.sample_rate);
    for (auto _ : state)
        benchmark::DoNotOptimize(duet::audio::estimate_tempo(f.strength, f.frame_rate, {}, {}));
    report(state);
}

void BM_beats(benchmark::State& state) {
    auto f = duet::audio::compute_onsets(input().audio.mono, input().audio.sample_rate);
    auto t = duet::audio::estimate_tempo(f.strength, f.frame_rate, {}, {});
    for (auto _ : state) benchmark::DoNotOptimize(duet::audio::track_beats(f.strength, t.period, {}));
    report(state);
}

void BM_whole_song(benchmark::State& state) {
    // Decoding included when there is a file: what midi.load("x.wav") costs.
    for (auto _ : state) {
        if (input().wav.empty()) benchmark::DoNotOptimize(duet::track_audio_song(input().audio, "synthetic"));
        else benchmark::DoNotOptimize(duet::load_audio_song(input().wav));
    }
    report(state);
}

// The same song under the slowest prior a dance in media/ declares (cha-cha's Tempo="100-140"):
// slower candidate tempi mean longer autocorrelation lags, the tracker's costliest case.
void BM_whole_song_slow_prior(benchmark::State& state) {
    duet::AudioOptions options;
    options.min_bpm = 100;
    options.max_bpm = 140;
    for (auto _ : state) {
        if (input().wav.empty()) benchmark::DoNotOptimize(duet::track_audio_song(input().audio, "synthetic", options));
        else benchmark::DoNotOptimize(duet::load_audio_song(input().wav, options));
    }
    report(state);
}

} // namespace

BENCHMARK(BM_decode)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_onsets)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_tempo)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_beats)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_whole_song)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_whole_song_slow_prior)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
