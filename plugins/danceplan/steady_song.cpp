// steady_song.cpp: a steady in-memory song.
#include "steady_song.h"

namespace duet::danceplan {

Song steady_song(double bpm, int beats, int beats_per_bar) {
    Song s;
    s.source = "memory";
    double spb = 60.0 / bpm;
    s.tempo_map.push_back(TempoChange{0, 0.0, bpm, (long long)(60e6 / bpm + 0.5), 0.0});
    s.meters.push_back(Meter{0, 0.0, beats_per_bar, 4});
    s.beats.reserve(size_t(beats > 0 ? beats : 0));
    for (int i = 0; i < beats; ++i) {
        Beat b;
        b.time = i * spb;
        b.tick = (long long)i * s.ppq;
        b.bar = i / beats_per_bar + 1;
        b.beat = i % beats_per_bar + 1;
        b.quarter = i;
        s.beats.push_back(b);
        if (b.beat == 1) s.bars.push_back(Bar{b.time, b.bar, beats_per_bar});
    }
    s.duration = beats * spb;
    return s;
}

} // namespace duet::danceplan
