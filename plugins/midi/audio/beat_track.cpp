// beat_track.cpp: the Ellis dynamic programme and the peak refinement.
#include "beat_track.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace duet::audio {
namespace {

// Moves a beat to the strongest onset within `reach` frames, refined by a parabola through the
// peak and its neighbours. Keeps the beat where it is when no peak stands out there.
double refine_beat(const std::vector<float>& onset, size_t frame, int reach) {
    const size_t n = onset.size();
    size_t best = frame;
    for (int d = -reach; d <= reach; ++d) {
        long long f = (long long)frame + d;
        if (f <= 0 || f + 1 >= (long long)n) continue;
        if (onset[size_t(f)] > onset[best]) best = size_t(f);
    }
    if (best == 0 || best + 1 >= n || onset[best] <= 0) return double(frame);
    double a = onset[best - 1], b = onset[best], c = onset[best + 1];
    double denom = a - 2 * b + c;
    double offset = denom < 0 ? 0.5 * (a - c) / denom : 0.0;
    return double(best) + std::clamp(offset, -0.5, 0.5);
}

} // namespace

std::vector<double> track_beats(const std::vector<float>& onset, const std::vector<double>& period,
                                const BeatTrackOptions& options) {
    const size_t n = std::min(onset.size(), period.size());
    std::vector<double> score(n, 0.0);
    std::vector<long long> back(n, -1);
    for (size_t t = 0; t < n; ++t) {
        const double p = period[t];
        const long long lo = std::max<long long>(1, (long long)std::floor(p * 0.67));
        const long long hi = (long long)std::ceil(p * 1.5);
        double best = -std::numeric_limits<double>::infinity();
        long long arg = -1;
        for (long long tau = lo; tau <= hi && tau <= (long long)t; ++tau) {
            double l = std::log(double(tau) / p);
            double v = score[t - size_t(tau)] - options.tightness * l * l;
            if (v > best) { best = v; arg = (long long)t - tau; }
        }
        // A chain may start anywhere: a predecessor only counts when it helps.
        if (arg >= 0 && best > 0) {
            score[t] = onset[t] + best;
            back[t] = arg;
        } else {
            score[t] = onset[t];
        }
    }
    std::vector<double> beats;
    if (n == 0) return beats;
    size_t end = size_t(std::max_element(score.begin(), score.end()) - score.begin());
    for (long long f = (long long)end; f >= 0; f = back[size_t(f)]) beats.push_back(double(f));
    std::reverse(beats.begin(), beats.end());
    if (options.refine)
        for (double& b : beats) b = refine_beat(onset, size_t(b), 2);
    return beats;
}

} // namespace duet::audio
