// chart.cpp: laying out the chart's panels.
#include "chart.h"

#include "duet/text.h"

#include "chart_overview.h"
#include "label_spots.h"

#include "duet/error.h"
#include "duet/files.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace duet::viewer {

namespace {

constexpr Rgba kLeader{41, 97, 235, 255};
constexpr Rgba kPartner{235, 61, 51, 255};
constexpr Rgba kInk{40, 40, 48, 255};
constexpr Rgba kFaint{120, 120, 130, 255};

Rgba of(Dancer d, uint8_t alpha = 255) {
    Rgba c = d == Dancer::Leader ? kLeader : kPartner;
    c.a = alpha;
    return c;
}

// One panel: the beats of one leader move (and whatever the partner does meanwhile).
struct Group {
    int first = 0, last = 0;  // 0-based song beats (the heading shows DanceBeats: + 1)
    std::string leader, partner;
    std::vector<const Footprint*> steps;
    std::vector<Footprint> stance;  // where each dancer's feet were when the move began
};

std::vector<Group> group_beats(const DancePlan& plan, const Footprints& prints) {
    std::vector<Group> groups;
    for (const PlanBeat& b : plan.beats) {
        bool starts = groups.empty();
        if (b.leader && !groups.empty())
            starts = b.leader->beat_in_move == 0 || b.leader->move != groups.back().leader;
        if (starts) {
            groups.push_back({});
            groups.back().first = b.song_beat;
            if (b.leader) groups.back().leader = b.leader->move;
        }
        Group& g = groups.back();
        g.last = b.song_beat;
        if (b.partner && g.partner.find(b.partner->move) == std::string::npos)
            g.partner += (g.partner.empty() ? "" : ", ") + b.partner->move;
    }
    // The feet of each dancer at the start of each group, walking the footprints in order.
    std::map<std::pair<int, int>, Footprint> feet;
    for (const Footprint& p : prints.stance) feet[{int(p.dancer), int(p.foot)}] = p;
    size_t k = 0;
    for (Group& g : groups) {
        for (const auto& [key, p] : feet) g.stance.push_back(p);
        while (k < prints.steps.size() && prints.steps[k].song_beat <= g.last) {
            const Footprint& p = prints.steps[k++];
            if (p.song_beat >= g.first) g.steps.push_back(&p);
            feet[{int(p.dancer), int(p.foot)}] = p;
        }
    }
    return groups;
}

// The outline of a foot 26 cm long, toe wider than heel, in floor coordinates (x, z).
std::vector<glm::vec2> foot_outline(const Footprint& p) {
    std::vector<glm::vec2> out;
    double c = std::cos(p.yaw), s = std::sin(p.yaw);
    for (int i = 0; i < 20; ++i) {
        double a = 2 * M_PI * i / 20;
        double u = 13.0 * std::cos(a), v = (4.2 + 1.4 * std::cos(a)) * std::sin(a);
        out.push_back({float(p.x + u * c + v * s), float(p.z - u * s + v * c)});
    }
    return out;
}

} // namespace

namespace {

constexpr int kHeader = 64, kTitleH = 30;

// Where every panel goes, with one scale for all of them (so step sizes compare across pages).
struct Layout {
    std::vector<Group> groups;
    double extent = 180;  // cm shown across a panel at least
    double scale = 1;
    int columns = 1, rows = 1, width = 600;
};

Layout layout(const DancePlan& plan, const Footprints& prints, const ChartOptions& o) {
    Layout l;
    l.groups = group_beats(plan, prints);
    for (const Group& g : l.groups) {
        double x0 = 1e9, x1 = -1e9, z0 = 1e9, z1 = -1e9;
        auto grow = [&](const Footprint& p) { x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), z0 = std::min(z0, p.z), z1 = std::max(z1, p.z); };
        for (const auto& p : g.stance) grow(p);
        for (const auto* p : g.steps) grow(*p);
        l.extent = std::max({l.extent, x1 - x0 + 50, z1 - z0 + 50});
    }
    l.columns = std::max(1, std::min(o.columns, int(l.groups.size())));
    l.rows = int((l.groups.size() + size_t(l.columns) - 1) / size_t(l.columns));
    l.width = std::max(l.columns * o.panel, 600);  // room for the title and the legend
    l.scale = (o.panel - 20) / l.extent;
    return l;
}

// Panel rows a PNG page holds within the pixel budget (at least one).
int rows_per_page(const Layout& l, const ChartOptions& o) {
    long long fit = (o.page_pixels / std::max(1, l.width) - kTitleH) / (o.panel + kHeader);
    return int(std::clamp(fit, 1LL, 1LL << 20));
}

