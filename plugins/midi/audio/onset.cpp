// onset.cpp: spectrogram frames -> onset strength, bass flux, chroma.
#include "onset.h"

#include "fft.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

namespace duet::audio {
namespace {

// Compression of the log magnitude: large enough that quiet partials still count.
constexpr double log_gain = 1000.0;

// Removes a centred moving mean of `radius` frames and scales to unit standard deviation.
void high_pass_and_normalize(std::vector<float>& x, int radius) {
    const size_t n = x.size();
    if (n == 0) return;
    std::vector<double> prefix(n + 1, 0.0);
    for (size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + x[i];
    std::vector<double> y(n);
    for (size_t i = 0; i < n; ++i) {
        size_t lo = i >= size_t(radius) ? i - size_t(radius) : 0;
        size_t hi = std::min(n, i + size_t(radius) + 1);
        y[i] = x[i] - (prefix[hi] - prefix[lo]) / double(hi - lo);
    }
    double sum2 = 0;
    for (double v : y) sum2 += v * v;
    double sd = std::sqrt(sum2 / double(n));
    double scale = sd > 1e-12 ? 1.0 / sd : 0.0;
    for (size_t i = 0; i < n; ++i) x[i] = float(y[i] * scale);
}

} // namespace

double OnsetFeatures::time_of(double frame) const {
    // The flux at frame i measures the change from frame i-1 to i: the onset lies half a hop
    // before the centre of frame i.
    return (frame - 0.5) / frame_rate;
}

OnsetFeatures compute_onsets(const std::vector<float>& mono, double sample_rate) {
    OnsetFeatures out;
    out.hop = std::max(1, int(std::lround(sample_rate * 256.0 / 44100.0)));
    int window = 2;
    while (window < sample_rate * 1024.0 / 44100.0 * 0.75) window *= 2;
    out.window = window;
    out.frame_rate = sample_rate / out.hop;

    const Fft fft{static_cast<size_t>(window)};
    std::vector<double> hann(static_cast<size_t>(window));
    double hann_sum = 0;
    for (int i = 0; i < window; ++i) {
        hann[size_t(i)] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * i / window);
        hann_sum += hann[size_t(i)];
    }
    const int bins = window / 2 + 1;
    const double bin_hz = sample_rate / window;
    const int top_bin = std::min(bins, int(16000.0 / bin_hz) + 1);
    const int bass_bin = std::max(2, int(200.0 / bin_hz) + 1);
    const int chroma_lo = std::max(1, int(200.0 / bin_hz));
    const int chroma_hi = std::min(bins, int(2000.0 / bin_hz) + 1);
    std::vector<int> pitch_class(size_t(bins), 0);
    for (int k = chroma_lo; k < chroma_hi; ++k) {
        double midi = 69.0 + 12.0 * std::log2(k * bin_hz / 440.0);
        pitch_class[size_t(k)] = int(((std::lround(midi) % 12) + 12) % 12);
    }

    const size_t frames = mono.size() / size_t(out.hop) + 1;
    out.strength.assign(frames, 0.0f);
    out.bass.assign(frames, 0.0f);
    out.chroma.assign(frames, {});
    out.level_db.assign(frames, -120.0f);
    std::vector<std::complex<double>> buffer(static_cast<size_t>(window));
    std::vector<double> previous(size_t(top_bin), 0.0), current(size_t(top_bin), 0.0);
    for (size_t f = 0; f < frames; ++f) {
        // Window centred on sample f*hop, zeros outside the signal.
        long long start = (long long)(f) * out.hop - window / 2;
        double energy = 0;
        for (int i = 0; i < window; ++i) {
            long long s = start + i;
            double v = (s >= 0 && s < (long long)mono.size()) ? mono[size_t(s)] : 0.0;
            energy += v * v;
            buffer[size_t(i)] = {v * hann[size_t(i)], 0.0};
        }
        out.level_db[f] = float(std::max(-120.0, 10.0 * std::log10(energy / window + 1e-12)));
        fft.forward(buffer);
        double flux = 0, bass_flux = 0;
        auto& chroma = out.chroma[f];
        for (int k = 0; k < top_bin; ++k) {
            double magnitude = std::abs(buffer[size_t(k)]) * 2.0 / hann_sum;
            current[size_t(k)] = std::log1p(log_gain * magnitude);
            double rise = std::max(0.0, current[size_t(k)] - previous[size_t(k)]);
            flux += rise;
            if (k < bass_bin) bass_flux += rise;
            if (k >= chroma_lo && k < chroma_hi) chroma[size_t(pitch_class[size_t(k)])] += float(magnitude);
        }
        if (f > 0) {
            out.strength[f] = float(flux);
            out.bass[f] = float(bass_flux);
        }
        std::swap(previous, current);
    }
    const int radius = int(std::lround(out.frame_rate * 0.5));
    high_pass_and_normalize(out.strength, radius);
    high_pass_and_normalize(out.bass, radius);
    return out;
}

} // namespace duet::audio
