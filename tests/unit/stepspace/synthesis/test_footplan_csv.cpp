// The footplan CSV file: written, read back, and bad files refused with the place named.
#include <doctest/doctest.h>

#include "duet/footplan_convert.h"
#include "footplan_csv.h"
#include "test_plans.h"
#include "test_support.h"

#include "duet/error.h"
#include "duet/files.h"
#include "duet/motion.h"

#include <cmath>

using namespace duet;
using namespace duet::stepspace;

namespace {
DancerFootplan sample_plan() {
    const DancePlan plan = test::make_plan({{"Mambo", test::mambo(), "Mambo_P", test::mambo_p()},
                                            {"TurnRight", test::turn_right(), "Mambo_P", test::mambo_p()}});
    return make_footplans(plan, test::steady(180, 16), {}).footplan.leader;
}
std::string replace_line(std::string text, int line, const std::string& with) {
    size_t pos = 0;
    for (int i = 1; i < line; ++i) pos = text.find('\n', pos) + 1;
    const size_t end = text.find('\n', pos);
    return text.replace(pos, end - pos, with);
}
} // namespace

TEST_CASE("a footplan survives the CSV file to 1e-6") {
    const DancerFootplan fp = sample_plan();
    const std::string dir = test::temp_dir("footplan-csv");
    write_footplan_csv(dir + "/leader.footplan.csv", fp);
    const DancerFootplan back = read_footplan_csv(dir + "/leader.footplan.csv");
    CHECK(back.dancer == "leader");
    CHECK(back.duration == doctest::Approx(fp.duration));
    REQUIRE(back.steps.size() == fp.steps.size());
    for (size_t i = 0; i < fp.steps.size(); ++i) {
        const Footstep &a = fp.steps[i], &b = back.steps[i];
        CHECK(a.foot == b.foot);
        CHECK(a.beat == b.beat);
        CHECK(a.move == b.move);
        CHECK(std::abs(a.touch_down - b.touch_down) < 1e-6);
        CHECK(std::abs(a.lift_off - b.lift_off) < 1e-6);
        CHECK(std::abs(a.f1.x - b.f1.x) < 1e-6);
        CHECK(std::abs(a.sup.z - b.sup.z) < 1e-6);
        CHECK(std::abs(wrap_angle(a.f1.yaw - b.f1.yaw)) < 1e-7);
    }
    // Written again, the same bytes.
    CHECK(format_footplan_csv(back) == format_footplan_csv(fp));
    std::filesystem::remove_all(dir);
}

TEST_CASE("the file documents itself: a header comment block, then one row per footstep") {
    const DancerFootplan fp = sample_plan();
    const std::string text = format_footplan_csv(fp);
    CHECK(text.rfind("# duet footplan 1\n", 0) == 0);
    CHECK(text.find("# dancer: leader\n") != std::string::npos);
    CHECK(text.find("# left: 0.000000, -10.000000, 0.000000\n") != std::string::npos);
    CHECK(text.find("\nbeat,move,foot,start,lift_off,touch_down,end,f0_x") != std::string::npos);
    CHECK(text.find("\n1,Mambo,left,") != std::string::npos);
    size_t rows = 0;
    for (size_t p = text.find("\nbeat,"); (p = text.find('\n', p + 1)) != std::string::npos && p + 1 < text.size();) ++rows;
    CHECK(rows == fp.steps.size());
}

TEST_CASE("move names with commas or quotes are quoted and read back") {
    DancerFootplan fp = sample_plan();
    fp.steps[0].move = "Odd, \"name\"";
    const DancerFootplan back = parse_footplan_csv(format_footplan_csv(fp), "q.csv");
    CHECK(back.steps[0].move == "Odd, \"name\"");
}

TEST_CASE("bad footplan files: the message names the file, the line and what was expected") {
    const std::string good = format_footplan_csv(sample_plan());
    // Line 12 is the column header, 13 the first row.
    CHECK_THROWS_WITH_AS(parse_footplan_csv("nonsense\n", "a.csv"), doctest::Contains("a.csv:1:"), Error);
    CHECK_THROWS_WITH_AS(parse_footplan_csv("", "e.csv"), doctest::Contains("e.csv:1:"), Error);
    std::string row = good.substr(good.find("\n1,Mambo,left,") + 1);
    row = row.substr(0, row.find('\n'));
    CHECK_THROWS_WITH_AS(parse_footplan_csv(replace_line(good, 13, "1,Mambo,middle" + row.substr(row.find(",0"))), "b.csv"),
                         doctest::Contains("b.csv:13: field 3, foot 'middle' (expected left or right)"), Error);
    CHECK_THROWS_WITH_AS(parse_footplan_csv(replace_line(good, 13, "1,Mambo,left,0.5"), "c.csv"),
                         doctest::Contains("c.csv:13: 4 fields (expected 16"), Error);
    CHECK_THROWS_WITH_AS(parse_footplan_csv(replace_line(good, 13, row.substr(0, row.rfind(',') + 1) + "abc"), "d.csv"),
                         doctest::Contains("d.csv:13: 'abc' (expected a number: field 16, sup_yaw in degrees)"), Error);
    CHECK_THROWS_WITH_AS(parse_footplan_csv(replace_line(good, 8, "# nobody"), "f.csv"),
                         doctest::Contains("f.csv:12: the header comments lack 'dancer:'"), Error);
    CHECK_THROWS_WITH_AS(parse_footplan_csv(good.substr(0, good.find("\nbeat,") + 1), "g.csv"),
                         doctest::Contains("expected the column header"), Error);
    CHECK_THROWS_WITH_AS(read_footplan_csv("/nonexistent/dir/x.csv"), doctest::Contains("/nonexistent/dir/x.csv"), Error);
    // A number no footplan holds (found by fuzz_footplan: 2.2e57 cm was read, then written as garbage).
    CHECK_THROWS_WITH_AS(parse_footplan_csv(replace_line(good, 13, row.substr(0, row.rfind(',') + 1) + "2e57"), "h.csv"),
                         doctest::Contains("h.csv:13: '2e57' is out of range (expected field 16, sup_yaw in degrees, within +-1e9)"), Error);
}

TEST_CASE("a footplan whose numbers cannot be written is refused, never written as garbage") {
    DancerFootplan plan = sample_plan();
    plan.steps[0].f1.x = 3e40;
    CHECK_THROWS_WITH_AS(format_footplan_csv(plan), doctest::Contains("cannot be written (expected a number within +-1e9)"), Error);
}
