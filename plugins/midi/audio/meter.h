// meter.h: beats per bar (3 or 4) and the downbeat, guessed from beat-synchronous features.
//
// Two features per beat, each z-scored: the bass-band onset at the beat and the harmonic change
// into the beat (1 - cosine between the chroma of the beat before and of this beat). The meter
// is the period at which they repeat: their autocorrelation at 3 and 6 beats against 4 and 8
// (a waltz repeats every 3, salsa every 4). The downbeat is the phase where chords change
// (plus, in 3/4, where the bass plays); it counts as known only when it wins in 85% of bars.
#pragma once

#include "onset.h"

#include <vector>

namespace duet::audio {

struct MeterGuess {
    int beats_per_bar = 4;
    int downbeat = 0;             // index (0..beats_per_bar-1) of the first beat that starts a bar
    bool downbeat_known = false;  // false: bars are counted from the first beat (downbeat = 0)
    double periodicity[5] = {0, 0, 0, 0, 0};  // feature autocorrelation at m and 2m beats (index m)
    double downbeat_share = 0;    // share of bars where the downbeat phase scored highest
};

// Per beat, z-scored: the bass-band onset at the beat and the harmonic change into it.
struct BeatFeatures {
    std::vector<double> bass, change;
};
BeatFeatures beat_features(const OnsetFeatures& features, const std::vector<double>& beat_frames);

// `beats_per_bar` 0 guesses 3 or 4; any other value is kept and only the downbeat is guessed.
MeterGuess guess_meter(const OnsetFeatures& features, const std::vector<double>& beat_frames,
                       int beats_per_bar);

} // namespace duet::audio
