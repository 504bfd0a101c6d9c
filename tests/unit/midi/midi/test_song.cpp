// Songs written by the tests: tempo ramps, tempo in other tracks, meter changes, beat units,
// formats 0, 1 and 2, SMPTE divisions; checked against times computed here independently,
// the way mido does it (walk the merged events, adding each delta at the tempo in force).
#include <doctest/doctest.h>

#include "midi_writer.h"
#include "song_builder.h"

#include "duet/error.h"
#include "duet/random.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

using duet::Song;
using duet::midi::MidiWriter;
using duet::midi::SongOptions;

namespace {

constexpr double kMicrosecond = 1e-6;

Song song_of(const MidiWriter& w, const char* beat = "quarter") {
    SongOptions o;
    o.beat = duet::midi::beat_unit(beat);
    return duet::midi::build_song(duet::midi::read_midi(w.bytes(), "test.mid"), o);
}

// mido's way: tempo events of every track merged by tick (track order at equal ticks), then
// seconds summed delta by delta. Returns the time of `tick`.
struct Reference {
    std::vector<std::pair<long long, long long>> tempos;  // (tick, us), merged
    int ppq;
    double time(long long tick) const {
        double t = 0;
        long long at = 0, us = 500000;
        for (auto [when, value] : tempos) {
            if (when >= tick) break;
            t += double(when - at) * double(us) * 1e-6 / ppq;
            at = when;
            us = value;
        }
        return t + double(tick - at) * double(us) * 1e-6 / ppq;
    }
};

Reference reference_of(const MidiWriter& w, int ppq) {
    Reference r{{}, ppq};
    for (int t = 0; t < w.track_count(); ++t)
        for (const auto& e : w.events(t))
            if (e.status == 0xFF && e.type == 0x51) {
                long long us = (uint8_t(e.payload[0]) << 16) | (uint8_t(e.payload[1]) << 8) | uint8_t(e.payload[2]);
                r.tempos.push_back({e.tick, us});
            }
    std::stable_sort(r.tempos.begin(), r.tempos.end(), [](auto& a, auto& b) { return a.first < b.first; });
    return r;
}

} // namespace

TEST_CASE("no tempo and no meter: 120 bpm, 4/4") {
    MidiWriter w(96);
    w.note(1, 0, 0, 96 * 8, 60, 100);  // two bars
    Song s = song_of(w);
    REQUIRE(s.tempo_map.size() == 1);
    CHECK(s.bpm() == 120.0);
    REQUIRE(s.meters.size() == 1);
    CHECK(s.meters[0].numerator == 4);
    CHECK(s.duration == doctest::Approx(4.0).epsilon(1e-12));
    REQUIRE(s.beats.size() == 8);  // the beat at the very end is not a beat of the song
    CHECK(s.beats[7].time == doctest::Approx(3.5));
    CHECK(s.bars.size() == 2);
    CHECK(s.tracks == 2);
}

TEST_CASE("a tempo ramp of 200 changes: every beat as mido would time it") {
    const int ppq = 480;
    MidiWriter w(ppq);
    for (int i = 0; i < 200; ++i) w.tempo(i * 173, 100 + i * 0.4);  // changes off the beat grid
    w.note(1, 0, 0, 200 * 173 + 5000, 60, 100);
    Song s = song_of(w);
    Reference ref = reference_of(w, ppq);
    REQUIRE(s.tempo_map.size() == 200);
    for (const auto& t : s.tempo_map) CHECK(std::abs(t.time - ref.time(t.tick)) < kMicrosecond);
    const long long end = 200 * 173 + 5000;
    CHECK(std::abs(s.duration - ref.time(end)) < kMicrosecond);
    REQUIRE(s.beats.size() == size_t((end + ppq - 1) / ppq));
    double worst = 0;
    for (size_t i = 0; i < s.beats.size(); ++i) {
        worst = std::max(worst, std::abs(s.beats[i].time - ref.time((long long)i * ppq)));
        CHECK(s.beats[i].bar == int(i / 4) + 1);
        CHECK(s.beats[i].beat == int(i % 4) + 1);
    }
    CHECK(worst < kMicrosecond);
}

TEST_CASE("tempo events from every track, merged by tick; the last one at a tick wins") {
    MidiWriter w(100);
    w.tempo(0, 60.0, 2);    // in the third track
    w.tempo(400, 120.0, 1);
    w.tempo(400, 240.0, 2); // same tick, later track: wins
    w.tempo(800, 30.0, 1);
    w.tempo(800, 90.0, 1);  // same tick, same track, later: wins
    w.note(0, 0, 0, 1200, 60, 100);
    Song s = song_of(w);
    REQUIRE(s.tempo_map.size() == 3);
    CHECK(s.tempo_map[0].bpm == doctest::Approx(60.0));
    CHECK(s.tempo_map[1].tick == 400);
    CHECK(s.tempo_map[1].bpm == doctest::Approx(240.0));
    CHECK(s.tempo_map[1].time == doctest::Approx(4.0));
    CHECK(s.tempo_map[2].bpm == doctest::Approx(90.0));
    CHECK(s.tempo_map[2].time == doctest::Approx(5.0));
    CHECK(s.duration == doctest::Approx(5.0 + 4 * 2.0 / 3.0));
    Reference ref = reference_of(w, 100);
    for (const auto& b : s.beats) CHECK(std::abs(b.time - ref.time(b.tick)) < kMicrosecond);
}

