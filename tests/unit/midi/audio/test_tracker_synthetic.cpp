// The tracker on synthetic click tracks: exact truth, no FluidSynth needed.
#include <doctest/doctest.h>

#include "audio_decode.h"
#include "audio_song.h"
#include "beat_score.h"

#include <duet/error.h>
#include <duet/random.h>

#include <cmath>

namespace {

// Decaying noise bursts: strong ones on the beats, weaker ones on the off-beats.
duet::audio::DecodedAudio clicks(double bpm, double seconds, double offbeat_gain, double accent_every_other) {
    duet::audio::DecodedAudio audio;
    audio.sample_rate = 44100;
    audio.channels = 1;
    audio.mono.assign(size_t(seconds * audio.sample_rate), 0.0f);
    duet::Random random(7);
    const double period = 60.0 / bpm;
    for (int half = 0; half * period / 2 < seconds; ++half) {
        double gain = half % 2 ? offbeat_gain : ((half / 2) % 2 ? accent_every_other : 1.0);
        size_t start = size_t(std::lround(half * period / 2 * audio.sample_rate));
        for (size_t i = 0; i < 2000 && start + i < audio.mono.size(); ++i)
            audio.mono[start + i] += float(gain * 0.5 * (random.uniform() * 2 - 1) * std::exp(-double(i) / 300.0));
    }
    return audio;
}

std::vector<double> times(const duet::Song& song) {
    std::vector<double> t;
    for (const auto& b : song.beats) t.push_back(b.time);
    return t;
}

std::vector<double> grid(double bpm, double seconds) {
    std::vector<double> t;
    for (double x = 0; x < seconds; x += 60.0 / bpm) t.push_back(x);
    return t;
}

} // namespace

TEST_CASE("clicks at 180 bpm with off-beats and weak 2 and 4: the salsa prior keeps 180") {
    auto audio = clicks(180, 30, 0.6, 0.5);
    duet::Song song = duet::track_audio_song(audio, "clicks.wav");
    auto s = duet::test::score_beats(grid(180, 30), times(song));
    MESSAGE("F ", s.f_measure, " mean error ", s.mean_error_s * 1000, " ms, tempo ", song.bpm());
    CHECK(s.f_measure >= 0.98);
    CHECK(s.mean_error_s <= 0.010);
    CHECK(song.bpm() == doctest::Approx(180).epsilon(0.01));
    CHECK(song.tempo_map.size() == 1);
    CHECK(song.source == "audio");
    CHECK(song.duration == doctest::Approx(30));
    CHECK(song.meters.at(0).numerator == 4);
}

TEST_CASE("the prior decides the octave: a 60-110 bpm prior hears the same clicks at 90") {
    auto audio = clicks(180, 30, 0.6, 0.5);
    duet::AudioOptions options;
    options.min_bpm = 60;
    options.max_bpm = 110;
    duet::Song song = duet::track_audio_song(audio, "clicks.wav", options);
    CHECK(song.bpm() == doctest::Approx(90).epsilon(0.01));
    // Every other click, the accented ones (beats 1 and 3 of the 180 grid).
    auto s = duet::test::score_beats(grid(90, 30), times(song));
    CHECK(s.f_measure >= 0.98);
}

TEST_CASE("beats, bars and ticks are consistent") {
    auto audio = clicks(200, 20, 0.3, 1.0);
    duet::AudioOptions options;
    options.beats_per_bar = 3;
    duet::Song song = duet::track_audio_song(audio, "clicks.wav", options);
    REQUIRE(song.beats.size() > 40);
    CHECK(song.meters.at(0).numerator == 3);
    CHECK(song.tempo_map.at(0).tick == 0);
    CHECK(song.tempo_map.at(0).time == 0);
    for (size_t i = 1; i < song.beats.size(); ++i) {
        CHECK(song.beats[i].tick - song.beats[i - 1].tick == 480);
        CHECK(song.beats[i].time > song.beats[i - 1].time);
    }
    int beats_in_bars = 0;
    for (const auto& bar : song.bars) beats_in_bars += bar.beats;
    CHECK(beats_in_bars == int(song.beats.size()));
    for (const auto& b : song.beats) {
        CHECK(b.beat >= 1);
        CHECK(b.beat <= 3);
        CHECK(song.bars.at(size_t(b.bar - 1)).number == b.bar);
    }
}

TEST_CASE("tempo map predicts every beat within its tolerance") {
    auto audio = clicks(170, 20, 0.5, 0.7);
    duet::Song song = duet::track_audio_song(audio, "clicks.wav");
    for (const auto& b : song.beats) {
        // Integrate the tempo map to the beat's tick.
        double t = 0;
        for (size_t i = 0; i < song.tempo_map.size(); ++i) {
            const auto& c = song.tempo_map[i];
            long long end = i + 1 < song.tempo_map.size() ? song.tempo_map[i + 1].tick : b.tick;
            if (c.tick >= b.tick) break;
            t = c.time + double(std::min(end, b.tick) - c.tick) / 480.0 * 60.0 / c.bpm;
        }
        CHECK(std::abs(t - b.time) <= 0.016);
    }
}

TEST_CASE("silence gives a grid at the prior's middle and a warning") {
    duet::audio::DecodedAudio audio;
    audio.sample_rate = 22050;
    audio.mono.assign(22050 * 5, 0.0f);
    duet::Song song = duet::track_audio_song(audio, "quiet.wav");
    REQUIRE(song.warnings.size() == 1);
    CHECK(song.warnings[0].find("quiet.wav: no beats found") != std::string::npos);
    CHECK(song.beats.size() >= 2);
    CHECK(song.downbeats_known == false);
}

TEST_CASE("the same audio gives the same song") {
    auto audio = clicks(190, 15, 0.5, 0.8);
    duet::Song a = duet::track_audio_song(audio, "x.wav"), b = duet::track_audio_song(audio, "x.wav");
    REQUIRE(a.beats.size() == b.beats.size());
    for (size_t i = 0; i < a.beats.size(); ++i) CHECK(a.beats[i].time == b.beats[i].time);
}

TEST_CASE("tiny and empty audio give a grid and a warning, never a crash") {
    for (size_t samples : {size_t(0), size_t(10), size_t(3000)}) {
        duet::audio::DecodedAudio audio;
        audio.sample_rate = 44100;
        audio.mono.assign(samples, 0.25f);
        duet::Song song = duet::track_audio_song(audio, "tiny.wav");
        CHECK(song.beats.size() >= 2);
        CHECK(song.tempo_map.size() >= 1);
        CHECK(song.warnings.size() == 1);
    }
    duet::audio::DecodedAudio no_rate;
    no_rate.mono.assign(100, 0.0f);
    CHECK_THROWS_WITH_AS(duet::track_audio_song(no_rate, "x.wav"), doctest::Contains("x.wav: sample rate"), duet::Error);
}
