// Helpers shared by the unit tests: where the sources and the shared data are.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace duet::test {

// The project's source folder (tests run from it; DUET_SOURCE_DIR says so explicitly).
inline std::string source_dir() {
    const char* s = std::getenv("DUET_SOURCE_DIR");
    return s ? s : ".";
}

// ../shared beside the checkout, or "" when it is absent (tests that need it then skip and say so).
inline std::string shared_dir() {
    const char* s = std::getenv("DUET_SHARED_DIR");
    std::string dir = s ? s : source_dir() + "/../shared";
    return std::filesystem::exists(dir) ? dir : std::string();
}

// Honest skips. A doctest case cannot report "skipped" by itself, so a case that needs data or a
// tool (../shared, a GL context, blender, ffmpeg...) lives in a test suite named needs_<what>
// (TEST_SUITE("needs_mocap") or `* doctest::test_suite("needs_mocap")`), every case of one suite
// needing the same thing. duet_add_test(... NEEDS mocap) in tests/CMakeLists.txt runs each such
// suite as its own ctest test (`<exe> --test-suite=needs_mocap`, SKIP_RETURN_CODE 77) and keeps
// it out of the main one, so skip() below ends only a process in which every selected case lacks
// the same thing: ctest then says "Skipped", never "Passed". Run by hand without a suite filter,
// doctest_main.cpp leaves the needs_* suites out as well (and says so).
[[noreturn]] inline void skip(const std::string& reason) {
    std::fprintf(stderr, "SKIPPED: %s\n", reason.c_str());
    std::fflush(stderr);
    std::_Exit(77);
}

// The ../shared folder with `sub` in it (e.g. "mocap"), or skip() saying which is missing.
inline std::string require_shared(const std::string& sub = "") {
    const std::string shared = shared_dir();
    if (shared.empty()) skip("../shared is absent (DUET_SHARED_DIR)");
    if (!sub.empty() && !std::filesystem::exists(shared + "/" + sub)) skip(shared + "/" + sub + " is absent");
    return shared;
}

// A fresh, empty temporary folder for one test.
inline std::string temp_dir(const std::string& name) {
    auto dir = std::filesystem::temp_directory_path() / ("duet-test-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

} // namespace duet::test
