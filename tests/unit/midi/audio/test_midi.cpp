// test_midi.cpp: SMF bytes and the test songs' patterns.
#include "test_midi.h"

#include <algorithm>
#include <cmath>

namespace duet::test {
namespace {

constexpr int ppq = 480;

void put_vlq(std::string& out, unsigned long value) {
    unsigned char bytes[5];
    int n = 0;
    do { bytes[n++] = (unsigned char)(value & 0x7F); value >>= 7; } while (value && n < 5);
    for (int i = n - 1; i >= 0; --i) out.push_back(char(bytes[i] | (i ? 0x80 : 0)));
}

void put_be(std::string& out, unsigned long value, int bytes) {
    for (int i = bytes - 1; i >= 0; --i) out.push_back(char((value >> (8 * i)) & 0xFF));
}

struct Builder {
    std::vector<MidiEvent> events;
    void note(long long tick, int length, int channel, int key, int velocity) {
        events.push_back({tick, {(unsigned char)(0x90 | channel), (unsigned char)key, (unsigned char)velocity}});
        events.push_back({tick + length, {(unsigned char)(0x80 | channel), (unsigned char)key, 0}});
    }
    void program(int channel, int number) {
        events.push_back({0, {(unsigned char)(0xC0 | channel), (unsigned char)number}});
    }
    void tempo(long long tick, double bpm) {
        unsigned long us = (unsigned long)std::lround(60e6 / bpm);
        events.push_back({tick, {0xFF, 0x51, 3, (unsigned char)(us >> 16), (unsigned char)(us >> 8), (unsigned char)us}});
    }
};

// Chord roots per bar (C minor i - iv - V7 - i), as MIDI keys.
const int roots[4] = {48, 53, 55, 48};
// Thirds and fifths above the root for each bar's chord (minor, minor, major, minor).
const int thirds[4] = {3, 3, 4, 3};

} // namespace

std::string write_midi(std::vector<MidiEvent> events) {
    std::stable_sort(events.begin(), events.end(),
                     [](const MidiEvent& a, const MidiEvent& b) { return a.tick < b.tick; });
    std::string track;
    long long last = 0;
    for (const auto& e : events) {
        put_vlq(track, (unsigned long)(e.tick - last));
        last = e.tick;
        track.append(e.bytes.begin(), e.bytes.end());
    }
    put_vlq(track, 0);
    track += std::string("\xFF\x2F\x00", 3);
    std::string out = "MThd";
    put_be(out, 6, 4);
    put_be(out, 0, 2);
    put_be(out, 1, 2);
    put_be(out, ppq, 2);
    out += "MTrk";
    put_be(out, track.size(), 4);
    return out + track;
}

std::vector<double> constant_tempo(double bpm, int beats) { return std::vector<double>(size_t(beats), bpm); }

std::vector<double> tempo_jump(double before, double after, int beats_before, int beats_after) {
    std::vector<double> v(size_t(beats_before), before);
    v.insert(v.end(), size_t(beats_after), after);
    return v;
}

std::vector<double> tempo_ramp(double from, double to, int beats) {
    std::vector<double> v;
    for (int i = 0; i < beats; ++i) v.push_back(from + (to - from) * i / std::max(1, beats - 1));
    return v;
}

TestSong make_song(const std::vector<double>& bpm_per_beat, const std::string& style) {
    TestSong song;
    const bool waltz = style == "waltz", sparse = style == "salsa_sparse";
    song.beats_per_bar = waltz ? 3 : 4;
    Builder b;
    double time = 0;
    for (size_t i = 0; i < bpm_per_beat.size(); ++i) {
        if (i == 0 || bpm_per_beat[i] != bpm_per_beat[i - 1]) b.tempo((long long)i * ppq, bpm_per_beat[i]);
        song.beat_times.push_back(time);
        time += 60.0 / bpm_per_beat[i];
    }
    const int drums = 9, bass = 0, piano = 1;
    b.program(bass, 33);   // electric bass (finger)
    b.program(piano, 0);   // acoustic grand
    const long long eighth = ppq / 2;
    const int beats = int(bpm_per_beat.size());
    const int per_bar = song.beats_per_bar;
    for (int bar = 0; bar * per_bar < beats; ++bar) {
        const long long start = (long long)bar * per_bar * ppq;
        const int chord = bar % 4;
        const int root = roots[chord], third = thirds[chord];
        if (waltz) {
            b.note(start, ppq, bass, root - 12, 110);
            for (int k = 1; k < 3 && bar * 3 + k < beats; ++k)
                for (int key : {root + 12, root + 12 + third, root + 19}) b.note(start + k * ppq, ppq / 2, piano, key, 80);
            for (int k = 0; k < 3 && bar * 3 + k < beats; ++k) b.note(start + k * ppq, 60, drums, 70, k == 0 ? 90 : 60);
            continue;
        }
        // Son clave 2-3 over two bars: (2, 3) then (1, and-of-2, 4), in beats.
        const double clave_a[] = {1, 2}, clave_b[] = {0, 1.5, 3};
        if (bar % 2 == 0) for (double p : clave_a) b.note(start + (long long)(p * ppq), 60, drums, 75, 100);
        else for (double p : clave_b) b.note(start + (long long)(p * ppq), 60, drums, 75, 100);
        if (!sparse) {
            for (int k = 0; k < 4; ++k) b.note(start + k * ppq, 60, drums, 56, k == 0 ? 95 : 75);  // campana
            for (int e = 0; e < 8; ++e) b.note(start + e * eighth, 50, drums, 73, 45);            // guiro
        }
        b.note(start + 1 * ppq, 60, drums, 62, 90);         // conga slap on 2
        b.note(start + 3 * ppq, 60, drums, 63, 95);         // open tones on 4 and 4-and
        b.note(start + 3 * ppq + eighth, 60, drums, 64, 95);
        // Tumbao bass: the and-of-2 (anticipating) and beat 4.
        b.note(start + 1 * ppq + eighth, ppq + eighth, bass, root - 12, 110);
        b.note(start + 3 * ppq, ppq, bass, root - 5, 105);
        // Montuno: chord tones on a syncopated eighth pattern.
        const int montuno[] = {0, 1, 3, 4, 6};
        for (int k = 0; k < 5; ++k) {
            int key = root + 12 + (k % 2 ? third : (k % 3 ? 7 : 12));
            b.note(start + montuno[k] * eighth, eighth, piano, key, 85);
        }
    }
    // Cut everything at the last beat's end so the song's length is the beats'.
    const long long end_tick = (long long)beats * ppq;
    std::vector<MidiEvent> kept;
    for (auto& e : b.events)
        if (e.tick < end_tick || (e.bytes[0] & 0xF0) == 0x80) kept.push_back(e);
    for (auto& e : kept) e.tick = std::min(e.tick, end_tick);
    song.midi = write_midi(kept);
    return song;
}

} // namespace duet::test
