// The tracker on songs rendered with FluidSynth: generated salsa at 160/180/200 bpm, a tempo
// jump, a ramp, a waltz, and the shared MMA songs with their truth files. The goal: F >= 0.95
// (+-70 ms, after 5 s) and mean error <= 20 ms.
#include <doctest/doctest.h>

#include "audio_song.h"
#include "beat_score.h"
#include "render.h"
#include "test_midi.h"
#include "test_support.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

std::vector<double> beat_times(const duet::Song& song) {
    std::vector<double> t;
    for (const auto& b : song.beats) t.push_back(b.time);
    return t;
}

struct Truth {
    std::vector<double> times;
    std::vector<int> beat_in_bar;  // 1-based
};

// The "t" and "beat" values of the "beats" array of a .truth.json (written by mido).
Truth truth_beats(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    Truth truth;
    size_t at = text.find("\"beats\"");
    while (at != std::string::npos) {
        at = text.find("\"t\":", at);
        if (at == std::string::npos) break;
        truth.times.push_back(std::stod(text.substr(at + 4, 32)));
        at = text.find("\"beat\":", at);
        REQUIRE(at != std::string::npos);
        truth.beat_in_bar.push_back(std::stoi(text.substr(at + 7, 8)));
    }
    REQUIRE(truth.times.size() > 10);
    return truth;
}

struct Result {
    duet::test::BeatScore score;
    duet::Song song;
};

// When the Song claims to know the downbeats, every beat near a true beat must carry its number.
void check_downbeats(const duet::Song& song, const Truth& truth, const std::string& label) {
    if (!song.downbeats_known) return;
    size_t wrong = 0, compared = 0;
    for (const auto& b : song.beats)
        for (size_t j = 0; j < truth.times.size(); ++j)
            if (std::abs(truth.times[j] - b.time) <= 0.07) {
                ++compared;
                if (b.beat != truth.beat_in_bar[j]) ++wrong;
                break;
            }
    CHECK_MESSAGE(wrong == 0, label, ": downbeats claimed known but ", wrong, " of ", compared, " beat numbers are wrong");
}

Result track_and_score(const std::string& wav, const Truth& truth, const duet::AudioOptions& options,
                       const std::string& label) {
    Result r;
    r.song = duet::load_audio_song(wav, options);
    r.score = duet::test::score_beats(truth.times, beat_times(r.song));
    MESSAGE(label, ": F ", r.score.f_measure, ", mean error ", r.score.mean_error_s * 1000, " ms, ",
            r.score.matched, "/", r.score.reference, " matched, ", r.score.estimated, " estimated, tempo ",
            r.song.bpm(), " bpm, ", r.song.tempo_map.size(), " tempo entries, meter ",
            r.song.meters.at(0).numerator, ", downbeats ", std::string(r.song.downbeats_known ? "known" : "counted"));
    CHECK_MESSAGE(r.score.f_measure >= 0.95, label);
    CHECK_MESSAGE(r.score.mean_error_s <= 0.020, label);
    check_downbeats(r.song, truth, label);
    return r;
}

// Every case here renders with fluidsynth: they are the suites needs_fluidsynth (and
// needs_fluidsynth_songs for the shared songs), so a missing fluidsynth is a skip (test_support.h).
void require_fluidsynth() {
    std::string missing = duet::test::fluidsynth_missing();
    if (!missing.empty()) duet::test::skip(missing);
}

Result generated(const std::vector<double>& bpm, const std::string& style, const std::string& name,
                 const duet::AudioOptions& options = {}) {
    auto song = duet::test::make_song(bpm, style);
    const std::string dir = duet::test::temp_dir("audio-" + name);
    std::string wav = duet::test::render_midi(song.midi, dir, name);
    Truth truth;
    truth.times = song.beat_times;
    for (size_t i = 0; i < song.beat_times.size(); ++i) truth.beat_in_bar.push_back(int(i % size_t(song.beats_per_bar)) + 1);
    Result r = track_and_score(wav, truth, options, name);
    std::filesystem::remove_all(dir);  // the renders are large; keep /tmp clean
    return r;
}

} // namespace

TEST_CASE("rendered salsa at constant tempo: 160, 180, 200 bpm" * doctest::test_suite("needs_fluidsynth")) {
    require_fluidsynth();
    for (double bpm : {160.0, 180.0, 200.0}) {
        auto r = generated(duet::test::constant_tempo(bpm, 96), "salsa", "salsa_" + std::to_string(int(bpm)));
        CHECK(r.song.bpm() == doctest::Approx(bpm).epsilon(0.02));
        CHECK(r.song.meters.at(0).numerator == 4);
    }
}

TEST_CASE("rendered salsa with a tempo jump 176 -> 192" * doctest::test_suite("needs_fluidsynth")) {
    require_fluidsynth();
    auto r = generated(duet::test::tempo_jump(176, 192, 64, 64), "salsa", "jump");
    CHECK(r.song.tempo_map.size() >= 2);
    CHECK(r.song.bpm() == doctest::Approx(176).epsilon(0.02));
    CHECK(r.song.tempo_map.back().bpm == doctest::Approx(192).epsilon(0.02));
}

TEST_CASE("rendered salsa on a tempo ramp 160 -> 200" * doctest::test_suite("needs_fluidsynth")) {
    require_fluidsynth();
    auto r = generated(duet::test::tempo_ramp(160, 200, 128), "salsa", "ramp");
    CHECK(r.song.tempo_map.size() >= 3);
}

TEST_CASE("rendered waltz in 3/4 at 180 bpm" * doctest::test_suite("needs_fluidsynth")) {
    require_fluidsynth();
    auto r = generated(duet::test::constant_tempo(180, 96), "waltz", "waltz");
    CHECK(r.song.meters.at(0).numerator == 3);
    CHECK(r.song.downbeats_known);  // the bass on "one" shows it; check_downbeats verified the numbers
}

TEST_CASE("rendered sparse salsa: no bell or guiro on the beats, only clave, congas, tumbao, montuno" * doctest::test_suite("needs_fluidsynth")) {
    require_fluidsynth();
    auto r = generated(duet::test::constant_tempo(180, 96), "salsa_sparse", "sparse");
    CHECK(r.song.bpm() == doctest::Approx(180).epsilon(0.02));
}

TEST_CASE("the shared MMA songs against their truth files" * doctest::test_suite("needs_fluidsynth_songs")) {
    require_fluidsynth();
    const std::string shared = duet::test::require_shared("songs");
    struct Case { const char* name; double min_bpm, max_bpm; int meter; };
    for (Case c : {Case{"salsa_180", 150, 220, 4}, Case{"chacha_124", 100, 140, 4},
                   Case{"latinwaltz_3_4", 130, 200, 3}}) {
        const std::string mid = shared + "/songs/" + c.name + ".mid";
        const std::string dir = duet::test::temp_dir(std::string("audio-shared-") + c.name);
        const std::string wav = dir + "/" + c.name + ".wav";
        duet::test::render_midi_file(mid, wav);
        duet::AudioOptions options;
        options.min_bpm = c.min_bpm;
        options.max_bpm = c.max_bpm;
        auto r = track_and_score(wav, truth_beats(shared + "/songs/" + c.name + ".truth.json"), options, c.name);
        CHECK_MESSAGE(r.song.meters.at(0).numerator == c.meter, c.name);
        std::filesystem::remove_all(dir);
    }
}
