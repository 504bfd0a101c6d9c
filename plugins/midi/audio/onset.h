// onset.h: the onset strength signal and the per-frame features the tracker reads.
//
// Log-magnitude spectral flux (positive differences of log(1 + g|X|) between frames, summed over
// bins), high-passed by removing a 1 s moving mean and divided by its standard deviation, so that
// the tracker's tightness has the same meaning for every song. A bass-band flux and a chroma
// vector per frame feed the meter and downbeat guess.
#pragma once

#include <array>
#include <vector>

namespace duet::audio {

struct OnsetFeatures {
    double frame_rate = 0;             // frames per second
    int hop = 0;                       // samples between frames
    int window = 0;                    // samples per analysis window (a power of two)
    std::vector<float> strength;       // normalized onset strength, one value per frame
    std::vector<float> bass;           // positive log flux below 200 Hz, normalized the same way
    std::vector<std::array<float, 12>> chroma;  // pitch-class magnitudes 200 Hz - 2 kHz
    std::vector<float> level_db;       // frame RMS in dB re full scale (silence is -120)
    // Seconds of frame i (the centre of its window, corrected for the flux's lead).
    double time_of(double frame) const;
};

// Analyses mono samples at `sample_rate`. The hop is about 5.8 ms (256 samples at 44.1 kHz).
OnsetFeatures compute_onsets(const std::vector<float>& mono, double sample_rate);

} // namespace duet::audio
