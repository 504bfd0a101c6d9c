// parts.cpp: mapping a song's beats to the rules' categories (time groups).
#include "parts.h"

#include <algorithm>
#include <cmath>

#include "duet/error.h"
#include "xml_util.h"

namespace duet::danceplan {

std::vector<double> part_ends(const Rules& rules, const PartFractions& parts) {
    size_t n = rules.categories.size();
    std::vector<double> ends(n, -1.0);
    if (parts.empty()) {
        for (size_t i = 0; i < n; ++i) ends[i] = double(i + 1) / double(n);
        if (n) ends.back() = 1.0;
        return ends;
    }
    std::string names;
    for (const auto& c : rules.categories) names += (names.empty() ? "" : ", ") + c.type;
    for (const auto& [name, fraction] : parts) {
        int c = rules.category(name);
        if (c < 0)
            throw Error("parts: " + name + ": no such category in " + rules.path + did_you_mean(name, rules.category_names()) +
                        " (expected one of: " + names + ")");
        if (!(fraction >= 0 && fraction <= 1))
            throw Error("parts: " + name + " = " + format_number(fraction) + " (expected the fraction of the song where it ends, 0..1)");
        ends[size_t(c)] = fraction;
    }
    // Left-out categories end where the one before them ends; the last runs to the end.
    double previous = 0;
    for (size_t i = 0; i < n; ++i) {
        if (ends[i] < 0) ends[i] = previous;
        if (ends[i] < previous)
            throw Error("parts: " + rules.categories[i].type + " = " + format_number(ends[i]) + " ends before " +
                        rules.categories[i - 1].type + " = " + format_number(previous) +
                        " (expected fractions that grow in the rules' category order: " + names + ")");
        previous = ends[i];
    }
    if (n) ends.back() = 1.0;
    return ends;
}

int category_by_fraction(const std::vector<double>& ends, long long beat, long long beats) {
    if (ends.empty()) return -1;
    for (size_t i = 0; i < ends.size(); ++i)
        if (double(beat) < ends[i] * double(beats)) return int(i);
    return int(ends.size()) - 1;
}

static bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

int category_of_marker(const Rules& rules, const std::string& name) {
    for (size_t i = 0; i < rules.categories.size(); ++i) {
        const std::string& cat = rules.categories[i].type;
        if (name.size() < cat.size() || !same_ignoring_case(std::string_view(name).substr(0, cat.size()), cat)) continue;
        if (name.size() == cat.size() || !is_letter(name[cat.size()])) return int(i);
    }
    return -1;
}

std::vector<int> song_parts(const Song& song, int beats, const Rules& rules, const std::vector<double>& ends) {
    std::vector<int> parts(size_t(std::max(beats, 0)));
    for (int b = 0; b < beats; ++b) parts[size_t(b)] = category_by_fraction(ends, b, beats);
    if (ends.empty() || song.sections.empty()) return parts;

    std::vector<std::pair<int, int>> starts;  // (first beat, category) per marker
    for (const Section& s : song.sections) {
        double at = std::isfinite(s.beat) ? std::floor(s.beat + 0.5) : 0.0;
        int first = int(std::clamp(at, 0.0, double(beats)));
        int cat = category_of_marker(rules, s.name);
        if (cat < 0) cat = category_by_fraction(ends, first, beats);
        starts.emplace_back(first, cat);
    }
    std::stable_sort(starts.begin(), starts.end(), [](auto& a, auto& b) { return a.first < b.first; });
    for (size_t i = 0; i < starts.size(); ++i) {
        int end = i + 1 < starts.size() ? starts[i + 1].first : beats;
        for (int b = starts[i].first; b < end; ++b) parts[size_t(b)] = starts[i].second;
    }
    return parts;
}

} // namespace duet::danceplan
