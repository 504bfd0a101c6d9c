// meter.cpp: beat-synchronous bass and harmonic-change features, phase contrasts.
#include "meter.h"

#include <algorithm>
#include <cmath>

namespace duet::audio {
namespace {

void z_score(std::vector<double>& x) {
    if (x.empty()) return;
    double mean = 0, var = 0;
    for (double v : x) mean += v;
    mean /= double(x.size());
    for (double v : x) var += (v - mean) * (v - mean);
    double sd = std::sqrt(var / double(x.size()));
    for (double& v : x) v = sd > 1e-12 ? (v - mean) / sd : 0.0;
}

} // namespace

BeatFeatures beat_features(const OnsetFeatures& features, const std::vector<double>& beats) {
    const size_t n = beats.size(), frames = features.bass.size();
    std::vector<double> bass(n, 0.0), change(n, 0.0);
    std::vector<std::array<double, 12>> chroma(n);
    for (size_t i = 0; i < n; ++i) {
        long long centre = std::llround(beats[i]);
        double peak = -1e9;
        for (long long f = centre - 2; f <= centre + 2; ++f)
            if (f >= 0 && f < (long long)frames) peak = std::max(peak, double(features.bass[size_t(f)]));
        bass[i] = peak > -1e9 ? peak : 0.0;
        // Chroma averaged over this beat's span (to the next beat, or one period for the last).
        long long end = i + 1 < n ? std::llround(beats[i + 1])
                                  : centre + (i > 0 ? centre - std::llround(beats[i - 1]) : 1);
        std::array<double, 12> sum{};
        for (long long f = std::max(0LL, centre); f < std::min(end, (long long)frames); ++f)
            for (int k = 0; k < 12; ++k) sum[size_t(k)] += features.chroma[size_t(f)][size_t(k)];
        chroma[i] = sum;
    }
    for (size_t i = 1; i < n; ++i) {
        double dot = 0, a2 = 0, b2 = 0;
        for (int k = 0; k < 12; ++k) {
            dot += chroma[i - 1][size_t(k)] * chroma[i][size_t(k)];
            a2 += chroma[i - 1][size_t(k)] * chroma[i - 1][size_t(k)];
            b2 += chroma[i][size_t(k)] * chroma[i][size_t(k)];
        }
        change[i] = (a2 > 0 && b2 > 0) ? 1.0 - dot / std::sqrt(a2 * b2) : 0.0;
    }
    z_score(bass);
    z_score(change);
    return {bass, change};
}

namespace {

// Mean of x[i] * x[i + lag] (x is z-scored, so this is the correlation at that lag).
double autocorrelation(const std::vector<double>& x, size_t lag) {
    double sum = 0;
    size_t n = 0;
    for (size_t i = 0; i + lag < x.size(); ++i, ++n) sum += x[i] * x[i + lag];
    return n ? sum / double(n) : 0.0;
}

} // namespace

MeterGuess guess_meter(const OnsetFeatures& features, const std::vector<double>& beat_frames,
                       int beats_per_bar) {
    MeterGuess guess;
    const BeatFeatures bf = beat_features(features, beat_frames);
    // Periodicity of the bar: a pattern that repeats every 3 beats (and 6) or every 4 (and 8).
    for (int m : {2, 3, 4}) {
        double sum = 0;
        for (const auto* x : {&bf.bass, &bf.change})
            sum += autocorrelation(*x, size_t(m)) + autocorrelation(*x, size_t(2 * m));
        guess.periodicity[m] = sum / 2;
    }
    if (beats_per_bar > 0) guess.beats_per_bar = beats_per_bar;
    else guess.beats_per_bar = (guess.periodicity[3] > 0.1 && guess.periodicity[3] > guess.periodicity[4] + 0.1) ? 3 : 4;

    const int m = guess.beats_per_bar;
    const size_t n = bf.bass.size();
    if (n < size_t(4 * m)) return guess;
    // Chords change on the bar line. The bass marks "one" in a waltz, but in salsa and cha-cha
    // it anticipates (the tumbao plays the and-of-2 and 4), so only a waltz counts it.
    std::vector<double> f(n);
    for (size_t i = 0; i < n; ++i) f[i] = bf.change[i] + (m == 3 ? bf.bass[i] : 0.0);
    std::vector<double> mean(size_t(m), 0.0);
    std::vector<size_t> count(size_t(m), 0);
    for (size_t i = 0; i < n; ++i) { mean[i % size_t(m)] += f[i]; ++count[i % size_t(m)]; }
    int phase = 0;
    for (int p = 0; p < m; ++p) {
        mean[size_t(p)] /= double(count[size_t(p)]);
        if (mean[size_t(p)] > mean[size_t(phase)]) phase = p;
    }
    // Known only when that phase has the largest value in 85% of the complete bars: a wrong
    // downbeat misleads the dancers more than bars counted from the first beat.
    size_t bars = 0, wins = 0;
    for (size_t start = 0; start + size_t(m) <= n; start += size_t(m)) {
        ++bars;
        size_t arg = start;
        for (size_t i = start; i < start + size_t(m); ++i)
            if (f[i] > f[arg]) arg = i;
        if (int(arg - start) == phase) ++wins;
    }
    guess.downbeat_share = double(wins) / double(bars);
    if (bars >= 4 && guess.downbeat_share >= 0.85) {
        guess.downbeat = phase;
        guess.downbeat_known = true;
    }
    return guess;
}

} // namespace duet::audio
