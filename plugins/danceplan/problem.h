// problem.h: one finding of a check — an error (generation refuses) or a warning (reported,
// generation goes on). Messages already name the file, line and element.
#pragma once

#include <string>
#include <vector>

namespace duet::danceplan {

struct Problem {
    enum class Severity { Error, Warning };
    Severity severity = Severity::Error;
    std::string message;

    bool error() const { return severity == Severity::Error; }
    bool operator==(const Problem&) const = default;
};

inline Problem error_problem(std::string m) { return {Problem::Severity::Error, std::move(m)}; }
inline Problem warning_problem(std::string m) { return {Problem::Severity::Warning, std::move(m)}; }

// True when any of `problems` is an error.
inline bool has_errors(const std::vector<Problem>& problems) {
    for (const auto& p : problems)
        if (p.error()) return true;
    return false;
}

} // namespace duet::danceplan