TEST_CASE("meter changes restart bars; beat units") {
    MidiWriter w(480);
    w.meter(0, 4, 4);
    w.meter(3840, 3, 4);              // after two bars of 4/4
    w.meter(3840 + 3 * 1440, 6, 8);   // after three bars of 3/4
    w.meter(8160 + 1440 + 720, 2, 4); // in the middle of the second 6/8 bar
    w.note(1, 0, 0, 8160 + 2160 + 1920, 60, 100);  // ends after two bars of 2/4
    Song quarters = song_of(w);
    REQUIRE(quarters.meters.size() == 4);
    // 4/4 x2 (8 beats), 3/4 x3 (9), 6/8: one bar of 3 quarters and a cut one of 1.5 (2 beats), 2/4 x2 (4)
    std::vector<int> bars_beats;
    for (const auto& b : quarters.bars) bars_beats.push_back(b.beats);
    CHECK(bars_beats == std::vector<int>{4, 4, 3, 3, 3, 3, 2, 2, 2});
    CHECK(quarters.beats.size() == 8 + 9 + 5 + 4);
    CHECK(quarters.beats[8].bar == 3);
    CHECK(quarters.beats[8].beat == 1);
    CHECK(quarters.beats[8].tick == 3840);
    CHECK(quarters.beats[17].tick == 8160);
    CHECK(quarters.beats[22].tick == 8160 + 2160);  // the 2/4 bar starts where its meter does
    CHECK(quarters.beats[22].beat == 1);
    CHECK(quarters.beats[22].bar == 8);

    Song meter = song_of(w, "meter");  // 6/8 counts dotted quarters, 3/4 and 2/4 quarters
    bars_beats.clear();
    for (const auto& b : meter.bars) bars_beats.push_back(b.beats);
    CHECK(bars_beats == std::vector<int>{4, 4, 3, 3, 3, 2, 1, 2, 2});
    CHECK(meter.beats[18].tick == 8160 + 720);

    Song eighths = song_of(w, "eighth");
    CHECK(eighths.beats.size() == 2 * quarters.beats.size() - 1);  // the cut 6/8 bar has 3 eighths
    CHECK_THROWS_WITH(duet::midi::beat_unit("dotted-quater"),
                      "unknown beat unit 'dotted-quater'; did you mean dotted-quarter? (expected one of: quarter, eighth, half, "
                      "dotted-quarter, dotted-eighth, dotted-half, meter)");
}

TEST_CASE("format 0 and format 1 give the same song") {
    MidiWriter one(240, 1), zero(240, 0);
    for (MidiWriter* w : {&one, &zero}) {
        w->tempo(0, 150);
        w->tempo(960, 75);
        w->meter(0, 3, 4);
        w->marker(960, "B");
    }
    one.note(1, 0, 0, 2000, 60, 100);
    zero.note(0, 0, 0, 2000, 60, 100);
    Song a = song_of(one), b = song_of(zero);
    CHECK(b.format == 0);
    CHECK(b.tracks == 1);
    CHECK(a.duration == b.duration);
    REQUIRE(a.beats.size() == b.beats.size());
    for (size_t i = 0; i < a.beats.size(); ++i) CHECK(a.beats[i].time == b.beats[i].time);
    CHECK(a.duration == doctest::Approx(4 * 0.4 + (2000 - 960) / 240.0 * 0.8));
}

TEST_CASE("format 2: patterns play one after another") {
    MidiWriter w(480, 2);
    w.tempo(0, 120, 0);
    w.note(0, 0, 0, 1920, 60, 100);  // 2 s
    w.tempo(0, 60, 1);
    w.marker(480, "second pattern", 1);
    w.note(1, 0, 0, 960, 62, 100);   // 2 beats at 60 bpm: 2 s
    Song s = song_of(w);
    CHECK(s.format == 2);
    CHECK(s.duration == doctest::Approx(4.0));
    REQUIRE(s.tempo_map.size() == 2);
    CHECK(s.tempo_map[1].tick == 1920);
    REQUIRE(s.sections.size() == 1);
    CHECK(s.sections[0].time == doctest::Approx(3.0));
    CHECK(s.beats.size() == 6);
}

