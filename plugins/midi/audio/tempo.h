// tempo.h: the beat period over time, from the onset strength's autocorrelation and a tempo prior.
//
// A tempogram: for windows every `hop_s` seconds, each candidate tempo is scored by a comb over
// the windowed autocorrelation (lags of 1-4 periods) and weighted by the dance's prior. The prior
// is flat inside [min_bpm, max_bpm] and falls off as a Gaussian in octaves outside; since the
// range spans less than an octave, only one of a tempo, its half and its double sits inside it,
// which settles the half/double confusion. A Viterbi path through the tempogram, charged for
// every octave of change, follows jumps and ramps without flickering between candidates.
#pragma once

#include <cstddef>
#include <vector>

namespace duet::audio {

struct TempoPrior {
    double min_bpm = 150;
    double max_bpm = 220;
    double sigma_octaves = 0.15;  // fall-off outside the range
    double weight(double bpm) const;
};

struct TempoTrackOptions {
    double window_s = 6.0;          // autocorrelation window
    double hop_s = 0.5;             // between windows
    double change_per_octave = 8.0; // Viterbi cost of changing tempo, per octave
    bool follow_changes = true;     // false: one tempo for the whole song
};

struct TempoEstimate {
    std::vector<double> window_bpm;    // the tempo path, one per window
    std::vector<double> window_frame;  // centre frame of each window
    std::vector<double> period;        // beat period in frames, for every onset frame
};

// The candidate tempi the tempogram scores (log-spaced, 0.5% apart).
std::vector<double> candidate_bpms(const TempoPrior& prior);

// Comb score of each candidate tempo on frames [begin, end) of `onset`, before the prior.
std::vector<double> comb_scores(const std::vector<float>& onset, double frame_rate, size_t begin,
                                size_t end, const std::vector<double>& bpms);

// The one tempo a listener without a dance in mind would tap to: the comb scores of up to 24
// windows spread over the song, summed, under the log-normal prior beat trackers commonly start
// from (120 bpm, one octave either way), over 40-320 bpm. 0 when the onsets are silent. The
// report compares it with the tempo danced to, to say when the dance's range made the tracker
// count at half or double the song's own pulse.
double heard_tempo(const std::vector<float>& onset, double frame_rate);

TempoEstimate estimate_tempo(const std::vector<float>& onset, double frame_rate,
                             const TempoPrior& prior, const TempoTrackOptions& options);

} // namespace duet::audio
