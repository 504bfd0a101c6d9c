// midi_writer.h: building a Standard MIDI File from tempo, meter, marker and note calls.
//
// Tracks are 0-based here (the Lua binding numbers them from 1); track 0 is where tempo,
// meters and markers go unless told otherwise. Events are written in tick order; at equal
// ticks meta events come first, then note-offs, then everything else, each group in the order
// it was added, so the same calls always give the same bytes. Note-offs are written as
// note-ons of velocity 0 so that running status covers a whole channel's notes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace duet::midi {

// One event as the writer will write it (and the reader should read it back).
struct WrittenEvent {
    long long tick = 0;
    uint8_t status = 0;   // channel status, or 0xFF meta
    uint8_t type = 0;     // meta type
    uint8_t data1 = 0, data2 = 0;
    std::string payload;  // meta payload
};

class MidiWriter {
public:
    // Ticks per quarter note (1 to 32767).
    explicit MidiWriter(int ppq = 480, int format = 1);
    // An SMPTE division: 24, 25, 29 (29.97) or 30 frames per second, 1-255 ticks per frame.
    static MidiWriter smpte(int fps, int ticks_per_frame, int format = 1);

    void tempo(long long tick, double bpm, int track = 0);
    void tempo_us(long long tick, long long us_per_quarter, int track = 0);
    void meter(long long tick, int numerator, int denominator, int track = 0);  // denominator: a power of 2
    void marker(long long tick, const std::string& name, int track = 0);
    void cue_point(long long tick, const std::string& name, int track = 0);
    void track_name(int track, const std::string& name);
    // A note of `duration` ticks (at least 0) on channel 0-15, key and velocity 0-127 (velocity 1+).
    void note(int track, int channel, long long tick, long long duration, int key, int velocity);
    void program(int track, int channel, long long tick, int program);
    void control(int track, int channel, long long tick, int controller, int value);
    // Ends a track no earlier than `tick` (End of Track goes at its last event otherwise).
    void end_at(int track, long long tick);

    int format() const { return format_; }
    int track_count() const { return int(tracks_.size()); }
    // A track's events in the order they will be written, End of Track included.
    std::vector<WrittenEvent> events(int track) const;
    // The whole file.
    std::string bytes() const;
    // Writes the file atomically (duet::write_file_atomic).
    void save(const std::string& path) const;

private:
    struct Pending {
        WrittenEvent event;
        int group;          // 0 meta, 1 note-off, 2 other
        size_t order;       // insertion order
    };
    struct TrackData {
        std::vector<Pending> events;
        long long end = 0;
    };
    TrackData& track(int index);
    void add(int track, WrittenEvent e, int group);
    void meta(int track, long long tick, uint8_t type, std::string payload);

    int format_;
    uint16_t division_;
    std::vector<TrackData> tracks_;
    size_t added_ = 0;
};

} // namespace duet::midi
