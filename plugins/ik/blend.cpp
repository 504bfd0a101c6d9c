// Blend weights (blend.h).
#include "blend.h"

#include <algorithm>
#include <cmath>

namespace duet::ik {

namespace {

double span_weight(const HandSpan& s, double t, double blend) {
    if (!(blend > 0)) return t >= s.start && t < s.end ? 1.0 : 0.0;
    double rise = smoothstep((t - (s.start - blend / 2)) / blend);
    double fall = smoothstep(((s.end + blend / 2) - t) / blend);
    return std::min(rise, fall);
}

} // namespace

double ik_weight(const std::vector<HandSpan>& spans, double t, double blend) {
    const HandSpan* s = span_at(spans, t, blend);
    return s ? span_weight(*s, t, blend) : 0.0;
}

const HandSpan* span_at(const std::vector<HandSpan>& spans, double t, double blend) {
    const HandSpan* best = nullptr;
    double best_w = 0;
    // Only spans within half a window of t can weigh anything.
    double reach = std::max(blend, 0.0) / 2;
    auto first = std::lower_bound(spans.begin(), spans.end(), t - reach,
                                  [](const HandSpan& s, double x) { return s.end + 1e-12 < x; });
    for (auto it = first; it != spans.end() && it->start - reach <= t; ++it) {
        double w = span_weight(*it, t, blend);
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
