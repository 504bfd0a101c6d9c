// The REPL through a pseudo-terminal, as a person at a terminal uses it.
#include <doctest/doctest.h>

#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>

#include "test_support.h"

namespace {

// A duet REPL on a pty: send lines, wait for text, collect the exit status.
class Terminal {
public:
    Terminal() {
        home_ = duet::test::temp_dir("repl-home");
        pid_ = forkpty(&fd_, nullptr, nullptr, nullptr);
        if (pid_ == 0) {
            setenv("HOME", home_.c_str(), 1);
            setenv("TERM", "dumb", 1);
            const char* exe = std::getenv("DUET_EXE");
            execl(exe, exe, static_cast<char*>(nullptr));
            _exit(127);
        }
    }
    ~Terminal() {
        if (pid_ > 0 && !exited_) {
            kill(pid_, SIGKILL);
            waitpid(pid_, nullptr, 0);
        }
        close(fd_);
    }
    // libedit switches the terminal mode after printing its prompt, with a flush of pending
    // input (TCSAFLUSH); keys typed in that instant are lost, as they would be for a person.
    // So wait a moment after a prompt before typing.
    void send(const std::string& text) {
        usleep(100000);
        (void)!write(fd_, text.data(), text.size());
    }
    // Reads until `text` appears after what was already consumed, or 10 s pass.
    bool wait_for(const std::string& text) {
        auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (std::chrono::steady_clock::now() < deadline) {
            size_t at = seen_.find(text, consumed_);
            if (at != std::string::npos) {
                consumed_ = at + text.size();
                return true;
            }
            pollfd p{fd_, POLLIN, 0};
            if (poll(&p, 1, 100) > 0) {
                char buffer[4096];
                ssize_t n = read(fd_, buffer, sizeof buffer);
                if (n <= 0) return false;
                seen_.append(buffer, size_t(n));
            }
        }
        return false;
    }
    int exit_status() {
        int status = 0;
        auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (std::chrono::steady_clock::now() < deadline) {
            pid_t r = waitpid(pid_, &status, WNOHANG);
            if (r == pid_) {
                exited_ = true;
                return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
            }
            char buffer[4096];
            pollfd p{fd_, POLLIN, 0};
            ssize_t n = poll(&p, 1, 100) > 0 ? read(fd_, buffer, sizeof buffer) : 0;
            if (n > 0) seen_.append(buffer, size_t(n));
            usleep(10000);
        }
        return -2;
    }
    const std::string& output() const { return seen_; }
    const std::string& home() const { return home_; }

private:
    int fd_ = -1;
    pid_t pid_ = -1;
    bool exited_ = false;
    std::string seen_;
    size_t consumed_ = 0;
    std::string home_;
};

} // namespace

TEST_CASE("the REPL evaluates, continues, survives errors and exits on Ctrl-D") {
    if (!std::getenv("DUET_EXE")) {
        MESSAGE("DUET_EXE is not set: run through ctest");
        return;
    }
    Terminal t;
    REQUIRE(t.wait_for("> "));
    t.send("1+1\n");
    CHECK(t.wait_for("2\r\n"));
    REQUIRE(t.wait_for("> "));
    t.send("for i = 1, 3 do\n");
    CHECK(t.wait_for(">> "));  // unfinished input waits for more
    t.send("io.write(i * 10, ' ') end\n");
    CHECK(t.wait_for("10 20 30"));
    REQUIRE(t.wait_for("> "));
    t.send("error('oops')\n");
    CHECK(t.wait_for("oops"));
    CHECK(t.wait_for("stack traceback"));
    REQUIRE(t.wait_for("> "));
    t.send("return 6 * 7, 'next'\n");
    CHECK(t.wait_for("42\tnext"));  // the next line still works
    REQUIRE(t.wait_for("> "));
    t.send("\x04");  // Ctrl-D
    CHECK(t.exit_status() == 0);
    CHECK(std::filesystem::exists(t.home() + "/.duet_history"));
}

