// midi_reader.cpp: the bounds-checked Standard MIDI File reader.
//
// Every read goes through a Cursor that knows where its chunk ends, so no read can pass the
// buffer. A track chunk that claims more bytes than the file has is "cut": running out of
// bytes inside it ends the track (kept, with a warning) instead of being an error, but only for
// the last track the header declares; anywhere else the file is broken and we say where.
#include "midi_reader.h"

#include "duet/error.h"
#include "duet/files.h"

#include <algorithm>
#include <cstdio>

namespace duet::midi {

namespace {

std::string hex(unsigned value) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "0x%02X", value & 0xFFu);
    return buf;
}

// Printable 4-byte chunk id ("MTrk", or escapes for binary junk).
std::string chunk_id(const unsigned char* p, size_t n) {
    std::string s;
    for (size_t i = 0; i < n; ++i) {
        if (p[i] >= 0x20 && p[i] < 0x7F) s += char(p[i]);
        else s += "\\x" + hex(p[i]).substr(2);
    }
    return s;
}

uint32_t be32(const unsigned char* p) { return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3]; }
uint16_t be16(const unsigned char* p) { return uint16_t(p[0] << 8 | p[1]); }

// Ran out of bytes inside a cut track: the track ends at the last complete event.
struct CutShort {};

class Cursor {
public:
    Cursor(const MidiFile& file, size_t pos, size_t end, bool cut)
        : data_(reinterpret_cast<const unsigned char*>(file.bytes.data())), path_(file.path),
          pos_(pos), end_(end), cut_(cut) {}

    size_t pos() const { return pos_; }
    size_t left() const { return end_ - pos_; }
    bool done() const { return pos_ >= end_; }

    uint8_t byte(const char* expected) {
        if (pos_ >= end_) ran_out(expected);
        return data_[pos_++];
    }
    // A variable-length number: 7 bits a byte, high bit set on all but the last, at most 4 bytes.
    uint32_t number(const char* expected) {
        size_t start = pos_;
        uint32_t value = 0;
        for (int i = 0; i < 4; ++i) {
            uint8_t b = byte(expected);
            value = value << 7 | (b & 0x7Fu);
            if (!(b & 0x80)) return value;
        }
        throw Error(at_byte(path_, (long long)(start), "variable-length number longer than 4 bytes (expected at most 4, the last without its high bit)"));
    }
    // Skips `n` payload bytes, checking that they are there.
    void skip(uint32_t n, const char* what) {
        if (n > left()) {
            if (cut_) throw CutShort{};
            throw Error(at_byte(path_, (long long)(pos_), std::string(what) + " of " + std::to_string(n) +
                                                          " bytes runs past the end of its track chunk (" +
                                                          std::to_string(left()) + " bytes left)"));
        }
        pos_ += n;
    }
    [[noreturn]] void fail(size_t at, const std::string& message) const {
        throw Error(at_byte(path_, (long long)(at), message));
    }

private:
    [[noreturn]] void ran_out(const char* expected) const {
        if (cut_) throw CutShort{};
        fail(pos_, std::string("track chunk ends inside an event (expected ") + expected + ")");
    }

    const unsigned char* data_;
    const std::string& path_;
    size_t pos_, end_;
    bool cut_;
};

// Data bytes of a channel message by its high nibble: program change and channel pressure
// have one, the others two.
int data_bytes(uint8_t status) {
    uint8_t kind = status & 0xF0;
    return kind == 0xC0 || kind == 0xD0 ? 1 : 2;
}

// Data bytes after a system common status (F1-F6); they are skipped.
int system_common_bytes(uint8_t status) {
    switch (status) {
    case 0xF1: case 0xF3: return 1;
    case 0xF2: return 2;
    default: return 0;
    }
}

void check_meta(Cursor& c, const MidiFile& file, size_t at, uint8_t type, size_t offset, uint32_t size) {
    const auto* p = reinterpret_cast<const unsigned char*>(file.bytes.data()) + offset;
    if (type == META_TEMPO) {
        if (size != 3) c.fail(at, "tempo event with " + std::to_string(size) + " data bytes (expected 3)");
        if ((p[0] | p[1] | p[2]) == 0) c.fail(at, "tempo of 0 microseconds per quarter note (expected 1 to 16777215)");
    } else if (type == META_TIME_SIGNATURE) {
        if (size < 2) c.fail(at, "time signature with " + std::to_string(size) + " data bytes (expected 4)");
        if (p[0] == 0) c.fail(at, "time signature with numerator 0 (expected 1 to 255)");
        if (p[1] > 6) c.fail(at, "time signature with denominator 2^" + std::to_string(p[1]) + " (expected 2^0 to 2^6, a whole to a 64th note)");
    }
}

struct TrackReader {
    MidiFile& file;
    const ReadLimits& limits;
    size_t& total_events;

