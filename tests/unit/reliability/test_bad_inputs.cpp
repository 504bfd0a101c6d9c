// Every file of the bad-input corpus (tests/fixtures/bad/<kind>/) gives exactly the messages
// in its .expected file (the convention is in bad_inputs.h). A changed message fails here
// until its expectation is changed too.
#include <doctest/doctest.h>

#include "bad_inputs.h"
#include "test_support.h"

#include "duet/files.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <unistd.h>

namespace fs = std::filesystem;
using duet::reliability::input_extension;
using duet::reliability::kind_built;
using duet::reliability::load_messages;

namespace {

const char* const kCorpus = "tests/fixtures/bad";

// The expectation's lines, without blank lines and line ends.
std::vector<std::string> expected_lines(const fs::path& file) {
    std::string text = duet::read_file(file.string());
    std::vector<std::string> lines;
    size_t start = 0;
    while (start < text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(start, end - start);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (!line.empty()) lines.push_back(line);
        start = end + 1;
    }
    return lines;
}

bool is_error(const std::string& line) { return line.rfind("error: ", 0) == 0; }
bool is_warning(const std::string& line) { return line.rfind("warning: ", 0) == 0; }

// Messages name the input by its path relative to the source folder, so run from there.
void enter_source_dir() { REQUIRE(::chdir(duet::test::source_dir().c_str()) == 0); }

std::vector<std::string> sorted_names(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

} // namespace

TEST_CASE("every bad input gives exactly the messages in its .expected file") {
    enter_source_dir();
    REQUIRE(fs::is_directory(kCorpus));
    int checked = 0;
    for (const std::string& kind : sorted_names(kCorpus)) {
        if (kind == "lua") continue;  // option tables: tests/lua/reliability_bad_lua.lua
        const std::string ext = input_extension(kind);
        INFO("kind: ", kind);
        CHECK_MESSAGE(!ext.empty(), "tests/fixtures/bad/", kind, " is no known kind (midi, xml, bvh, lua)");
        if (ext.empty()) continue;
        if (!kind_built(kind)) {
            MESSAGE("skipped tests/fixtures/bad/" << kind << ": its plug-in is not built here");
            continue;
        }
        const fs::path dir = fs::path(kCorpus) / kind;
        for (const std::string& name : sorted_names(dir)) {
            const fs::path input = dir / name;
            if (input.extension() != ext) continue;
            const std::string path = input.string();
            CAPTURE(path);
            fs::path expected_path = input;
            expected_path.replace_extension(".expected");
            REQUIRE_MESSAGE(fs::exists(expected_path), "an input without its .expected file");
            const std::vector<std::string> expected = expected_lines(expected_path);
            const std::vector<std::string> got = load_messages(kind, path);
            std::string got_text;
            for (const std::string& g : got) got_text += "\n  " + g;
            CAPTURE(got_text);
            REQUIRE_MESSAGE(!expected.empty(), "an empty .expected file");
            for (const std::string& line : expected) {
                CHECK_MESSAGE((is_error(line) || is_warning(line)), "a line that is neither 'error: ' nor 'warning: ': ", line);
                CHECK_MESSAGE(std::count(got.begin(), got.end(), line) == 1, "expected exactly once: ", line);
            }
            if (std::none_of(expected.begin(), expected.end(), is_error))
                CHECK_MESSAGE(std::none_of(got.begin(), got.end(), is_error), "warnings expected, but loading failed");
            ++checked;
        }
    }
    CHECK(checked >= 10);
}

TEST_CASE("every .expected file belongs to an input") {
    enter_source_dir();
    for (const std::string& kind : sorted_names(kCorpus)) {
        const fs::path dir = fs::path(kCorpus) / kind;
        const std::string ext = kind == "lua" ? ".lua" : input_extension(kind);
        if (ext.empty() || !fs::is_directory(dir)) continue;
        for (const std::string& name : sorted_names(dir)) {
            fs::path expected = dir / name;
            if (expected.extension() != ".expected") continue;
            CAPTURE(expected.string());
            CHECK(fs::exists(fs::path(expected).replace_extension(ext)));
        }
    }
}
