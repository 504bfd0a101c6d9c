// bench_midi: loading a large MIDI file (about 3 MB, a million events, 200 tempo changes,
// written by our writer): read from disk, parse, tempo map and beat grid. Goal: 50 ms or less.
//
//   build/tests/bench/bench_midi            (the file is written once to a temp folder)
#include <benchmark/benchmark.h>

#include "midi_writer.h"
#include "song_builder.h"

#include "duet/files.h"

#include <filesystem>
#include <unistd.h>

namespace {

// 8 tracks of 62,500 notes (two events each) in sixteenths and chords, 200 tempo changes
// spread over the song, a meter change every 50 bars and a marker every 16 bars.
const std::string& big_file() {
    static const std::string path = [] {
        duet::midi::MidiWriter w(480);
        const int notes_per_track = 62500;
        const long long length = (long long)notes_per_track * 120;  // a sixteenth apart
        for (int i = 0; i < 200; ++i) w.tempo(length * i / 200, 100 + (i * 37) % 90);
        for (long long bar = 0; bar * 1920 < length; bar += 50) w.meter(bar * 1920, bar % 100 ? 3 : 4, 4);
        for (long long bar = 0; bar * 1920 < length; bar += 16) w.marker(bar * 1920, "section");
        for (int t = 1; t <= 8; ++t)
            for (int i = 0; i < notes_per_track; ++i) w.note(t, t - 1, (long long)i * 120, 100, 40 + (i * 7 + t) % 50, 64 + i % 60);
        auto file = std::filesystem::temp_directory_path() / ("duet-bench-midi-" + std::to_string(::getpid()) + ".mid");
        w.save(file.string());
        return file.string();
    }();
    return path;
}

void BM_LoadSong(benchmark::State& state) {
    const std::string& path = big_file();
    size_t events = 0, beats = 0;
    for (auto _ : state) {
        duet::midi::MidiFile file = duet::midi::read_midi_file(path);
        duet::Song song = duet::midi::build_song(file);
        events = 0;
        for (const auto& t : file.tracks) events += t.events.size();
        beats = song.beats.size();
        benchmark::DoNotOptimize(song.beats.data());
    }
    state.counters["bytes"] = double(std::filesystem::file_size(path));
    state.counters["events"] = double(events);
    state.counters["beats"] = double(beats);
}
BENCHMARK(BM_LoadSong)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_ParseOnly(benchmark::State& state) {
    const std::string bytes = duet::read_file(big_file());
    for (auto _ : state) {
        duet::midi::MidiFile file = duet::midi::read_midi(bytes, "big.mid");
        benchmark::DoNotOptimize(file.tracks.data());
    }
}
BENCHMARK(BM_ParseOnly)->Unit(benchmark::kMillisecond)->MinTime(2.0);

} // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    std::filesystem::remove(big_file());
    return 0;
}
