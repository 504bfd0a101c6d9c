// The duet command line: scripts and arguments, chunks, standard input, exit statuses.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <iterator>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "test_support.h"

namespace {

struct Result {
    int status = -1;
    std::string out;  // standard output and standard error together
};

Result duet_run(const std::string& args, const std::string& input = "") {
    std::string dir = duet::test::temp_dir("cli");
    std::string in = dir + "/stdin";
    std::ofstream(in) << input;
    std::string cmd = std::string("'") + std::getenv("DUET_EXE") + "' " + args + " < " + in + " 2>&1";
    Result r;
    FILE* p = popen(cmd.c_str(), "r");
    char buffer[4096];
    size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, p)) > 0) r.out.append(buffer, n);
    int status = pclose(p);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::filesystem::remove_all(dir);
    return r;
}

} // namespace

TEST_CASE("command line") {
    if (!std::getenv("DUET_EXE")) {
        MESSAGE("DUET_EXE is not set: run through ctest");
        return;
    }
    std::string dir = duet::test::temp_dir("cli-script");
    std::ofstream(dir + "/s.lua") << "print(arg[0], arg[1], arg[2], ...)\n";

    SUBCASE("a script gets its arguments in arg and ...") {
        Result r = duet_run(dir + "/s.lua --seed 7");
        CHECK(r.status == 0);
        CHECK(r.out == dir + "/s.lua\t--seed\t7\t--seed\t7\n");
    }
    SUBCASE("-e runs a chunk; errors exit 1 with a traceback naming the place") {
        CHECK(duet_run("-e 'print(1 + 2)'").out == "3\n");
        Result r = duet_run("-e 'local x = nil; x.y = 1'");
        CHECK(r.status == 1);
        CHECK(r.out.find("(command line):1: attempt to index a nil value") != std::string::npos);
        CHECK(r.out.find("stack traceback") != std::string::npos);
    }
    SUBCASE("- and a non-terminal standard input run the script from it") {
        CHECK(duet_run("-", "print('from stdin')").out == "from stdin\n");
        CHECK(duet_run("", "print('piped')").out == "piped\n");
    }
    SUBCASE("usage errors exit 2") {
        Result r = duet_run("--no-such-option");
        CHECK(r.status == 2);
        CHECK(r.out.find("unknown option '--no-such-option'") != std::string::npos);
        CHECK(duet_run("-e").status == 2);
        CHECK(duet_run("--plugin-path").status == 2);
    }
    SUBCASE("a missing script is an error that names it") {
        Result r = duet_run(dir + "/missing.lua");
        CHECK(r.status == 1);
        CHECK(r.out.find("cannot open " + dir + "/missing.lua") != std::string::npos);
    }
    SUBCASE("--version, --help, --plugins") {
        CHECK(duet_run("--version").out.find("duet ") == 0);
        CHECK(duet_run("--help").out.find("usage: duet") == 0);
        Result r = duet_run(std::string("--plugin-path ") + DUET_FIXTURE_DIR + "/fixtures --plugins");
        CHECK(r.out.find("test.good") != std::string::npos);
        CHECK(r.out.find("A good fixture plug-in") != std::string::npos);
        CHECK(r.out.find("init failed: the fixture refuses to start") != std::string::npos);
        CHECK(r.status == 1);  // some plug-ins failed
    }
    SUBCASE("require of a plug-in found through --plugin-path and DUET_PLUGIN_PATH") {
        std::string fixtures = std::string(DUET_FIXTURE_DIR) + "/fixtures";
        CHECK(duet_run("--plugin-path " + fixtures + " -e 'print(require(\"good\").greet(\"you\"))'").out == "hello, you\n");
        CHECK(duet_run("-e 'print(require(\"good\").greet(\"env\"))'", "").out.find("hello") == std::string::npos);
        Result r = duet_run("-e 'require \"init_fails\"' --plugin-path " + fixtures);
        CHECK(r.status == 1);
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("Ctrl-C stops a running script with \"interrupted!\" and exit status 1, not by the signal") {
    if (!std::getenv("DUET_EXE")) {
        MESSAGE("DUET_EXE is not set: run through ctest");
        return;
    }
    const std::string dir = duet::test::temp_dir("cli-interrupt");
    std::ofstream(dir + "/loop.lua") << "io.stdout:write('started\\n') io.stdout:flush()\nwhile true do end\n";
    const std::string log = dir + "/log";
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
        const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(fd, 1);
        dup2(fd, 2);
        signal(SIGINT, SIG_DFL);
        execl(std::getenv("DUET_EXE"), "duet", (dir + "/loop.lua").c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    auto output = [&] {
        std::ifstream f(log);
        return std::string(std::istreambuf_iterator<char>(f), {});
    };
    for (int i = 0; i < 500 && output().find("started") == std::string::npos; ++i) usleep(10000);
    REQUIRE(output().find("started") != std::string::npos);
    usleep(100000);  // into the loop
    kill(pid, SIGINT);
    int status = 0;
    REQUIRE(waitpid(pid, &status, 0) == pid);
    CHECK(WIFEXITED(status));  // not killed by SIGINT
    CHECK(WEXITSTATUS(status) == 1);
    CHECK(output().find("duet: interrupted!") != std::string::npos);
    CHECK(output().find("loop.lua:2: in main chunk") != std::string::npos);
    std::filesystem::remove_all(dir);
}
