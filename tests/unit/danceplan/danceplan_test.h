// danceplan_test.h: loading the project's and the appendix's files in the danceplan tests.
#pragma once

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "duet/error.h"
#include "duet/files.h"
#include "xml_util.h"
#include "moves.h"
#include "rules.h"
#include "test_support.h"

namespace dptest {
using namespace duet;
using namespace duet::danceplan;

inline std::string source_file(const std::string& rel) { return duet::test::source_dir() + "/" + rel; }

inline Rules rules_file(const std::string& path) { return load_rules(read_file(path), path); }
inline MoveSet moves_file(const std::string& path) { return load_moves(read_file(path), path); }

// The appendix fixture's path, or "" when ../shared is absent.
inline std::string appendix(const std::string& name) {
    std::string shared = duet::test::shared_dir();
    return shared.empty() ? std::string() : shared + "/fixtures/seed/" + name;
}

} // namespace dptest

// Only in cases of the suite needs_appendix (tests/unit/test_support.h): exits 77 (skipped).
#define REQUIRE_SHARED() ((void)duet::test::require_shared("fixtures/seed"))
