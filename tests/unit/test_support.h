// Helpers shared by the unit tests: where the sources and the shared data are.
#pragma once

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

// A fresh, empty temporary folder for one test.
inline std::string temp_dir(const std::string& name) {
    auto dir = std::filesystem::temp_directory_path() / ("duet-test-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

} // namespace duet::test
