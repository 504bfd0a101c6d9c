// Blend weights (blend.h).
#include "blend.h"

#include <algorithm>
#include <cmath>

namespace duet::ik {

namespace {

// Whether two spans touch with a different target or grip: the hold changes there, so the hand
// lets go and takes the new hold instead of jumping from one contact to the other.
bool regrip(const HandSpan& a, const HandSpan& b) {
    return std::abs(a.end - b.start) < 1e-9 && (a.target != b.target || a.grip != b.grip);
}

// A span's weight: a smoothstep over `blend` centred on each end, or, at a change of hold, over
// the `blend` before its end (let go by the switch) and after its start (take the new hold).
double span_weight(const HandSpan& s, double t, double blend, bool regrip_before, bool regrip_after) {
    if (!(blend > 0)) return t >= s.start && t < s.end ? 1.0 : 0.0;
    double rise = smoothstep((t - (regrip_before ? s.start : s.start - blend / 2)) / blend);
    double fall = smoothstep(((regrip_after ? s.end : s.end + blend / 2) - t) / blend);
    return std::min(rise, fall);
}

// The span at index i of `spans`, weighed with its neighbours.
double weight_at(const std::vector<HandSpan>& spans, size_t i, double t, double blend) {
    const bool before = i > 0 && regrip(spans[i - 1], spans[i]);
    const bool after = i + 1 < spans.size() && regrip(spans[i], spans[i + 1]);
    return span_weight(spans[i], t, blend, before, after);
}

} // namespace

double ik_weight(const std::vector<HandSpan>& spans, double t, double blend) {
    const HandSpan* s = span_at(spans, t, blend);
    return s ? weight_at(spans, size_t(s - spans.data()), t, blend) : 0.0;
}

const HandSpan* span_at(const std::vector<HandSpan>& spans, double t, double blend) {
    const HandSpan* best = nullptr;
    double best_w = 0;
    // Only spans within half a window of t can weigh anything.
    double reach = std::max(blend, 0.0) / 2;
    auto first = std::lower_bound(spans.begin(), spans.end(), t - reach,
                                  [](const HandSpan& s, double x) { return s.end + 1e-12 < x; });
    for (auto it = first; it != spans.end() && it->start - reach <= t; ++it) {
        double w = weight_at(spans, size_t(it - spans.begin()), t, blend);
        if (w > best_w) best = &*it, best_w = w;
    }
    return best;
}

void add_span(std::vector<HandSpan>& spans, double start, double end, const std::string& target, Grip grip) {
    if (!(end > start)) return;
    if (!spans.empty() && spans.back().target == target && spans.back().grip == grip &&
        std::abs(spans.back().end - start) < 1e-9) {
        spans.back().end = end;
        return;
    }
    spans.push_back({start, end, target, grip});
}

std::vector<double> switch_times(const std::vector<HandSpan>& spans) {
    std::vector<double> out;
    for (size_t i = 0; i < spans.size(); ++i) {
        // A change of target or grip between touching spans is a switch too (the target jumps).
        if (i == 0 || std::abs(spans[i - 1].end - spans[i].start) > 1e-9 || spans[i - 1].target != spans[i].target ||
            spans[i - 1].grip != spans[i].grip)
            out.push_back(spans[i].start);
        if (i + 1 == spans.size() || std::abs(spans[i + 1].start - spans[i].end) > 1e-9) out.push_back(spans[i].end);
    }
    return out;
}

} // namespace duet::ik
