// Every input a fuzzer ever failed on (tests/fixtures/crash/fuzz_<name>/, written by
// tests/fuzz/run.sh) is replayed through the fuzz target's own entry function; in the
// sanitizer builds a regression shows as the same ASan/UBSan report, in every build as an
// exception, a crash or a non-zero result. The seed inputs go through the entries too, so the
// entries themselves are exercised in the ordinary build.
#include <doctest/doctest.h>

#include "fuzz_entries.h"
#include "test_support.h"

#include "duet/files.h"

#include <algorithm>
#include <filesystem>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

const FuzzEntry* find_entry(const std::string& target) {
    for (const FuzzEntry& e : fuzz_entries())
        if (e.target == target) return &e;
    return nullptr;
}

// Regular files of `dir` in name order, leaving out notes (README*, dot files).
std::vector<fs::path> inputs_in(const fs::path& dir) {
    std::vector<fs::path> files;
    if (!fs::is_directory(dir)) return files;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (!e.is_regular_file() || name[0] == '.' || name.rfind("README", 0) == 0) continue;
        files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

// Files of `dir` whose names start with `prefix` and end with `ext`.
std::vector<fs::path> inputs_like(const fs::path& dir, const std::string& prefix, const std::string& ext) {
    std::vector<fs::path> files;
    for (const fs::path& p : inputs_in(dir)) {
        const std::string name = p.filename().string();
        if (name.rfind(prefix, 0) == 0 && p.extension() == ext) files.push_back(p);
    }
    return files;
}

// Runs one file through an entry: it must come back, with 0 (libFuzzer's only valid result).
void replay(const FuzzEntry& entry, const fs::path& file) {
    const std::string bytes = duet::read_file(file.string());
    INFO(entry.target, " on ", file.string(), " (", bytes.size(), " bytes)");
    int result = -1;
    CHECK_NOTHROW(result = entry.function(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()));
    CHECK(result == 0);
}

void enter_source_dir() { REQUIRE(::chdir(duet::test::source_dir().c_str()) == 0); }

} // namespace

// The suite needs_crash_files (its own ctest test, tests/unit/test_support.h): with nothing in
// tests/fixtures/crash to replay it is reported skipped, not passed.
TEST_CASE("every crash file replays through its fuzz entry without failing" * doctest::test_suite("needs_crash_files")) {
    enter_source_dir();
    const fs::path crash_root = "tests/fixtures/crash";
    int replayed = 0;
    if (fs::is_directory(crash_root)) {
        for (const auto& dir : fs::directory_iterator(crash_root)) {
            const std::string target = dir.path().filename().string();
            if (!dir.is_directory()) continue;
            const FuzzEntry* entry = find_entry(target);
            CHECK_MESSAGE(entry != nullptr, "tests/fixtures/crash/", target, " names no fuzz target (fuzz_midi, fuzz_rules, ...)");
            if (!entry) continue;
            const auto files = inputs_in(dir.path());
            if (!entry->function) {
                if (!files.empty()) MESSAGE("skipped ", files.size(), " crash files of ", target, ": not built here");
                continue;
            }
            for (const fs::path& f : files) {
                replay(*entry, f);
                ++replayed;
            }
        }
    }
    if (replayed == 0) duet::test::skip("tests/fixtures/crash holds no crash file to replay (tests/fuzz/run.sh puts them there)");
    MESSAGE(replayed, " crash files replayed");
}

TEST_CASE("the fuzz entries take every seed and bad input") {
    enter_source_dir();
    const fs::path bad = "tests/fixtures/bad";
    const fs::path shared = duet::test::shared_dir();
    struct Seeds {
        const char* target;
        std::vector<fs::path> files;
    };
    auto join = [](std::vector<fs::path> a, const std::vector<fs::path>& b) {
        a.insert(a.end(), b.begin(), b.end());
        return a;
    };
    auto shared_files = [&](const char* sub, const std::string& prefix, const std::string& ext) {
        return shared.empty() ? std::vector<fs::path>{} : inputs_like(shared / sub, prefix, ext);
    };
    const std::vector<Seeds> seeds = {
        {"fuzz_midi", join(join(inputs_like(bad / "midi", "", ".mid"), inputs_like("media/songs", "", ".mid")),
                           shared_files("songs", "", ".mid"))},
        {"fuzz_rules", join(join(inputs_like(bad / "xml", "rules_", ".xml"), {"media/salsa/rules.xml", "media/waltz/rules.xml"}),
                            shared_files("fixtures/seed", "rules", ".xml"))},
        {"fuzz_moves", join(join(inputs_like(bad / "xml", "moves_", ".xml"), {"media/salsa/moves.xml", "media/waltz/moves.xml"}),
                            shared_files("fixtures/seed", "moves", ".xml"))},
        {"fuzz_danceplan", join(inputs_like(bad / "xml", "plan_", ".xml"), shared_files("fixtures/seed", "danceplan", ".xml"))},
        {"fuzz_bvh", inputs_like(bad / "bvh", "", ".bvh")},
        {"fuzz_footplan", inputs_like("tests/fixtures/footplan", "", ".csv")},
    };
    int built = 0;
    for (const Seeds& s : seeds) {
        const FuzzEntry* entry = find_entry(s.target);
        REQUIRE(entry != nullptr);
        if (!entry->function) {
            MESSAGE(std::string(s.target), ": not built here (no tests/fuzz source or plug-in left out)");
            continue;
        }
        ++built;
        for (const fs::path& f : s.files) {
            if (fs::exists(f)) replay(*entry, f);
        }
    }
    MESSAGE(built, " of ", seeds.size(), " fuzz entries built");
}
