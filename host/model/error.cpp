// Message formatting shared by every reader (duet/error.h).
#include "duet/error.h"

#include "duet/text.h"

#include <algorithm>

namespace duet {

std::string at_line(std::string_view path, long line, std::string_view message) {
    std::string s(path);
    if (line > 0) s += ":" + std::to_string(line);
    s += ": ";
    s += message;
    return s;
}

std::string at_byte(std::string_view path, long long offset, std::string_view message) {
    std::string s(path);
    s += ": byte " + std::to_string(offset) + ": ";
    s += message;
    return s;
}

// Levenshtein distance, case-insensitive (names differ by case more often than by letters).
static size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diagonal = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            size_t above = row[j];
            size_t cost = lower_ascii(a[i - 1]) == lower_ascii(b[j - 1]) ? 0 : 1;
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + cost});
            diagonal = above;
        }
    }
    return row[b.size()];
}

// Words of a CamelCase or snake_case name, lower-cased and sorted, so that "RightTurn"
// matches "TurnRight".
static std::string sorted_words(std::string_view name) {
    std::vector<std::string> words;
    std::string word;
    for (char c : name) {
        bool upper = c >= 'A' && c <= 'Z';
        if (c == '_' || c == '-' || c == ' ' || (upper && !word.empty())) {
            if (!word.empty()) words.push_back(word);
            word.clear();
        }
        if (c != '_' && c != '-' && c != ' ') word += upper ? char(c - 'A' + 'a') : c;
    }
    if (!word.empty()) words.push_back(word);
    std::sort(words.begin(), words.end());
    std::string joined;
    for (auto& w : words) joined += w + " ";
    return joined;
}

std::string closest_name(std::string_view name, const std::vector<std::string>& known) {
    std::string best;
    size_t best_distance = std::string::npos;
    std::string words = sorted_words(name);
    for (const auto& candidate : known) {
        size_t d = sorted_words(candidate) == words ? 0 : edit_distance(name, candidate);
        if (d < best_distance) {
            best_distance = d;
            best = candidate;
        }
    }
    // Plausible only when at most about a third of the letters differ.
    if (best_distance == std::string::npos || best_distance * 3 > std::max<size_t>(name.size(), 3)) return {};
    return best;
}

std::string did_you_mean(std::string_view name, const std::vector<std::string>& known) {
    std::string best = closest_name(name, known);
    return best.empty() ? std::string() : "; did you mean " + best + "?";
}

} // namespace duet
