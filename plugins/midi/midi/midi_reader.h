// midi_reader.h: Standard MIDI File bytes -> tracks of timed events.
//
// A small reader of our own: every length is checked against its chunk and the file, every
// variable-length number is at most 4 bytes, and bad input is a duet::Error naming the byte
// offset and what was expected. It reads formats 0, 1 and 2, PPQ and SMPTE divisions,
// running status (cancelled by meta and sysex events), sysex F0 and F7, headers longer than
// 6 bytes, and skips unknown chunks. A last track cut short is kept with a warning.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace duet::midi {

// Meta event types the song builder reads.
enum MetaType : uint8_t {
    META_TRACK_NAME = 0x03,
    META_MARKER = 0x06,
    META_CUE_POINT = 0x07,
    META_END_OF_TRACK = 0x2F,
    META_TEMPO = 0x51,
    META_TIME_SIGNATURE = 0x58,
};

// One event of a track. Payloads of meta and sysex events stay in the file's bytes.
struct Event {
    long long tick = 0;     // absolute, from the start of its track
    uint8_t status = 0;     // 0x80-0xEF channel message, 0xF0 / 0xF7 sysex, 0xFF meta
    uint8_t type = 0;       // the meta type (status 0xFF)
    uint8_t data1 = 0;      // channel message data bytes
    uint8_t data2 = 0;
    uint32_t offset = 0;    // byte offset of the payload (meta, sysex) in MidiFile::bytes
    uint32_t size = 0;      // payload size
};

struct Track {
    std::vector<Event> events;
    long long end_tick = 0;  // tick of the last event, End of Track included
    uint32_t offset = 0;     // byte offset of the chunk header
};

struct MidiFile {
    std::string path;        // for messages
    std::string bytes;       // the whole file; payloads point into it
    int format = 1;
    int ppq = 0;             // ticks per quarter note, 0 for SMPTE
    int smpte_fps = 0;       // 24, 25, 29 (29.97 drop frame) or 30; 0 for PPQ
    int ticks_per_frame = 0; // SMPTE only
    int declared_tracks = 0; // as the header says
    std::vector<Track> tracks;
    std::vector<std::string> warnings;

    std::string_view payload(const Event& e) const { return std::string_view(bytes).substr(e.offset, e.size); }
    // Tempo event: microseconds per quarter note (the reader checked the size).
    long long tempo_us(const Event& e) const;
};

// Limits that turn absurd files into clear errors instead of exhausted memory.
struct ReadLimits {
    size_t max_file_bytes = size_t(256) << 20;
    size_t max_events = size_t(32) << 20;  // over all tracks
    size_t max_tracks = 4096;
};

// Reads a Standard MIDI File from its bytes; `path` names it in messages. Throws duet::Error.
MidiFile read_midi(std::string bytes, std::string path, const ReadLimits& limits = {});

// read_file(path) then read_midi.
MidiFile read_midi_file(const std::string& path, const ReadLimits& limits = {});

} // namespace duet::midi
