// test_midi.h: a tiny standard MIDI file writer and salsa-like test songs with known beats.
//
// The midi plug-in has its own writer, but a plug-in's code cannot be linked here; this one
// writes format 0, 480 ticks per quarter, and computes the true beat times itself.
#pragma once

#include <string>
#include <vector>

namespace duet::test {

struct MidiEvent {
    long long tick = 0;
    std::vector<unsigned char> bytes;  // status + data, or FF type len data for meta events
};

// Format 0, one track, division 480. Events need not be sorted (stable sort by tick).
std::string write_midi(std::vector<MidiEvent> events);

struct TestSong {
    std::string midi;               // the file's bytes
    std::vector<double> beat_times; // true beat times, seconds
    int beats_per_bar = 4;
};

// Tempo of each beat: bpm[i] is the tempo from beat i to beat i+1 (a tempo event per change).
// style "salsa": clave 2-3, campana, congas, guiro, tumbao bass, montuno piano, chords per bar.
// style "salsa_sparse": the same without campana and guiro (nothing marks every beat).
// style "waltz": bass on 1, piano chords on 2 and 3, shaker on every beat, in 3/4.
TestSong make_song(const std::vector<double>& bpm_per_beat, const std::string& style);

// Helpers for bpm_per_beat.
std::vector<double> constant_tempo(double bpm, int beats);
std::vector<double> tempo_jump(double before, double after, int beats_before, int beats_after);
std::vector<double> tempo_ramp(double from, double to, int beats);

} // namespace duet::test
