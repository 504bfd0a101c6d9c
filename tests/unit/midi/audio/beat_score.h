// beat_score.h: scoring tracked beats against true ones (the MIREX convention).
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace duet::test {

struct BeatScore {
    double f_measure = 0;
    double mean_error_s = 0;  // mean |estimate - truth| over matched beats
    size_t matched = 0, reference = 0, estimated = 0;
};

// One-to-one matching within +-window, both lists trimmed to times >= skip_s.
inline BeatScore score_beats(const std::vector<double>& truth, const std::vector<double>& estimate,
                             double window = 0.070, double skip_s = 5.0) {
    std::vector<double> ref, est;
    for (double t : truth) if (t >= skip_s) ref.push_back(t);
    for (double t : estimate) if (t >= skip_s) est.push_back(t);
    BeatScore s;
    s.reference = ref.size();
    s.estimated = est.size();
    std::vector<bool> used(est.size(), false);
    double error = 0;
    for (double r : ref) {
        size_t best = est.size();
        for (size_t j = 0; j < est.size(); ++j)
            if (!used[j] && std::abs(est[j] - r) <= window && (best == est.size() || std::abs(est[j] - r) < std::abs(est[best] - r)))
                best = j;
        if (best == est.size()) continue;
        used[best] = true;
        ++s.matched;
        error += std::abs(est[best] - r);
    }
    if (s.matched > 0) {
        double precision = double(s.matched) / double(s.estimated);
        double recall = double(s.matched) / double(s.reference);
        s.f_measure = 2 * precision * recall / (precision + recall);
        s.mean_error_s = error / double(s.matched);
    }
    return s;
}

} // namespace duet::test
