// Every file the project writes goes through duet::write_file_atomic (temp file + rename), so a
// killed run never leaves a half-written output and an input is never overwritten. This scans
// the sources of the host, the plug-ins and the Lua scripts for other ways of writing files;
// the few places allowed to, each with its reason, are listed here.
#include <doctest/doctest.h>

#include "test_support.h"

#include "duet/files.h"

#include <filesystem>
#include <map>
#include <regex>

namespace fs = std::filesystem;

namespace {

// Files allowed to write directly, and why.
const std::map<std::string, const char*> kAllowed = {
    {"host/model/files.cpp", "write_file_atomic itself"},
    {"plugins/viewer/render.cpp", "ffmpeg writes the video to a temporary file beside it, renamed into place when done"},
    {"plugins/viewer/encoder.cpp", "runs ffmpeg on that temporary file, with /dev/null opened as its standard output"},
};

// Ways of writing a file that bypass write_file_atomic.
const std::regex kCppWrite(R"(std::ofstream|std::fstream|\bfopen\s*\(|\bfreopen\s*\(|O_WRONLY|O_RDWR|O_CREAT|\bcreat\s*\(|fs::rename|std::filesystem::rename|\bfs::copy|std::rename)");
const std::regex kLuaWrite(R"(io\.open\s*\([^)]*,\s*["'][wa+]|io\.output\s*\(|os\.rename\s*\()");

} // namespace

TEST_CASE("no source writes a file except through write_file_atomic") {
    const fs::path root = duet::test::source_dir();
    int scanned = 0;
    for (const char* top : {"host", "plugins", "scripts", "lua"}) {
        if (!fs::exists(root / top)) continue;
        for (const auto& e : fs::recursive_directory_iterator(root / top)) {
            const std::string ext = e.path().extension().string();
            const bool cpp = ext == ".cpp" || ext == ".h";
            if (!e.is_regular_file() || !(cpp || ext == ".lua")) continue;
            const std::string rel = fs::relative(e.path(), root).generic_string();
            if (kAllowed.count(rel)) continue;
            const std::string text = duet::read_file(e.path().string());
            ++scanned;
            std::smatch m;
            const bool found = std::regex_search(text, m, cpp ? kCppWrite : kLuaWrite);
            CHECK_MESSAGE(!found, rel, " writes a file directly (", (found ? m.str() : std::string()),
                          "): use duet::write_file_atomic, or add the file with its reason to kAllowed");
        }
    }
    CHECK(scanned > 20);
}
