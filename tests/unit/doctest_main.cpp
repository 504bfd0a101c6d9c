// The one main() of every doctest unit test executable.
//
// Cases that need data or a tool live in test suites named needs_<what> (tests/unit/test_support.h):
// ctest runs each such suite as its own test (duet_add_test NEEDS, tests/CMakeLists.txt), where a
// missing need exits 77 and is reported as skipped. Without a --test-suite / --test-case filter on
// the command line, those suites are left out here, so one missing need never ends the whole run.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
    bool filtered = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        for (const char* f : {"-ts=", "--test-suite=", "-tc=", "--test-case=", "-sf=", "--source-file="})
            if (a.rfind(f, 0) == 0) filtered = true;
    }
    doctest::Context context;
    if (!filtered) context.addFilter("test-suite-exclude", "needs_*");
    context.applyCommandLine(argc, argv);
    const int result = context.run();
    if (!filtered && !context.shouldExit())
        std::fprintf(stderr, "(the needs_* suites run as their own ctest tests: ctest -N | grep needs_)\n");
    return result;
}
