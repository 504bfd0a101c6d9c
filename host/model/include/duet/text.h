// duet/text.h: how names are compared and cut: case-insensitively, in ASCII (the names in
// duet's files and options are ASCII; a locale must not change how a file reads).
#pragma once

#include <string>
#include <string_view>

namespace duet {

inline char lower_ascii(char c) { return (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c; }

inline std::string lower_case(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = lower_ascii(c);
    return out;
}

inline bool same_ignoring_case(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (lower_ascii(a[i]) != lower_ascii(b[i])) return false;
    return true;
}

// The extension of a path after its last dot, lower-cased ("" when there is none).
inline std::string extension_of(std::string_view path) {
    const size_t dot = path.rfind('.'), slash = path.rfind('/');
    if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)) return "";
    return lower_case(path.substr(dot + 1));
}

} // namespace duet
