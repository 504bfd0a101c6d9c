// Atomic writes and the refusal to overwrite inputs.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "duet/error.h"
#include "duet/files.h"
#include "test_support.h"

namespace fs = std::filesystem;

TEST_CASE("write_file_atomic writes whole files and leaves no temporary behind") {
    std::string dir = duet::test::temp_dir("files");
    std::string path = dir + "/out.txt";
    duet::write_file_atomic(path, "first");
    duet::write_file_atomic(path, "second, longer");
    CHECK(duet::read_file(path) == "second, longer");
    int entries = 0;
    for (auto& e : fs::directory_iterator(dir)) (void)e, ++entries;
    CHECK(entries == 1);
    fs::remove_all(dir);
}

TEST_CASE("an AtomicFile written piece by piece appears whole on commit, and not at all without it") {
    std::string dir = duet::test::temp_dir("files-pieces");
    std::string path = dir + "/out.txt";
    duet::write_file_atomic(path, "old");
    {
        duet::AtomicFile file(path);
        file.write("new ");
        file.write("bytes");
        CHECK(duet::read_file(path) == "old");  // nothing shows before commit
        file.commit();
        CHECK_THROWS_AS(file.write("late"), duet::Error);
    }
    CHECK(duet::read_file(path) == "new bytes");
    // An abandoned write keeps the old file. Not on `path`: it was read, so it is an input now and
    // AtomicFile refuses it at once (a refusal that must not pass for the abandonment).
    const std::string other = dir + "/other.txt";
    duet::write_file_atomic(other, "kept");
    struct ProducerFailed {};
    try {
        duet::AtomicFile file(other);
        file.write("half of it");
        throw ProducerFailed{};  // unwinding: no commit
    } catch (const ProducerFailed&) {
    }
    CHECK(duet::read_file(other) == "kept");
    int entries = 0;
    for (auto& e : fs::directory_iterator(dir)) (void)e, ++entries;
    CHECK(entries == 2);  // out.txt and other.txt: no temporary left behind either way
    CHECK_THROWS_WITH_AS(duet::AtomicFile(dir + "/missing/out.txt"), doctest::Contains("missing/out.txt: cannot write"),
                         duet::Error);
    fs::remove_all(dir);
}

TEST_CASE("an input of this run is never overwritten") {
    std::string dir = duet::test::temp_dir("inputs");
    std::string path = dir + "/in.txt";
    std::ofstream(path) << "precious";
    CHECK(duet::read_file(path) == "precious");
    CHECK_THROWS_WITH_AS(duet::write_file_atomic(dir + "/./in.txt", "x"),
                         doctest::Contains("refusing to write over an input of this run"), duet::Error);
    CHECK(duet::read_file(path) == "precious");
    fs::remove_all(dir);
}

TEST_CASE("read errors name the file") {
    CHECK_THROWS_WITH_AS(duet::read_file("/nonexistent/x.mid"), "/nonexistent/x.mid: cannot open: No such file or directory",
                         duet::Error);
    std::string dir = duet::test::temp_dir("limit");
    std::ofstream(dir + "/big") << std::string(100, 'x');
    CHECK_THROWS_WITH_AS(duet::read_file(dir + "/big", 10), doctest::Contains("file too large"), duet::Error);
    CHECK_THROWS_WITH_AS(duet::write_file_atomic(dir + "/no/such/dir/x", "x"), doctest::Contains("cannot write"),
                         duet::Error);
    fs::remove_all(dir);
}
