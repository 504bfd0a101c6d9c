// tempo.cpp: tempogram by comb-filtered autocorrelation, prior weighting, Viterbi path.
#include "tempo.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace duet::audio {

double TempoPrior::weight(double bpm) const {
    if (bpm >= min_bpm && bpm <= max_bpm) return 1.0;
    double octaves = bpm < min_bpm ? std::log2(min_bpm / bpm) : std::log2(bpm / max_bpm);
    return std::exp(-0.5 * (octaves / sigma_octaves) * (octaves / sigma_octaves));
}

std::vector<double> candidate_bpms(const TempoPrior& prior) {
    // Half an octave beyond the range on each side: further out the prior is nil.
    const double lo = std::max(20.0, prior.min_bpm / std::sqrt(2.0));
    const double hi = std::min(1000.0, prior.max_bpm * std::sqrt(2.0));
    std::vector<double> bpms;
    for (double b = lo; b <= hi; b *= 1.005) bpms.push_back(b);
    return bpms;
}

std::vector<double> comb_scores(const std::vector<float>& onset, double frame_rate, size_t begin,
                                size_t end, const std::vector<double>& bpms) {
    constexpr int harmonics = 4;
    end = std::min(end, onset.size());
    std::vector<double> scores(bpms.size(), 0.0);
    if (begin >= end || bpms.empty()) return scores;
    const double longest = 60.0 * frame_rate / bpms.front() * harmonics;
    const size_t max_lag = std::min(end - begin - 1, size_t(std::ceil(longest)) + 1);
    std::vector<double> acf(max_lag + 1, 0.0);
    for (size_t lag = 0; lag <= max_lag; ++lag) {
        double sum = 0;
        for (size_t i = begin; i + lag < end; ++i) sum += double(onset[i]) * onset[i + lag];
        acf[lag] = sum;
    }
    if (acf[0] <= 0) return scores;
    auto acf_at = [&](double lag) {
        size_t i = size_t(lag);
        if (i + 1 > max_lag) return 0.0;
        double frac = lag - double(i);
        return (acf[i] * (1 - frac) + acf[i + 1] * frac) / acf[0];
    };
    for (size_t b = 0; b < bpms.size(); ++b) {
        double period = 60.0 * frame_rate / bpms[b];
        double sum = 0;
        for (int k = 1; k <= harmonics; ++k) sum += acf_at(period * k);
        scores[b] = sum / harmonics;
    }
    return scores;
}

double heard_tempo(const std::vector<float>& onset, double frame_rate) {
    TempoPrior neutral;
    neutral.min_bpm = neutral.max_bpm = 120;
    neutral.sigma_octaves = 1.0;
    std::vector<double> bpms;
    for (double b = 40; b <= 320; b *= 1.005) bpms.push_back(b);

    // A bounded number of windows: the cost does not grow with the song.
    constexpr size_t max_windows = 24;
    const size_t n = onset.size();
    const size_t window = std::min(n, size_t(std::max(1.0, 8.0 * frame_rate)));
    const size_t windows = std::clamp<size_t>(window ? n / window : 0, 1, max_windows);
    std::vector<double> total(bpms.size(), 0.0);
    for (size_t w = 0; w < windows; ++w) {
        const size_t begin = windows > 1 ? (n - window) * w / (windows - 1) : 0;
        const std::vector<double> s = comb_scores(onset, frame_rate, begin, begin + window, bpms);
        for (size_t b = 0; b < bpms.size(); ++b) total[b] += s[b];
    }
    double best = 0, best_bpm = 0;
    for (size_t b = 0; b < bpms.size(); ++b) {
        const double score = total[b] * neutral.weight(bpms[b]);
        if (score > best) best = score, best_bpm = bpms[b];
    }
    return best_bpm;
}

TempoEstimate estimate_tempo(const std::vector<float>& onset, double frame_rate,
                             const TempoPrior& prior, const TempoTrackOptions& options) {
    TempoEstimate out;
    const std::vector<double> bpms = candidate_bpms(prior);
    const size_t n = onset.size();
    const size_t half_window = size_t(std::max(1.0, options.window_s * frame_rate / 2));
    const size_t hop = size_t(std::max(1.0, options.hop_s * frame_rate));

    // Observations: prior-weighted comb scores per window, scaled to a maximum of 1.
    std::vector<std::vector<double>> obs;
    std::vector<double> centres;
    for (size_t centre = std::min(half_window, n / 2);; centre += hop) {
        size_t begin = centre >= half_window ? centre - half_window : 0;
        size_t end = std::min(n, centre + half_window);
        std::vector<double> s = comb_scores(onset, frame_rate, begin, end, bpms);
        double best = 0;
        for (size_t b = 0; b < bpms.size(); ++b) {
            s[b] = std::max(0.0, s[b]) * prior.weight(bpms[b]);
            best = std::max(best, s[b]);
        }
        for (double& v : s) v = best > 0 ? v / best : 0.0;
        obs.push_back(std::move(s));
        centres.push_back(double(centre));
        if (centre + half_window >= n) break;
    }

    const size_t windows = obs.size(), states = bpms.size();
    std::vector<size_t> path(windows, 0);
    if (!options.follow_changes) {
        std::vector<double> total(states, 0.0);
        for (const auto& s : obs)
            for (size_t b = 0; b < states; ++b) total[b] += s[b];
        size_t best = 0;
        for (size_t b = 0; b < states; ++b)
            if (total[b] > total[best]) best = b;
        std::fill(path.begin(), path.end(), best);
    } else {
        // Viterbi, maximizing sum(obs) - change_per_octave * sum|log2 ratio|.
        const double step_cost = options.change_per_octave * std::log2(1.005);
        std::vector<double> score = obs[0], next(states);
        std::vector<std::vector<unsigned short>> back(windows, std::vector<unsigned short>(states, 0));
        for (size_t w = 1; w < windows; ++w) {
            for (size_t b = 0; b < states; ++b) {
                double best = -std::numeric_limits<double>::infinity();
                size_t arg = b;
                for (size_t a = 0; a < states; ++a) {
                    double v = score[a] - step_cost * double(a > b ? a - b : b - a);
                    if (v > best) { best = v; arg = a; }
                }
                next[b] = best + obs[w][b];
                back[w][b] = (unsigned short)arg;
            }
            std::swap(score, next);
        }
        size_t best = 0;
        for (size_t b = 0; b < states; ++b)
            if (score[b] > score[best]) best = b;
        for (size_t w = windows; w-- > 0;) {
            path[w] = best;
            best = back[w][best];
        }
    }

    for (size_t w = 0; w < windows; ++w) {
        out.window_bpm.push_back(bpms[path[w]]);
        out.window_frame.push_back(centres[w]);
    }
    // Per-frame period, linear between window centres, constant beyond the ends.
    out.period.resize(n);
    size_t w = 0;
    for (size_t f = 0; f < n; ++f) {
        while (w + 1 < windows && out.window_frame[w + 1] <= double(f)) ++w;
        double p0 = 60.0 * frame_rate / out.window_bpm[w];
        if (w + 1 < windows && double(f) >= out.window_frame[w]) {
            double p1 = 60.0 * frame_rate / out.window_bpm[w + 1];
            double t = (double(f) - out.window_frame[w]) / (out.window_frame[w + 1] - out.window_frame[w]);
            out.period[f] = p0 + (p1 - p0) * t;
        } else {
            out.period[f] = p0;
        }
    }
    return out;
}

} // namespace duet::audio
