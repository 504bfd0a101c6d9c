// song.cpp: moving between beats, quarter notes and seconds on a duet::Song.
//
// Two ways to place a fractional beat. A MIDI song knows where each beat is in quarter notes,
// so a point between two beats is found in quarter notes and turned into seconds through the
// tempo map: exact even when the tempo changes inside the beat. A song from audio only knows
// beat times, so a point between two beats is linear in time. The choice is made per pair of
// beats: the musical way wherever the pair's quarter positions increase.
#include "duet/song.h"

#include <algorithm>
#include <cmath>

namespace duet {

namespace {

// The tempo entry in force at a quarter position (the first one before the map starts).
const TempoChange& tempo_at_quarter(const std::vector<TempoChange>& map, double quarter) {
    auto it = std::upper_bound(map.begin(), map.end(), quarter,
                               [](double q, const TempoChange& t) { return q < t.quarter; });
    return it == map.begin() ? map.front() : *(it - 1);
}

const TempoChange& tempo_at_time(const std::vector<TempoChange>& map, double time) {
    auto it = std::upper_bound(map.begin(), map.end(), time,
                               [](double t, const TempoChange& c) { return t < c.time; });
    return it == map.begin() ? map.front() : *(it - 1);
}

// Index i of the pair (i, i+1) of beats used for a time: the last beat at or before it,
// clamped so that both beats exist. Needs at least two beats.
size_t pair_at_time(const std::vector<Beat>& beats, double time) {
    auto it = std::upper_bound(beats.begin(), beats.end(), time,
                               [](double t, const Beat& b) { return t < b.time; });
    size_t i = it == beats.begin() ? 0 : size_t(it - beats.begin()) - 1;
    return std::min(i, beats.size() - 2);
}

bool musical_pair(const Beat& a, const Beat& b) { return b.quarter > a.quarter; }

} // namespace

double Song::time_at_quarter(double quarter) const {
    if (tempo_map.empty()) return quarter * 0.5;
    const TempoChange& t = tempo_at_quarter(tempo_map, quarter);
    return t.time + (quarter - t.quarter) * double(t.us_per_quarter) / 1e6;
}

double Song::quarter_at_time(double time) const {
    if (tempo_map.empty()) return time * 2.0;
    const TempoChange& t = tempo_at_time(tempo_map, time);
    return t.quarter + (time - t.time) * 1e6 / double(t.us_per_quarter);
}

double Song::time_at_beat(double beat) const {
    const size_t n = beats.size();
    if (n == 0) return time_at_quarter(beat);  // no grid: a beat is a quarter note
    if (n == 1) return time_at_quarter(quarter_at_time(beats[0].time) + beat);
    double whole = std::floor(beat);
    size_t i = whole <= 0 ? 0 : std::min(size_t(whole), n - 2);
    double f = beat - double(i);  // below 0 or above 1 past the ends: extrapolation
    const Beat& a = beats[i];
    const Beat& b = beats[i + 1];
    if (musical_pair(a, b)) return time_at_quarter(a.quarter + f * (b.quarter - a.quarter));
    return a.time + f * (b.time - a.time);
}

double Song::beat_at(double time) const {
    const size_t n = beats.size();
    if (n == 0) return quarter_at_time(time);
    if (n == 1) return quarter_at_time(time) - quarter_at_time(beats[0].time);
    size_t i = pair_at_time(beats, time);
    const Beat& a = beats[i];
    const Beat& b = beats[i + 1];
    if (musical_pair(a, b)) return double(i) + (quarter_at_time(time) - a.quarter) / (b.quarter - a.quarter);
    double span = b.time - a.time;
    if (span <= 0) return double(i);
    return double(i) + (time - a.time) / span;
}

} // namespace duet
