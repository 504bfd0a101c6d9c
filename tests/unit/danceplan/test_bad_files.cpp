// Every broken file in tests/fixtures/bad/xml gives exactly the message in its .expected file.
//
// The file's name says what it is: rules_*.xml is read as rules and linted against the
// thesis' salsa moves, moves_*.xml as moves linted against its rules, plan_*.xml as a
// plan checked against both. An .expected file holds one line, "error: <message>" (a refusal
// when reading, or an error of lint/check) or "warning: <message>" (reported; then there must
// be no error at all).
#include <filesystem>
#include <fstream>

#include "check.h"
#include "danceplan_test.h"
#include "model.h"
#include "plan_xml.h"

using namespace duet;
using namespace duet::danceplan;

namespace {

std::string read_rel(const std::string& rel) { return read_file(dptest::source_file(rel)); }

// What reading and checking a fixture reports, as "error: ..." / "warning: ..." lines.
std::vector<std::string> findings(const std::string& rel) {
    std::string name = std::filesystem::path(rel).filename().string();
    std::vector<Problem> problems;
    try {
        std::string bytes = read_rel(rel);
        // The thesis' salsa set, frozen (tests/fixtures/salsa_thesis/README.md).
        const std::string rules_path = "tests/fixtures/salsa_thesis/rules.xml", moves_path = "tests/fixtures/salsa_thesis/moves.xml";
        if (name.rfind("rules_", 0) == 0) {
            problems = lint(load_rules(bytes, rel), load_moves(read_rel(moves_path), moves_path));
        } else if (name.rfind("moves_", 0) == 0) {
            problems = lint(load_rules(read_rel(rules_path), rules_path), load_moves(bytes, rel));
        } else {
            DancePlan p = load_plan(bytes, rel);
            problems = check_plan(p, load_rules(read_rel(rules_path), rules_path), load_moves(read_rel(moves_path), moves_path));
        }
    } catch (const Error& e) {
        return {std::string("error: ") + e.what()};
    }
    std::vector<std::string> out;
    for (const Problem& p : problems) out.push_back((p.error() ? "error: " : "warning: ") + p.message);
    return out;
}

} // namespace

TEST_CASE("every broken file gives its exact message") {
    const std::string dir = "tests/fixtures/bad/xml";
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(dptest::source_file(dir)))
        if (e.path().extension() == ".xml") files.push_back(e.path().filename().string());
    std::sort(files.begin(), files.end());
    REQUIRE(files.size() >= 40);
    for (const std::string& f : files) {
        std::string rel = dir + "/" + f;
        CAPTURE(rel);
        std::string expected_path = dptest::source_file(dir + "/" + f.substr(0, f.size() - 4) + ".expected");
        std::ifstream in(expected_path);
        std::string expected;
        std::getline(in, expected);
        std::vector<std::string> got = findings(rel);
        std::string all;
        for (auto& g : got) all += "\n  " + g;
        CAPTURE(all);
        REQUIRE(!expected.empty());
        CHECK(std::count(got.begin(), got.end(), expected) == 1);
        if (expected.rfind("warning: ", 0) == 0)
            CHECK(std::none_of(got.begin(), got.end(), [](const std::string& g) { return g.rfind("error: ", 0) == 0; }));
    }
}

TEST_CASE("the project's salsa files lint clean") {
    auto problems = lint(load_rules(read_rel("media/salsa/rules.xml"), "media/salsa/rules.xml"),
                         load_moves(read_rel("media/salsa/moves.xml"), "media/salsa/moves.xml"));
    for (auto& p : problems) MESSAGE(p.message);
    CHECK(problems.empty());
}
