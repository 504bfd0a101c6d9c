// The malformed-MIDI corpus (tests/fixtures/bad/midi): each name.mid has a name.expected whose
// first line is "error: <text>" (loading fails with a message containing it) or
// "warning: <text>" (loading succeeds with a warning containing it).
#include <doctest/doctest.h>

#include "song_builder.h"
#include "test_support.h"

#include "duet/error.h"
#include "duet/files.h"

#include <filesystem>

namespace fs = std::filesystem;

TEST_CASE("every malformed file gives its expected message, never a crash") {
    fs::path dir = fs::path(duet::test::source_dir()) / "tests/fixtures/bad/midi";
    REQUIRE(fs::exists(dir));
    int files = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().extension() != ".mid") continue;
        ++files;
        fs::path expected_path = entry.path();
        expected_path.replace_extension(".expected");
        INFO("file: ", entry.path().string());
        REQUIRE(fs::exists(expected_path));
        std::string expected = duet::read_file(expected_path.string());
        expected = expected.substr(0, expected.find('\n'));
        const bool want_error = expected.rfind("error: ", 0) == 0;
        const bool want_warning = expected.rfind("warning: ", 0) == 0;
        REQUIRE((want_error || want_warning));
        std::string text = expected.substr(want_error ? 7 : 9);
        std::string got;
        bool failed = false;
        try {
            duet::Song song = duet::midi::load_song(entry.path().string());
            for (const auto& w : song.warnings) got += w + "\n";
        } catch (const duet::Error& e) {
            failed = true;
            got = e.what();
        }
        INFO("got: ", got);
        CHECK(failed == want_error);
        CHECK(got.find(text) != std::string::npos);
        CHECK(got.find(entry.path().filename().string()) != std::string::npos);  // messages name the file
    }
    CHECK(files >= 10);
}