void title(Drawing& d, const DancePlan& plan, const Footprints& prints, const std::string& page) {
    int steps = int(prints.steps.size());
    char t[200];
    std::snprintf(t, sizeof t, "danceplan: %d moves, %d beats, %d steps, %.0f bpm", plan.moves, plan.song_beats(), steps,
                  plan.beats_per_second * 60);
    d.text({10, 20}, t + page, kInk, 13, false, "title");
    float lx = float(d.width) - 170;
    d.polygon({{lx, 9}, {lx + 12, 9}, {lx + 12, 21}, {lx, 21}}, kLeader);
    d.text({lx + 16, 20}, "leader", kInk);
    d.polygon({{lx + 80, 9}, {lx + 92, 9}, {lx + 92, 21}, {lx + 80, 21}}, kPartner);
    d.text({lx + 96, 20}, "partner", kInk);
}

void panel(Drawing& d, const Group& g, float px, float py, const Layout& l, const ChartOptions& o) {
    const double extent = l.extent, scale = l.scale;
    // Centre on what the panel shows.
    double cx = 0, cz = 0;
    int n = 0;
    for (const auto& p : g.stance) cx += p.x, cz += p.z, ++n;
    for (const auto* p : g.steps) cx += p->x, cz += p->z, ++n;
    cx /= std::max(1, n);
    cz /= std::max(1, n);
    auto map = [&](glm::vec2 w) {
        return glm::vec2(px + o.panel * 0.5f + float((w.x - cx) * scale), py + kHeader + o.panel * 0.5f + float((w.y - cz) * scale));
    };
    d.polygon({{px + 2, py + 2}, {px + o.panel - 2, py + 2}, {px + o.panel - 2, py + kHeader + o.panel - 2}, {px + 2, py + kHeader + o.panel - 2}},
              {248, 248, 250, 255}, {200, 200, 210, 255}, 1, "panel");
    char head[64];
    std::snprintf(head, sizeof head, g.first == g.last ? "beat %d" : "beats %d-%d", g.first + 1, g.last + 1);
    d.text({px + 10, py + 18}, head, kInk, 13, false, "beats");
    d.text({px + 10, py + 36}, "L " + (g.leader.empty() ? std::string("-") : g.leader), of(Dancer::Leader), 13, false, "move");
    d.text({px + 10, py + 54}, "P " + (g.partner.empty() ? std::string("-") : g.partner), of(Dancer::Partner), 13, false, "move");
    // A 50 cm grid.
    for (int k = -6; k <= 6; ++k) {
        double gx = std::round(cx / 50) * 50 + k * 50, gz = std::round(cz / 50) * 50 + k * 50;
        glm::vec2 a = map({float(gx), float(cz - extent)});
        glm::vec2 c2 = map({float(cx - extent), float(gz)});
        float top = py + kHeader + 4, bottom = py + kHeader + o.panel - 4, left = px + 4, right = px + o.panel - 4;
        if (a.x > left && a.x < right) d.line({a.x, top}, {a.x, bottom}, {225, 225, 232, 255});
        if (c2.y > top && c2.y < bottom) d.line({left, c2.y}, {right, c2.y}, {225, 225, 232, 255});
    }
    for (const Footprint& p : g.stance) {
        std::vector<glm::vec2> pts;
        for (auto w : foot_outline(p)) pts.push_back(map(w));
        d.polygon(pts, {0, 0, 0, 0}, of(p.dancer, 140), 1.2f, "stance");
    }
    for (const Footprint* p : g.steps) {
        std::vector<glm::vec2> pts;
        for (auto w : foot_outline(*p)) pts.push_back(map(w));
        char attr[96];
        std::snprintf(attr, sizeof attr, "data-beat=\"%d\" data-dancer=\"%s\" data-foot=\"%s\"", p->song_beat + 1, dancer_name(p->dancer),
                      foot_name(p->foot));
        d.polygon(pts, of(p->dancer, 150), of(p->dancer), 1, "step", attr);
    }
    // Numbers after all prints, so none is hidden under a later footprint; each where no earlier
    // number is (steps in place, a turn on the spot and both partners' replace steps land on the
    // same spot), with a thin line back to its footprint when it had to move. A dancer's second
    // footprint on one beat is the step on its "and" (a half-beat step): "4&".
    PlacedBoxes placed;  // x, y (centre), half width, half height of each number
    std::map<std::pair<int, int>, int> on_beat;
    for (const Footprint* p : g.steps) {
        const glm::vec2 c = map({float(p->x), float(p->z)});
        const bool half = on_beat[{int(p->dancer), p->song_beat}]++ > 0;
        const std::string label = std::to_string(p->song_beat + 1) + (half ? "&" : "");
        const glm::vec2 at = free_spot(placed, c, 4.0f * float(label.size()) + 1, 7);
        if (glm::length(at - c) > 0.5f) d.line(c, at, kFaint);
        d.text({at.x, at.y + 4}, label, kInk, 13, true, "beat");
    }
    if (g.steps.empty()) d.text({px + o.panel * 0.5f, py + kHeader + o.panel * 0.5f}, "no steps", kFaint, 13, true);
}

