// duet/song.h: a song as the dancers hear it — tempo map, meters, beat grid, bars, sections.
//
// Filled by the midi plug-in (from a MIDI file) or from audio by a beat tracker; read by the
// danceplan, stepspace and viewer plug-ins. Data only: the readers live in their plug-ins.
// Times are seconds from the start of the song. Beat indices are 0-based in C++ (beats[0] is
// the first beat); the Lua API numbers beats from 1.
#pragma once

#include <string>
#include <vector>

namespace duet {

struct TempoChange {
    long long tick = 0;
    double time = 0;            // seconds
    double bpm = 120;           // quarter notes per minute
    long long us_per_quarter = 500000;
    double quarter = 0;         // quarter notes from the start (tick / ppq for PPQ divisions)
};

struct Meter {
    long long tick = 0;
    double time = 0;
    int numerator = 4;
    int denominator = 4;
};

struct Beat {
    double time = 0;
    long long tick = 0;
    int bar = 1;   // 1-based bar number
    int beat = 1;  // 1-based position in its bar
    double quarter = 0;  // quarter notes from the start (0 for every beat when unknown, as from audio)
};

struct Bar {
    double time = 0;
    int number = 1;  // 1-based
    int beats = 4;   // beats in this bar
};

struct Section {
    std::string name;
    double time = 0;
    double beat = 0;  // fractional 0-based beat index where it starts
};

struct Song {
    std::string path;         // where it came from ("" when made in memory)
    std::string source = "midi";  // "midi" or "audio"
    int format = 1;
    int ppq = 480;            // ticks per quarter note (0 for SMPTE divisions)
    double smpte_fps = 0;     // frames per second for SMPTE divisions (29.97 for 29), else 0
    int smpte_ticks_per_frame = 0;
    int tracks = 0;
    double duration = 0;      // seconds, to the end of the last event (note-offs included)
    bool downbeats_known = true;  // false when bars were counted from the first beat (audio)
    std::vector<TempoChange> tempo_map;  // at least one entry, at tick 0
    std::vector<Meter> meters;           // at least one entry, at tick 0
    std::vector<Beat> beats;             // every beat to the end of the song
    std::vector<Bar> bars;
    std::vector<Section> sections;       // from markers and cue points, in time order
    std::vector<std::string> warnings;   // what the reader recovered from
    // Audio only (0 for MIDI): the one tempo the song's own pulse suggests, heard without the
    // dance's tempo range (plugins/midi/audio/tempo.h, heard_tempo). The beats above follow the
    // dance's range; where that doubles or halves this pulse, the report says so.
    double heard_bpm = 0;

    // The tempo at time 0, in quarter notes per minute.
    double bpm() const { return tempo_map.empty() ? 120.0 : tempo_map.front().bpm; }
    // Time of a fractional 0-based beat index; extrapolates past both ends at the nearest tempo.
    double time_at_beat(double beat) const;
    // Fractional 0-based beat index at a time; the inverse of time_at_beat.
    double beat_at(double time) const;
    // Seconds at a position in quarter notes, and back, through the tempo map (120 bpm when it
    // is empty); extrapolated past both ends at the first and last tempo.
    double time_at_quarter(double quarter) const;
    double quarter_at_time(double time) const;
};

} // namespace duet
