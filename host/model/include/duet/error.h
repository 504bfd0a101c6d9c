// duet/error.h: the one exception type domain code throws, and how its messages read.
//
// Every message names where the problem is and what was expected, in the compiler style
// "file:line: what was wrong (expected what)". Readers throw duet::Error; bindings turn it
// into a Lua error (duet/luax.h); the host prints it and exits non-zero.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace duet {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// "path:line: message" (line 0 leaves the line out).
std::string at_line(std::string_view path, long line, std::string_view message);
// "path: byte 1234: message".
std::string at_byte(std::string_view path, long long offset, std::string_view message);

// The known name closest to `name` by edit distance, or "" when none is plausibly meant.
std::string closest_name(std::string_view name, const std::vector<std::string>& known);
// "; did you mean X?" or "" — for appending to "no such ..." messages.
std::string did_you_mean(std::string_view name, const std::vector<std::string>& known);

} // namespace duet
