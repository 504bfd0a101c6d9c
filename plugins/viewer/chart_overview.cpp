// chart_overview.cpp: runs of beats to blocks, blocks to rows.
#include "chart_overview.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace duet::viewer {

namespace {

constexpr Rgba kInk{40, 40, 48, 255};
constexpr int kLeft = 70, kWidth = 1500, kTitleH = 30;
constexpr int kSectionH = 16, kLaneH = 16, kRowGap = 14;
constexpr int kRowH = kSectionH + 2 * kLaneH + kRowGap;
constexpr float kBeatW = float(kWidth - kLeft - 10) / kOverviewBeatsPerRow;

// The i-th of n colours, hues spread evenly round the wheel so neighbours in the legend differ.
Rgba colour_of(size_t i, size_t n) {
    double hue = 6.0 * double(i) / double(std::max<size_t>(1, n)), s = 0.55, v = 0.85, c = v * s;
    double x = c * (1 - std::fabs(std::fmod(hue, 2.0) - 1)), m = v - c;
    double r = 0, g = 0, b = 0;
    switch (int(hue)) {
    case 0: r = c, g = x; break;
    case 1: r = x, g = c; break;
    case 2: g = c, b = x; break;
    case 3: g = x, b = c; break;
    case 4: r = x, b = c; break;
    default: r = c, b = x;
    }
    auto byte = [&](double u) { return uint8_t(std::lround((u + m) * 255)); };
    return {byte(r), byte(g), byte(b), 255};
}

// Consecutive beats of one move: [first, last] song beats (0-based, inclusive).
struct Run {
    int first, last;
    std::string move;
};

std::vector<Run> runs(const DancePlan& plan, bool leader) {
    std::vector<Run> out;
    for (const PlanBeat& b : plan.beats) {
        const auto& step = leader ? b.leader : b.partner;
        if (!step) continue;
        bool joins = !out.empty() && out.back().move == step->move && step->beat_in_move != 0;
        if (joins) out.back().last = b.song_beat;
        else out.push_back({b.song_beat, b.song_beat, step->move});
    }
    return out;
}

float row_top(int row) { return float(kTitleH + row * kRowH); }

// A block from song beat `first` to `last` (0-based, inclusive) at `y` within each row, split at rows.
void block(Drawing& d, int first, int last, float y, float h, Rgba fill, const std::string& css, const std::string& label = "") {
    for (int b = first; b <= last;) {
        int row = b / kOverviewBeatsPerRow, row_end = std::min(last, (row + 1) * kOverviewBeatsPerRow - 1);
        float x0 = kLeft + float(b % kOverviewBeatsPerRow) * kBeatW, x1 = x0 + float(row_end - b + 1) * kBeatW;
        float top = row_top(row) + y;
        d.polygon({{x0, top}, {x1, top}, {x1, top + h}, {x0, top + h}}, fill, {255, 255, 255, 255}, 0.5f, css);
        if (!label.empty() && x1 - x0 > 8.0f * float(label.size()) + 6) d.text({x0 + 3, top + h - 4}, label, kInk);
        b = row_end + 1;
    }
}

} // namespace

Drawing overview_drawing(const DancePlan& plan, const std::vector<Section>& sections) {
    int beats = plan.beats.empty() ? 1 : std::max(1, plan.beats.back().song_beat + 1);
    for (const Section& s : sections) beats = std::max(beats, int(s.beat) + 1);
    int rows = (beats + kOverviewBeatsPerRow - 1) / kOverviewBeatsPerRow;
    std::vector<Run> leader = runs(plan, true), partner = runs(plan, false);
    // Every move of either dancer, in name order, with its colour.
    std::map<std::string, Rgba> legend;
    for (const auto* rs : {&leader, &partner})
        for (const Run& r : *rs) legend.emplace(r.move, Rgba{});
    size_t k = 0;
    for (auto& [move, c] : legend) c = colour_of(k++, legend.size());
    const int legend_columns = 6, legend_rows = int((legend.size() + legend_columns - 1) / legend_columns);

    Drawing d;
    d.width = kWidth;
    d.height = kTitleH + rows * kRowH + 10 + legend_rows * 20 + 10;
    char title[200];
    std::snprintf(title, sizeof title, "danceplan overview: %d moves, %d beats, %.0f bpm; %d beats a row; rows: sections, leader, partner",
                  plan.moves, plan.song_beats(), plan.beats_per_second * 60, kOverviewBeatsPerRow);
    d.text({10, 20}, title, kInk, 13, false, "title");
    for (int row = 0; row < rows; ++row)
        d.text({6, row_top(row) + kSectionH + kLaneH - 3}, std::to_string(row * kOverviewBeatsPerRow + 1), kInk, 13, false, "row");
    for (size_t i = 0; i < sections.size(); ++i) {
        int first = int(std::floor(sections[i].beat));
        int last = i + 1 < sections.size() ? int(std::floor(sections[i + 1].beat)) - 1 : beats - 1;
        if (last < first) continue;
        Rgba grey = i % 2 ? Rgba{215, 215, 222, 255} : Rgba{235, 235, 240, 255};
        block(d, first, last, 0, kSectionH - 2, grey, "section", sections[i].name);
    }
    for (const Run& r : leader) block(d, r.first, r.last, kSectionH, kLaneH - 1, legend[r.move], "leader");
    for (const Run& r : partner) block(d, r.first, r.last, kSectionH + kLaneH, kLaneH - 1, legend[r.move], "partner");
    k = 0;
    for (const auto& [move, c] : legend) {
        float x = 10 + float(k % legend_columns) * 245, y = float(kTitleH + rows * kRowH + 10 + int(k / legend_columns) * 20);
        d.polygon({{x, y}, {x + 12, y}, {x + 12, y + 12}, {x, y + 12}}, c);
        d.text({x + 16, y + 11}, move.size() > 26 ? move.substr(0, 26) : move, kInk, 13, false, "legend");
        ++k;
    }
    return d;
}

} // namespace duet::viewer