    // Reads events until End of Track or the chunk's end. Returns false if the track was cut short.
    bool read(Cursor& c, Track& track, int number) {
        long long tick = 0;
        uint8_t running = 0;
        try {
            while (!c.done()) {
                uint32_t delta = c.number("a delta time");
                size_t at = c.pos();
                uint8_t b = c.byte("a status or data byte");
                Event e;
                e.tick = tick + delta;
                if (b == 0xFF) {
                    running = 0;  // meta and sysex events cancel running status
                    e.status = 0xFF;
                    e.type = c.byte("a meta event type");
                    uint32_t size = c.number("a meta event length");
                    e.offset = uint32_t(c.pos());
                    e.size = size;
                    c.skip(size, "meta event");
                    check_meta(c, file, at, e.type, e.offset, size);
                } else if (b == 0xF0 || b == 0xF7) {
                    running = 0;
                    e.status = b;
                    uint32_t size = c.number("a sysex length");
                    e.offset = uint32_t(c.pos());
                    e.size = size;
                    c.skip(size, "sysex event");
                } else if (b >= 0xF8) {
                    tick = e.tick;  // system real-time: legal to skip, keeps running status
                    continue;
                } else if (b >= 0xF1) {
                    running = 0;
                    for (int i = system_common_bytes(b); i > 0; --i) c.byte("a system common data byte");
                    tick = e.tick;
                    continue;
                } else {
                    uint8_t first;
                    if (b & 0x80) {
                        running = b;
                        first = c.byte("a data byte");
                    } else {
                        if (!running) c.fail(at, "data byte " + hex(b) + " without a running status (expected a status byte)");
                        first = b;
                    }
                    e.status = running;
                    e.data1 = first;
                    if (data_bytes(running) == 2) e.data2 = c.byte("a data byte");
                    if ((e.data1 | e.data2) & 0x80)
                        c.fail(at, "data byte above 0x7F in a " + hex(running) + " message (expected 0 to 127)");
                }
                if (++total_events > limits.max_events)
                    c.fail(at, "more than " + std::to_string(limits.max_events) + " events (the reader's limit)");
                tick = e.tick;
                track.events.push_back(e);
                if (e.status == 0xFF && e.type == META_END_OF_TRACK) {
                    if (!c.done())
                        file.warnings.push_back(at_byte(file.path, (long long)(c.pos()),
                                                        "track " + std::to_string(number) + ": " + std::to_string(c.left()) +
                                                            " bytes after End of Track ignored"));
                    break;
                }
            }
        } catch (const CutShort&) {
            track.end_tick = tick;
            return false;
        }
        track.end_tick = tick;
        return true;
    }
};

void read_header(MidiFile& file, const ReadLimits& limits, size_t& pos) {
    const auto* p = reinterpret_cast<const unsigned char*>(file.bytes.data());
    const size_t n = file.bytes.size();
    if (n < 8) throw Error(at_byte(file.path, 0, "file of " + std::to_string(n) + " bytes is too short for a MIDI header (expected 14 bytes starting with 'MThd')"));
    if (be32(p) != 0x4D546864u) throw Error(at_byte(file.path, 0, "found '" + chunk_id(p, 4) + "' (expected 'MThd', the start of a Standard MIDI File)"));
    uint32_t length = be32(p + 4);
    if (length < 6) throw Error(at_byte(file.path, 4, "header length " + std::to_string(length) + " (expected at least 6)"));
    if (length > n - 8) throw Error(at_byte(file.path, 4, "header length " + std::to_string(length) + " runs past the end of the file (" + std::to_string(n - 8) + " bytes left)"));
    file.format = be16(p + 8);
    file.declared_tracks = be16(p + 10);
    uint16_t division = be16(p + 12);
    if (file.format > 2) throw Error(at_byte(file.path, 8, "format " + std::to_string(file.format) + " (expected 0, 1 or 2)"));
    if (file.declared_tracks == 0) throw Error(at_byte(file.path, 10, "no tracks: the header declares 0 (expected at least 1)"));
    if (size_t(file.declared_tracks) > limits.max_tracks)
        throw Error(at_byte(file.path, 10, std::to_string(file.declared_tracks) + " tracks (the reader's limit is " + std::to_string(limits.max_tracks) + ")"));
    if (division & 0x8000) {
        int fps = -int(int8_t(division >> 8));
        if (fps != 24 && fps != 25 && fps != 29 && fps != 30)
            throw Error(at_byte(file.path, 12, "SMPTE division with " + std::to_string(fps) + " frames per second (expected 24, 25, 29 or 30)"));
        file.smpte_fps = fps;
        file.ticks_per_frame = division & 0xFF;
        if (file.ticks_per_frame == 0) throw Error(at_byte(file.path, 13, "SMPTE division with 0 ticks per frame (expected 1 to 255)"));
    } else {
        file.ppq = division;
        if (file.ppq == 0) throw Error(at_byte(file.path, 12, "division of 0 ticks per quarter note (expected 1 to 32767)"));
    }
    if (file.format == 0 && file.declared_tracks != 1)
        file.warnings.push_back(at_byte(file.path, 10, "format 0 file declares " + std::to_string(file.declared_tracks) + " tracks (expected 1)"));
    pos = 8 + size_t(length);  // a longer header's extra bytes are skipped
}

} // namespace

