// The reader on hand-made bytes: each feature of the format, and each kind of bad input.
#include <doctest/doctest.h>

#include "midi_bytes.h"
#include "midi_reader.h"

#include "duet/error.h"

#include <string>

using namespace duet::test;
using duet::midi::read_midi;

namespace {

std::string error_of(const std::string& file, const duet::midi::ReadLimits& limits = {}) {
    try {
        read_midi(file, "t.mid", limits);
    } catch (const duet::Error& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST_CASE("running status reuses the last channel status until a meta or sysex event") {
    std::string track = bytes({0x00, 0x90, 60, 100,   // note on, explicit status
                               0x10, 62, 90,          // running status
                               0x10, 60, 0,           // running status, velocity 0
                               0x00, 0xC1, 5,         // program change: one data byte
                               0x05, 7,               // running program change
                               0x00}) + end_of_track().substr(1);
    auto f = read_midi(header(0, 1, 96) + chunk("MTrk", track), "t.mid");
    REQUIRE(f.tracks.size() == 1);
    const auto& e = f.tracks[0].events;
    REQUIRE(e.size() == 6);
    CHECK(e[1].status == 0x90);
    CHECK(e[1].data1 == 62);
    CHECK(e[1].tick == 0x10);
    CHECK(e[2].tick == 0x20);
    CHECK(e[2].data2 == 0);
    CHECK(e[4].status == 0xC1);
    CHECK(e[4].data1 == 7);
    CHECK(e[4].tick == 0x25);
    CHECK(f.tracks[0].end_tick == 0x25);

    // After a meta event a data byte has no status to run on.
    std::string broken = bytes({0x00, 0x90, 60, 100, 0x00, 0xFF, 0x01, 0x01, 'x', 0x00, 62, 90});
    std::string message = error_of(header(0, 1, 96) + chunk("MTrk", broken));
    CHECK(message == "t.mid: byte 32: data byte 0x3E without a running status (expected a status byte)");
    // ... nor after a sysex.
    std::string after_sysex = bytes({0x00, 0x90, 60, 100, 0x00, 0xF0, 0x02, 0x7E, 0xF7, 0x00, 62, 90});
    CHECK(error_of(header(0, 1, 96) + chunk("MTrk", after_sysex)).find("without a running status") != std::string::npos);
}

TEST_CASE("sysex F0 and F7 events keep their payload; real-time bytes are skipped") {
    std::string track = bytes({0x00, 0xF0, 0x03, 0x43, 0x12, 0x00,  // sysex, 3 bytes
                               0x00, 0xF7, 0x02, 0x43, 0xF7,        // escape / continuation
                               0x00, 0x90, 60, 100,
                               0x08, 0xF8,                           // timing clock: skipped
                               0x08, 60, 0}) + end_of_track();
    auto f = read_midi(header(0, 1, 96) + chunk("MTrk", track), "t.mid");
    const auto& e = f.tracks[0].events;
    REQUIRE(e.size() == 5);
    CHECK(e[0].status == 0xF0);
    CHECK(f.payload(e[0]) == bytes({0x43, 0x12, 0x00}));
    CHECK(e[1].status == 0xF7);
    CHECK(f.payload(e[1]) == bytes({0x43, 0xF7}));
    CHECK(e[3].status == 0x90);  // running status survived the real-time byte
    CHECK(e[3].tick == 16);
}

TEST_CASE("a longer header's extra bytes and unknown chunks are skipped") {
    std::string head = chunk("MThd", be(1, 2) + be(2, 2) + be(480, 2) + bytes({1, 2, 3, 4}));
    std::string t1 = chunk("MTrk", tempo_event(400000) + end_of_track(10));
    std::string t2 = chunk("MTrk", bytes({0x00, 0x90, 64, 80}) + end_of_track(20));
    auto f = read_midi(head + chunk("XFIH", "junk junk") + t1 + chunk("Zzzz", "") + t2, "t.mid");
    CHECK(f.format == 1);
    CHECK(f.ppq == 480);
    REQUIRE(f.tracks.size() == 2);
    CHECK(f.tempo_us(f.tracks[0].events[0]) == 400000);
    CHECK(f.tracks[1].end_tick == 20);
    CHECK(f.warnings.empty());
}

TEST_CASE("SMPTE divisions: frames per second and ticks per frame") {
    auto f = read_midi(header(0, 1, 0xE728) + chunk("MTrk", end_of_track()), "t.mid");  // -25 fps, 40 ticks
    CHECK(f.ppq == 0);
    CHECK(f.smpte_fps == 25);
    CHECK(f.ticks_per_frame == 40);
    auto g = read_midi(header(0, 1, 0xE350) + chunk("MTrk", end_of_track()), "t.mid");  // -29: 29.97 drop frame
    CHECK(g.smpte_fps == 29);
    CHECK(g.ticks_per_frame == 80);
    CHECK(error_of(header(0, 1, 0xE628) + chunk("MTrk", end_of_track())) ==
          "t.mid: byte 12: SMPTE division with 26 frames per second (expected 24, 25, 29 or 30)");
}

TEST_CASE("variable-length numbers have at most 4 bytes") {
    std::string longest = bytes({0xFF, 0xFF, 0xFF, 0x7F, 0xFF, 0x2F, 0x00});
    auto f = read_midi(header(0, 1, 96) + chunk("MTrk", longest), "t.mid");
    CHECK(f.tracks[0].end_tick == 0x0FFFFFFF);
    std::string five = bytes({0x81, 0x80, 0x80, 0x80, 0x00, 0xFF, 0x2F, 0x00});
    CHECK(error_of(header(0, 1, 96) + chunk("MTrk", five)) ==
          "t.mid: byte 22: variable-length number longer than 4 bytes (expected at most 4, the last without its high bit)");
}

TEST_CASE("a last track cut short keeps what was read and warns") {
    std::string track = bytes({0x00, 0x90, 60, 100, 0x60, 60, 0, 0x60, 0x90});
    std::string file = header(1, 2, 96) + chunk("MTrk", end_of_track(5)) + "MTrk" + be(100, 4) + track;
    auto f = read_midi(file, "t.mid");
    REQUIRE(f.tracks.size() == 2);
    CHECK(f.tracks[1].events.size() == 2);
    CHECK(f.tracks[1].end_tick == 0x60);
    REQUIRE(f.warnings.size() == 1);
    CHECK(f.warnings[0] == "t.mid: byte 26: track 2 is cut short: its chunk says 100 bytes, the file has 9; kept the 2 events read");
}

TEST_CASE("bad input: an error naming the byte and what was expected") {
    const std::string eot = chunk("MTrk", end_of_track());
    CHECK(error_of("") == "t.mid: byte 0: file of 0 bytes is too short for a MIDI header (expected 14 bytes starting with 'MThd')");
    CHECK(error_of("RIFF....RMIDdata") == "t.mid: byte 0: found 'RIFF' (expected 'MThd', the start of a Standard MIDI File)");
    CHECK(error_of(chunk("MThd", be(1, 2) + be(1, 2))) == "t.mid: byte 4: header length 4 (expected at least 6)");
    CHECK(error_of("MThd" + be(0xFFFFFFF0u, 4) + be(0, 6)) == "t.mid: byte 4: header length 4294967280 runs past the end of the file (6 bytes left)");
    CHECK(error_of(header(3, 1, 96) + eot) == "t.mid: byte 8: format 3 (expected 0, 1 or 2)");
    CHECK(error_of(header(1, 0, 96)) == "t.mid: byte 10: no tracks: the header declares 0 (expected at least 1)");
    CHECK(error_of(header(1, 1, 0) + eot) == "t.mid: byte 12: division of 0 ticks per quarter note (expected 1 to 32767)");
    CHECK(error_of(header(1, 1, 96)) == "t.mid: byte 14: no track chunks (expected at least one 'MTrk')");
    CHECK(error_of(header(1, 2, 96) + "MTr") == "t.mid: byte 14: file ends inside a chunk header (expected 8 bytes, found 3)");
    CHECK(error_of(header(1, 2, 96) + "MTrk" + be(0x7FFFFFFF, 4) + end_of_track()) ==
          "t.mid: byte 18: track 1 of 2: chunk length 2147483647 runs past the end of the file (4 bytes left)");
    CHECK(error_of(header(1, 1, 96) + chunk("MTrk", bytes({0x00, 0xFF, 0x51, 0x03, 0, 0, 0}))) ==
          "t.mid: byte 23: tempo of 0 microseconds per quarter note (expected 1 to 16777215)");
    CHECK(error_of(header(1, 1, 96) + chunk("MTrk", bytes({0x00, 0xFF, 0x51, 0x02, 7, 0}))) ==
          "t.mid: byte 23: tempo event with 2 data bytes (expected 3)");
    CHECK(error_of(header(1, 1, 96) + chunk("MTrk", bytes({0x00, 0xFF, 0x01, 0x40, 'a'}))) ==
          "t.mid: byte 26: meta event of 64 bytes runs past the end of its track chunk (1 bytes left)");
    CHECK(error_of(header(1, 1, 96) + chunk("MTrk", bytes({0x00, 0x90, 60})) + eot) ==
          "t.mid: byte 25: track chunk ends inside an event (expected a data byte)");
    CHECK(error_of(header(1, 1, 96) + chunk("MTrk", bytes({0x00, 0x90, 60, 0xA0}))) ==
          "t.mid: byte 23: data byte above 0x7F in a 0x90 message (expected 0 to 127)");
    CHECK(error_of(header(1, 1, 96) + chunk("MTrk", bytes({0x00, 0xFF, 0x58, 0x04, 0, 2, 24, 8}))) ==
          "t.mid: byte 23: time signature with numerator 0 (expected 1 to 255)");
}

TEST_CASE("limits give clear errors instead of exhausted memory") {
    std::string notes;
    for (int i = 0; i < 100; ++i) notes += bytes({0x00, 0x90, 60, 100});
    duet::midi::ReadLimits limits;
    limits.max_events = 50;
    CHECK(error_of(header(0, 1, 96) + chunk("MTrk", notes), limits) == "t.mid: byte 223: more than 50 events (the reader's limit)");
    limits = {};
    limits.max_file_bytes = 10;
    CHECK(error_of(header(0, 1, 96) + chunk("MTrk", notes), limits) == "t.mid: byte 0: file of 422 bytes is larger than the reader's limit of 10");
    limits = {};
    limits.max_tracks = 2;
    CHECK(error_of(header(1, 3, 96), limits) == "t.mid: byte 10: 3 tracks (the reader's limit is 2)");
}
