// The writer round-trips: what it saves reads back as the same events, tempo map, meters and
// markers; the same calls give the same bytes; bad arguments are errors.
#include <doctest/doctest.h>

#include "midi_writer.h"
#include "song_builder.h"
#include "test_support.h"

#include "duet/error.h"
#include "duet/random.h"

using duet::midi::MidiWriter;

namespace {

MidiWriter busy_song(uint64_t seed) {
    duet::Random rng(seed);
    MidiWriter w(384);
    w.track_name(0, "conductor");
    w.meter(0, 4, 4);
    w.meter(384 * 16, 7, 8);
    w.marker(0, "Intro");
    w.cue_point(384 * 8, "Verse");
    for (int i = 0; i < 20; ++i) w.tempo(i * 613, 90 + rng.below(120), i % 3);
    for (int t = 1; t <= 3; ++t) {
        w.program(t, t - 1, 0, int(rng.below(128)));
        w.control(t, t - 1, 0, 7, 100);
        for (int i = 0; i < 300; ++i)
            w.note(t, int(rng.below(16)), rng.below(384 * 40), rng.below(800), 30 + int(rng.below(60)), 1 + int(rng.below(127)));
    }
    w.end_at(2, 384 * 45);
    return w;
}

} // namespace

TEST_CASE("loading what the writer saved gives the same events") {
    MidiWriter w = busy_song(7);
    std::string dir = duet::test::temp_dir("midi-writer");
    std::string path = dir + "/round.mid";
    w.save(path);
    auto file = duet::midi::read_midi_file(path);
    CHECK(file.warnings.empty());
    REQUIRE(int(file.tracks.size()) == w.track_count());
    for (int t = 0; t < w.track_count(); ++t) {
        auto written = w.events(t);
        const auto& read = file.tracks[size_t(t)].events;
        REQUIRE(read.size() == written.size());
        for (size_t i = 0; i < read.size(); ++i) {
            INFO("track ", t, " event ", i);
            CHECK(read[i].tick == written[i].tick);
            CHECK(read[i].status == written[i].status);
            CHECK(read[i].data1 == written[i].data1);
            CHECK(read[i].data2 == written[i].data2);
            if (read[i].status == 0xFF) {
                CHECK(read[i].type == written[i].type);
                CHECK(file.payload(read[i]) == written[i].payload);
            }
        }
    }
    CHECK(file.tracks[2].end_tick == 384 * 45);

    duet::Song song = duet::midi::build_song(file);
    CHECK(song.tempo_map.size() == 20);
    REQUIRE(song.meters.size() == 2);
    CHECK(song.meters[1].numerator == 7);
    CHECK(song.meters[1].denominator == 8);
    REQUIRE(song.sections.size() == 2);
    CHECK(song.sections[1].name == "Verse");
    CHECK(song.sections[1].beat == doctest::Approx(8.0));
}

TEST_CASE("the same calls give the same bytes; running status keeps files small") {
    CHECK(busy_song(3).bytes() == busy_song(3).bytes());
    CHECK(busy_song(3).bytes() != busy_song(4).bytes());
    MidiWriter w(480);
    for (int i = 0; i < 1000; ++i) w.note(0, 0, i * 10, 5, 60, 100);
    // 14 header + 8 chunk + 2000 notes of 3 bytes (delta, key, velocity) + status + End of Track
    CHECK(w.bytes().size() == 14 + 8 + 2000 * 3 + 1 + 4);
}

TEST_CASE("bad writer arguments are errors that say what was expected") {
    MidiWriter w(480);
    CHECK_THROWS_WITH(w.tempo(0, 0), "midi writer: tempo of 0.000000 bpm (expected a positive number)");
    CHECK_THROWS_WITH(w.tempo(0, 1.0), "midi writer: tempo in microseconds per quarter note 60000000 (expected 1 to 16777215)");
    CHECK_THROWS_WITH(w.meter(0, 3, 5), "midi writer: meter denominator 5 (expected 1, 2, 4, 8, 16, 32 or 64)");
    CHECK_THROWS_WITH(w.note(0, 16, 0, 1, 60, 100), "midi writer: channel 16 (expected 0 to 15)");
    CHECK_THROWS_WITH(w.note(0, 0, -1, 1, 60, 100), "midi writer: tick -1 (expected 0 to 268435455)");
    CHECK_THROWS_WITH(MidiWriter(0), "midi writer: ppq 0 (expected 1 to 32767)");
    MidiWriter zero(480, 0);
    CHECK_THROWS_WITH(zero.note(1, 0, 0, 1, 60, 100), "midi writer: track 1 (expected 0 to 0)");
    CHECK_THROWS_AS(MidiWriter::smpte(26, 40), duet::Error);
}
