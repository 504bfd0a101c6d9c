// The songs of ../shared/songs against their truth files (written with mido): tempo map,
// meters, duration, and every beat with its bar, to 1 microsecond.
#include <doctest/doctest.h>

#include "mini_json.h"
#include "song_builder.h"
#include "test_support.h"

#include "duet/files.h"

#include <cmath>
#include <filesystem>

namespace fs = std::filesystem;
using duet::test::Json;

namespace {

// The truth files round times to 1 µs, so a correct time may differ from them by 0.5 µs.
constexpr double kMicrosecond = 1.0e-6 + 1e-9;

void check_song(const fs::path& truth_path) {
    Json truth = duet::test::parse_json(duet::read_file(truth_path.string()));
    fs::path mid = truth_path.parent_path() / truth["file"].string;
    INFO("song: ", mid.string());
    duet::Song song = duet::midi::load_song(mid.string());

    CHECK(song.ppq == int(truth["ppq"].num()));
    CHECK(song.format == int(truth["format"].num()));
    CHECK(std::abs(song.duration - truth["duration_s"].num()) <= kMicrosecond);

    const Json& tempo = truth["tempo_map"];
    REQUIRE(song.tempo_map.size() == tempo.size());
    for (size_t i = 0; i < tempo.size(); ++i) {
        CHECK(song.tempo_map[i].tick == (long long)tempo[i]["tick"].num());
        CHECK(std::abs(song.tempo_map[i].time - tempo[i]["sec"].num()) <= kMicrosecond);
        CHECK(std::abs(song.tempo_map[i].bpm - tempo[i]["bpm"].num()) <= 1e-4);
    }
    const Json& meters = truth["time_signatures"];
    REQUIRE(song.meters.size() == meters.size());
    for (size_t i = 0; i < meters.size(); ++i) {
        CHECK(song.meters[i].tick == (long long)meters[i]["tick"].num());
        CHECK(std::abs(song.meters[i].time - meters[i]["sec"].num()) <= kMicrosecond);
        CHECK(song.meters[i].numerator == int(meters[i]["num"].num()));
        CHECK(song.meters[i].denominator == int(meters[i]["den"].num()));
    }

    const Json& beats = truth["beats"];
    CHECK(song.beats.size() == size_t(truth["n_beats"].num()));
    CHECK(song.bars.size() == size_t(truth["n_bars"].num()));
    REQUIRE(song.beats.size() == beats.size());
    int worst = 0;
    double worst_error = 0;
    for (size_t i = 0; i < beats.size(); ++i) {
        double error = std::abs(song.beats[i].time - beats[i]["t"].num());
        if (error > worst_error) worst_error = error, worst = int(i);
        CHECK(song.beats[i].bar == int(beats[i]["bar"].num()));
        CHECK(song.beats[i].beat == int(beats[i]["beat"].num()));
    }
    INFO("worst beat ", worst, " off by ", worst_error, " s");
    CHECK(worst_error <= kMicrosecond);
    // Lua's song:time_at_beat(1) is C++'s time_at_beat(0): each beat index gives its beat.
    for (size_t i = 0; i < beats.size(); ++i) CHECK(std::abs(song.time_at_beat(double(i)) - beats[i]["t"].num()) <= kMicrosecond);
}

} // namespace

TEST_CASE("every song in ../shared/songs matches its truth file" * doctest::test_suite("needs_songs")) {
    std::string shared = duet::test::require_shared("songs");
    int checked = 0;
    for (const auto& entry : fs::directory_iterator(shared + "/songs")) {
        std::string name = entry.path().filename().string();
        if (name.size() > 11 && name.compare(name.size() - 11, 11, ".truth.json") == 0) {
            check_song(entry.path());
            ++checked;
        }
    }
    CHECK(checked >= 1);
}