long long MidiFile::tempo_us(const Event& e) const {
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data()) + e.offset;
    return (long long)p[0] << 16 | (long long)p[1] << 8 | p[2];
}

MidiFile read_midi(std::string bytes, std::string path, const ReadLimits& limits) {
    MidiFile file;
    file.path = std::move(path);
    file.bytes = std::move(bytes);
    const size_t n = file.bytes.size();
    if (n > limits.max_file_bytes)
        throw Error(at_byte(file.path, 0, "file of " + std::to_string(n) + " bytes is larger than the reader's limit of " + std::to_string(limits.max_file_bytes)));
    const auto* p = reinterpret_cast<const unsigned char*>(file.bytes.data());

    size_t pos = 0;
    read_header(file, limits, pos);
    size_t total_events = 0;
    TrackReader reader{file, limits, total_events};

    while (pos < n) {
        const bool all_read = file.tracks.size() >= size_t(file.declared_tracks);
        if (n - pos < 8) {
            if (all_read) {
                file.warnings.push_back(at_byte(file.path, (long long)(pos), std::to_string(n - pos) + " trailing bytes ignored"));
                break;
            }
            throw Error(at_byte(file.path, (long long)(pos), "file ends inside a chunk header (expected 8 bytes, found " + std::to_string(n - pos) + ")"));
        }
        uint32_t length = be32(p + pos + 4);
        const bool is_track = be32(p + pos) == 0x4D54726Bu;
        const size_t body = pos + 8;
        const bool past_end = length > n - body;
        if (!is_track) {  // unknown chunks are skipped by their length
            if (past_end) {
                if (all_read) {
                    file.warnings.push_back(at_byte(file.path, (long long)(pos), "chunk '" + chunk_id(p + pos, 4) + "' runs past the end of the file; ignored"));
                    break;
                }
                throw Error(at_byte(file.path, (long long)(pos + 4), "chunk '" + chunk_id(p + pos, 4) + "' length " + std::to_string(length) +
                                                                        " runs past the end of the file (" + std::to_string(n - body) + " bytes left)"));
            }
            pos = body + length;
            continue;
        }
        const int number = int(file.tracks.size()) + 1;
        if (size_t(number) > limits.max_tracks)
            throw Error(at_byte(file.path, (long long)(pos), "more than " + std::to_string(limits.max_tracks) + " track chunks (the reader's limit)"));
        const bool last_declared = number >= file.declared_tracks;
        if (past_end && !last_declared)
            throw Error(at_byte(file.path, (long long)(pos + 4), "track " + std::to_string(number) + " of " + std::to_string(file.declared_tracks) +
                                                                   ": chunk length " + std::to_string(length) + " runs past the end of the file (" +
                                                                   std::to_string(n - body) + " bytes left)"));
        Track track;
        track.offset = uint32_t(pos);
        // Running status notes take 3 bytes: reserving for that avoids regrowing the vector
        // (capped, so that a large chunk of sysex does not reserve memory it will not use).
        const size_t room = (past_end ? n - body : size_t(length)) / 3 + 1;
        track.events.reserve(std::min({room, limits.max_events + 1, size_t(1) << 22}));
        Cursor c(file, body, past_end ? n : body + length, past_end);
        bool whole = reader.read(c, track, number);
        if (past_end || !whole)
            file.warnings.push_back(at_byte(file.path, (long long)(pos), "track " + std::to_string(number) + " is cut short: its chunk says " +
                                                                           std::to_string(length) + " bytes, the file has " + std::to_string(n - body) +
                                                                           "; kept the " + std::to_string(track.events.size()) + " events read"));
        file.tracks.push_back(std::move(track));
        if (past_end) break;
        pos = body + length;
    }

    if (file.tracks.empty()) throw Error(at_byte(file.path, (long long)(n), "no track chunks (expected at least one 'MTrk')"));
    if (file.tracks.size() != size_t(file.declared_tracks))
        file.warnings.push_back(at_byte(file.path, 10, "the header declares " + std::to_string(file.declared_tracks) + " tracks, the file has " +
                                                           std::to_string(file.tracks.size())));
    return file;
}

MidiFile read_midi_file(const std::string& path, const ReadLimits& limits) {
    return read_midi(read_file(path, limits.max_file_bytes + 1), path, limits);
}

} // namespace duet::midi
