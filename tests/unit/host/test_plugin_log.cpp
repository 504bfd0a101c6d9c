// duet::PluginLog: a plug-in's warnings reach the host's duet.log/1 service with its source,
// and standard error (in the host's format) when there is no service.
#include <doctest/doctest.h>

#include "duet/plugin_log.h"

#include <cstdio>
#include <cstring>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

struct Logged {
    int level;
    std::string source, message;
};
std::vector<Logged> g_logged;

void record(int level, const char* source, const char* message) { g_logged.push_back({level, source, message}); }
const duet_log_v1 kService{record};

const void* get_service(const duet_host*, const char* id) { return std::strcmp(id, "duet.log/1") == 0 ? &kService : nullptr; }
const void* no_service(const duet_host*, const char*) { return nullptr; }

// What `write` prints to standard error while it runs.
template <class F> std::string captured_stderr(F&& write) {
    std::fflush(stderr);
    char path[] = "/tmp/duet-plugin-log-XXXXXX";
    const int fd = mkstemp(path);
    REQUIRE(fd >= 0);
    const int saved = dup(2);
    dup2(fd, 2);
    write();
    std::fflush(stderr);
    dup2(saved, 2);
    close(saved);
    std::string text(4096, '\0');
    text.resize(size_t(pread(fd, text.data(), text.size(), 0)));
    close(fd);
    unlink(path);
    return text;
}

} // namespace

TEST_CASE("a plug-in's warnings go through the host's log service, with the plug-in's name") {
    duet_host host{};
    host.get_service = get_service;
    duet::PluginLog log("example");
    g_logged.clear();
    log.attach(&host);
    log.warn("a move nobody leads");
    log.info("loaded");
    REQUIRE(g_logged.size() == 2);
    CHECK(g_logged[0].level == DUET_LOG_WARN);
    CHECK(g_logged[0].source == "example");
    CHECK(g_logged[0].message == "a move nobody leads");
    CHECK(g_logged[1].level == DUET_LOG_INFO);
    log.detach();
    const std::string err = captured_stderr([&] { log.warn("after deinit"); });
    CHECK(g_logged.size() == 2);
    CHECK(err == "duet: warning: example: after deinit\n");
}

TEST_CASE("without a log service, warnings still reach standard error and debug notes do not") {
    duet_host host{};
    host.get_service = no_service;
    duet::PluginLog log("example");
    log.attach(&host);
    const std::string err = captured_stderr([&] {
        log.write(DUET_LOG_DEBUG, "noise");
        log.write(DUET_LOG_ERROR, "broken");
    });
    CHECK(err == "duet: error: example: broken\n");
}
