// beat_track.h: beat times by dynamic programming (Ellis 2007), with a period that varies.
//
//   score(t) = onset(t) + max over tau of [ score(t - tau) - tightness * log^2(tau / period(t)) ]
//
// tau ranges over [0.67, 1.5] x period(t); the best chain is backtracked from the frame with the
// highest score. Each beat is then moved to the onset peak within 2 frames, to sub-frame precision.
#pragma once

#include <vector>

namespace duet::audio {

struct BeatTrackOptions {
    double tightness = 100;  // how strongly beats keep to the period (Ellis' alpha)
    bool refine = true;      // move each beat to the nearby onset peak
};

// Beat positions in (fractional) frames, in increasing order. `period` has one entry per frame.
std::vector<double> track_beats(const std::vector<float>& onset, const std::vector<double>& period,
                                const BeatTrackOptions& options);

} // namespace duet::audio