TEST_CASE("SMPTE division: ticks have a fixed length, tempo places the beats") {
    MidiWriter w = MidiWriter::smpte(25, 40);  // 1000 ticks a second
    w.tempo(0, 120);
    w.tempo(2000, 60);  // at 2 s
    w.tempo(3500, 240); // at 3.5 s, in the middle of a beat
    w.meter(0, 2, 4);
    w.note(1, 0, 0, 5000, 60, 100);
    Song s = song_of(w);
    CHECK(s.ppq == 0);
    CHECK(s.smpte_fps == 25);
    CHECK(s.duration == doctest::Approx(5.0));
    REQUIRE(s.tempo_map.size() == 3);
    CHECK(s.tempo_map[2].time == doctest::Approx(3.5));
    CHECK(s.tempo_map[2].quarter == doctest::Approx(5.5));
    // Beats: 0, .5, 1, 1.5 (120 bpm), 2, 3 (60 bpm), then 3.5 + .5 * .25 = 3.625, 3.875, ...
    std::vector<double> expected = {0, 0.5, 1, 1.5, 2, 3, 3.625, 3.875, 4.125, 4.375, 4.625, 4.875};
    REQUIRE(s.beats.size() == expected.size());
    for (size_t i = 0; i < expected.size(); ++i) CHECK(s.beats[i].time == doctest::Approx(expected[i]).epsilon(1e-12));
    CHECK(s.beats[6].tick == 3625);
    CHECK(s.bars[3].beats == 2);

    MidiWriter drop = MidiWriter::smpte(29, 100);  // 29.97 frames a second
    drop.note(0, 0, 0, 2997, 60, 100);
    Song d = song_of(drop);
    CHECK(d.smpte_fps == doctest::Approx(29.97002997));
    CHECK(d.duration == doctest::Approx(2997 * 1001 / 3e6).epsilon(1e-12));  // 2997 ticks at 2997.003 a second
}

TEST_CASE("time_at_beat and beat_at: both ways, fractional, past the ends") {
    MidiWriter w(480);
    w.tempo(0, 120);
    w.tempo(480 + 240, 60);  // halfway through the second beat
    w.note(1, 0, 0, 480 * 4, 60, 100);
    Song s = song_of(w);
    REQUIRE(s.beats.size() == 4);
    CHECK(s.time_at_beat(0) == 0);
    CHECK(s.time_at_beat(1) == doctest::Approx(0.5));
    CHECK(s.time_at_beat(1.5) == doctest::Approx(0.75));   // at the change
    CHECK(s.time_at_beat(1.75) == doctest::Approx(1.0));   // a quarter of a beat at 60 bpm
    CHECK(s.time_at_beat(2) == doctest::Approx(1.25));
    CHECK(s.time_at_beat(5) == doctest::Approx(1.25 + 3.0));  // past the end, at 60 bpm
    CHECK(s.time_at_beat(-2) == doctest::Approx(-1.0));       // before the start, at 120 bpm
    for (double b : {-2.0, 0.0, 0.3, 1.5, 1.75, 2.9, 3.0, 7.25}) CHECK(s.beat_at(s.time_at_beat(b)) == doctest::Approx(b));
    CHECK(s.beat_at(1.0) == doctest::Approx(1.75));

    // A song from audio knows only beat times: linear between beats.
    Song audio;
    audio.source = "audio";
    for (double t : {1.0, 1.5, 2.1, 2.6}) audio.beats.push_back({t, 0, 1, 1, 0});
    audio.tempo_map.push_back({});
    CHECK(audio.time_at_beat(1.5) == doctest::Approx(1.8));
    CHECK(audio.beat_at(1.8) == doctest::Approx(1.5));
    CHECK(audio.time_at_beat(4) == doctest::Approx(3.1));
}

TEST_CASE("sections from markers and cue points, in time order") {
    MidiWriter w(480);
    w.marker(0, "Intro");
    w.cue_point(480 * 8, "Verse", 1);
    w.marker(480 * 4 + 240, "Break");
    w.note(1, 0, 0, 480 * 12, 60, 100);
    Song s = song_of(w);
    REQUIRE(s.sections.size() == 3);
    CHECK(s.sections[0].name == "Intro");
    CHECK(s.sections[1].name == "Break");
    CHECK(s.sections[1].beat == doctest::Approx(4.5));
    CHECK(s.sections[2].name == "Verse");
    CHECK(s.sections[2].time == doctest::Approx(4.0));
}

TEST_CASE("damaged files: every truncation and random byte damage is an error or a song, never a crash") {
    MidiWriter w(96);
    w.tempo(0, 130);
    w.meter(0, 3, 4);
    w.marker(96, "A");
    for (int i = 0; i < 40; ++i) w.note(1 + i % 2, i % 3, i * 48, 40, 40 + i, 90);
    const std::string good = w.bytes();
    duet::Random rng(11);
    int errors = 0, songs = 0;
    auto attempt = [&](const std::string& bytes) {
        try {
            Song s = duet::midi::build_song(duet::midi::read_midi(bytes, "damaged.mid"));
            CHECK(s.duration >= 0);
            ++songs;
        } catch (const duet::Error&) {
            ++errors;
        }
    };
    for (size_t n = 0; n < good.size(); ++n) attempt(good.substr(0, n));
    for (int i = 0; i < 3000; ++i) {
        std::string bad = good;
        for (int k = 1 + int(rng.below(4)); k > 0; --k) bad[rng.below(uint32_t(bad.size()))] = char(rng.below(256));
        attempt(bad);
    }
    CHECK(errors > 0);
    CHECK(songs > 0);
}