// Panels [first, first + count) under the title; `page` is appended to the title.
Drawing page(const DancePlan& plan, const Footprints& prints, const Layout& l, const ChartOptions& o, size_t first, size_t count,
             const std::string& page_note) {
    int rows = int((count + size_t(l.columns) - 1) / size_t(l.columns));
    Drawing d;
    d.width = l.width;
    d.height = kTitleH + std::max(1, rows) * (o.panel + kHeader);
    title(d, plan, prints, page_note);
    for (size_t k = 0; k < count; ++k) {
        float px = float(int(k) % l.columns * o.panel), py = float(kTitleH + int(k) / l.columns * (o.panel + kHeader));
        panel(d, l.groups[first + k], px, py, l, o);
    }
    return d;
}

// ".svg", ".PNG" -> ".svg", ".png": the dot too, as the page paths keep it ("" when there is none).
std::string dotted_extension(const std::string& path) {
    const std::string ext = extension_of(path);
    return ext.empty() ? "" : "." + ext;
}

} // namespace

Drawing chart_drawing(const DancePlan& plan, const Footprints& prints, const ChartOptions& o) {
    Layout l = layout(plan, prints, o);
    return page(plan, prints, l, o, 0, l.groups.size(), "");
}

namespace {

size_t page_count(const Layout& l, const ChartOptions& o) {
    size_t per_page = size_t(rows_per_page(l, o));
    return std::max<size_t>(1, (size_t(l.rows) + per_page - 1) / per_page);
}

// Page `i` (0-based) of `n`; a chart of one page is chart_drawing itself.
Drawing page_of(const DancePlan& plan, const Footprints& prints, const Layout& l, const ChartOptions& o, size_t i, size_t n) {
    if (n == 1) return page(plan, prints, l, o, 0, l.groups.size(), "");
    size_t per_page = size_t(rows_per_page(l, o)) * size_t(l.columns), first = i * per_page;
    std::string note = ", page " + std::to_string(i + 1) + " of " + std::to_string(n);
    return page(plan, prints, l, o, first, std::min(per_page, l.groups.size() - first), note);
}

} // namespace

std::vector<Drawing> chart_pages(const DancePlan& plan, const Footprints& prints, const ChartOptions& o) {
    Layout l = layout(plan, prints, o);
    size_t n = page_count(l, o);
    std::vector<Drawing> pages;
    for (size_t i = 0; i < n; ++i) pages.push_back(page_of(plan, prints, l, o, i, n));
    return pages;
}

std::string chart_page_path(const std::string& path, int page, const std::string& tag) {
    std::string ext = dotted_extension(path);
    std::string stem = path.substr(0, path.size() - ext.size());
    if (!tag.empty()) return stem + "-" + tag + path.substr(stem.size());
    return page <= 1 ? path : stem + "-" + std::to_string(page) + path.substr(stem.size());
}

std::vector<std::string> write_chart(const DancePlan& plan, const Footprints& prints, const std::string& path, const ChartOptions& o) {
    std::string ext = dotted_extension(path);
    if (ext != ".svg" && ext != ".png") throw Error(path + ": unknown chart type '" + ext + "' (expected one of: .svg, .png)");
    Layout l = layout(plan, prints, o);
    size_t n = page_count(l, o);
    std::vector<std::string> written;
    if (ext == ".svg") {
        // One file however long: an SVG costs its shapes, not its area.
        write_file_atomic(path, to_svg(page(plan, prints, l, o, 0, l.groups.size(), "")));
        written.push_back(path);
    } else {
        // A page at a time, so memory stays at one page's pixels however long the plan.
        for (size_t i = 0; i < n; ++i) {
            std::string p = chart_page_path(path, int(i + 1));
            write_file_atomic(p, encode_png(to_image(page_of(plan, prints, l, o, i, n)), 9));
            written.push_back(p);
        }
    }
    if (n > 1) {
        std::string p = chart_page_path(path, 0, "overview");
        Drawing d = overview_drawing(plan, o.sections);
        write_file_atomic(p, ext == ".svg" ? to_svg(d) : encode_png(to_image(d), 9));
        written.push_back(p);
    }
    return written;
}

} // namespace duet::viewer