TEST_CASE("Tab completes globals, table fields and methods") {
    if (!std::getenv("DUET_EXE")) {
        MESSAGE("DUET_EXE is not set: run through ctest");
        return;
    }
    Terminal t;
    REQUIRE(t.wait_for("> "));
    t.send("string.fo\t");
    CHECK(t.wait_for("string.format"));
    t.send("('%d', 7)\n");  // the completed name is really on the line: it runs
    CHECK(t.wait_for("7\r\n"));
    REQUIRE(t.wait_for("> "));
    // A method of a value held in a global: its metatable's __index, with the "(" of a call.
    t.send("s = 'abc'\n");
    REQUIRE(t.wait_for("> "));
    t.send("return s:up\t");
    CHECK(t.wait_for("s:upper("));
    t.send(")\n");
    CHECK(t.wait_for("ABC\r\n"));
    REQUIRE(t.wait_for("> "));
    // A method of a duet class whose __index is a function (fields beside methods).
    t.send("song = require('midi').load('media/songs/salsa.mid')\n");
    REQUIRE(t.wait_for("> "));
    t.send("return song:ti\t");
    CHECK(t.wait_for("song:time_at_beat("));
    t.send("1)\n");
    CHECK(t.wait_for("0.0\r\n"));
    REQUIRE(t.wait_for("> "));
    // A global.
    t.send("return type(ipai\t");
    CHECK(t.wait_for("ipairs"));
    t.send(")\n");
    CHECK(t.wait_for("function\r\n"));
    REQUIRE(t.wait_for("> "));
    t.send("\x04");
    CHECK(t.exit_status() == 0);
}

TEST_CASE("Ctrl-C interrupts a running chunk and the REPL goes on") {
    if (!std::getenv("DUET_EXE")) {
        MESSAGE("DUET_EXE is not set: run through ctest");
        return;
    }
    Terminal t;
    REQUIRE(t.wait_for("> "));
    t.send("while true do end\n");
    usleep(300000);  // let the loop start
    t.send("\x03");  // Ctrl-C: the terminal sends SIGINT
    CHECK(t.wait_for("interrupted!"));
    REQUIRE(t.wait_for("> "));
    t.send("return 6 * 7\n");
    CHECK(t.wait_for("42\r\n"));  // the state is still good
    REQUIRE(t.wait_for("> "));
    t.send("\x04");
    CHECK(t.exit_status() == 0);
}

TEST_CASE("Ctrl-C interrupts a long C++ call (viewer.render's frames) once, and the REPL goes on" * doctest::test_suite("needs_gl")) {
    if (!std::getenv("DUET_EXE")) {
        MESSAGE("DUET_EXE is not set: run through ctest");
        return;
    }
    Terminal t;
    REQUIRE(t.wait_for("> "));
    t.send("viewer = require 'viewer'; m = viewer.mannequin{seconds = 600}\n");
    REQUIRE(t.wait_for("> "));
    // Without an OpenGL context the render fails at once and says so: then there is nothing to test.
    t.send("ok, e = pcall(viewer.render, {leader = m, frames = os.getenv('HOME') .. '/f', size = {64, 36}, quiet = true})"
           " print('render:', ok, e)\n");
    usleep(1500000);  // 18000 frames: minutes of work, well under way
    t.send("\x03");
    REQUIRE(t.wait_for("render:\t"));  // the output, not the echo of the line
    REQUIRE(t.wait_for("\r\n"));
    if (t.output().find("cannot create an OpenGL") != std::string::npos) duet::test::skip("no OpenGL context");
    CHECK(t.output().find("render:\tfalse\tinterrupted!") != std::string::npos);  // from the frame loop, caught by the pcall
    REQUIRE(t.wait_for("> "));
    t.send("return 'after'\n");  // no second "interrupted!" from the Lua hook
    CHECK(t.wait_for("after\r\n"));
    CHECK(t.output().find("interrupted!", t.output().find("render:\tfalse\tinterrupted!") + 20) == std::string::npos);
    REQUIRE(t.wait_for("> "));
    t.send("\x04");
    CHECK(t.exit_status() == 0);
}
