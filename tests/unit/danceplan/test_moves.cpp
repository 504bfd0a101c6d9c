// The moves file's beats: the file counts a move's beats from 1 (Beat="3", Beat="4.5"), the types
// from 0 (MoveStep::beat_in_move, Move::step_on, PlanStep::beat_in_move), and the plan file and
// messages count from 1 again. Each conversion is checked on a move whose steps are all different,
// so a beat read or written one off lands on another step.
#include "check.h"
#include "danceplan_test.h"
#include "generate.h"
#include "plan_xml.h"
#include "steady_song.h"

using namespace duet;
using namespace duet::danceplan;

namespace {

// Six beats: steps on 1, 3, 4, the "and" after 4, and 6; none on 2 and 5. Every step points
// another way, so each beat's step is told apart by its coordinates.
const char* const kHop =
    "<MoveDetails>\n"
    "<Leader Total=\"1\">\n"
    "<Move Type=\"Hop\" SizeX=\"20\" SizeZ=\"10\" Beats=\"6\">\n"
    "<Step Foot=\"0\" DirX=\"1\" DirZ=\"0\" Rot=\"0\" Beat=\"1\" />\n"
    "<Step Foot=\"1\" DirX=\"0\" DirZ=\"1\" Rot=\"0\" Beat=\"3\" />\n"
    "<Step Foot=\"0\" DirX=\"-1\" DirZ=\"0\" Rot=\"0\" Beat=\"4\" />\n"
    "<Step Foot=\"1\" DirX=\"1\" DirZ=\"-1\" Rot=\"0\" Beat=\"4.5\" />\n"
    "<Step Foot=\"0\" DirX=\"0\" DirZ=\"-1\" Rot=\"0\" Beat=\"6\" />\n"
    "</Move>\n"
    "</Leader>\n"
    "<Partner Total=\"1\">\n"
    "<Move Type=\"Hop_P\" SizeX=\"20\" SizeZ=\"10\" Beats=\"6\">\n"
    "<Step Foot=\"1\" DirX=\"-1\" DirZ=\"0\" Rot=\"0\" Beat=\"1\" />\n"
    "<Step Foot=\"0\" DirX=\"0\" DirZ=\"-1\" Rot=\"0\" Beat=\"3\" />\n"
    "<Step Foot=\"1\" DirX=\"1\" DirZ=\"0\" Rot=\"0\" Beat=\"4\" />\n"
    "<Step Foot=\"0\" DirX=\"-1\" DirZ=\"1\" Rot=\"0\" Beat=\"4.5\" />\n"
    "<Step Foot=\"1\" DirX=\"0\" DirZ=\"1\" Rot=\"0\" Beat=\"6\" />\n"
    "</Move>\n"
    "</Partner>\n"
    "</MoveDetails>\n";

const char* const kHopRules =
    "<DanceRules><MoveGraph><Move Type=\"Hop\" Active=\"True\" IK=\"Off\">"
    "<Edges><Edge Type=\"Hop\" /></Edges><Matches><Match Type=\"Hop_P\" /></Matches>"
    "</Move></MoveGraph></DanceRules>";

} // namespace

TEST_CASE("a moves file's Beat=\"3\" is beat_in_move 2, its Beat=\"4.5\" the \"and\" after beat_in_move 3") {
    const MoveSet m = load_moves(kHop, "hop.xml");
    const Move& hop = *m.leader("Hop");
    REQUIRE(hop.beats == 6);

    const MoveStep* third = hop.step_on(2);
    REQUIRE(third);
    CHECK(third->beat_in_move == 2);
    CHECK(!third->half);
    CHECK((third->foot == kFootRight && third->dir_x == 0 && third->dir_z == 1));
    CHECK(third->line == 5);  // the <Step Beat="3"> line
    CHECK(move_beat(*third) == 3);
    CHECK(beat_attribute(*third) == "3");
    CHECK(hop.step_on(0)->dir_x == 1);   // Beat="1"
    CHECK(hop.step_on(3)->dir_x == -1);  // Beat="4"
    CHECK(hop.step_on(5)->dir_z == -1);  // Beat="6", the last
    CHECK(!hop.step_on(1));              // no step on Beat="2"
    CHECK(!hop.step_on(4));              // nor on Beat="5"
    CHECK(!hop.step_on(-1));
    CHECK(!hop.step_on(6));

    const MoveStep* and4 = hop.and_step_after(3);
    REQUIRE(and4);
    CHECK(and4->beat_in_move == 3);
    CHECK(and4->half);
    CHECK((and4->foot == kFootRight && and4->dir_x == 1 && and4->dir_z == -1));
    CHECK(beat_attribute(*and4) == "4.5");
    for (int b : {-1, 0, 1, 2, 4, 5, 6}) CHECK(!hop.and_step_after(b));

    const PlanStep s = resolve_step_on(hop, 2);
    CHECK(s.move == "Hop");
    CHECK(s.beat_in_move == 2);
    CHECK(move_beat(s) == 3);
    CHECK((s.foot == kFootRight && s.x == 0 && s.z == 10));
    const PlanStep none = resolve_step_on(hop, 4);
    CHECK((none.foot == kFootNone && none.beat_in_move == 4));
    const auto half = resolve_and_step_after(hop, 3);
    REQUIRE(half);
    CHECK((half->beat_in_move == 3 && half->foot == kFootRight && half->x == 20 && half->z == -10));
    CHECK(!resolve_and_step_after(hop, 2));
}

TEST_CASE("a generated plan writes the moves file's Beat as MoveBeat, and checks clean against it") {
    const MoveSet m = load_moves(kHop, "hop.xml");
    const Rules r = load_rules(kHopRules, "hop_rules.xml");
    GenerateOptions o;
    o.seed = 1;
    const DancePlan p = generate(steady_song(120, 12), r, m, o);
    REQUIRE(p.beats.size() == 12);  // the move twice
    for (size_t i = 0; i < p.beats.size(); ++i) {
        CAPTURE(i);
        REQUIRE(p.beats[i].leader);
        REQUIRE(p.beats[i].partner);
        CHECK(p.beats[i].leader->beat_in_move == int(i % 6));
        CHECK(p.beats[i].partner->beat_in_move == int(i % 6));
        CHECK(bool(p.beats[i].leader_and) == (i % 6 == 3));
    }
    // The second Hop's Beat="3" on song beat 8 (DanceBeat 9), its Beat="4.5" inside DanceBeat 10.
    const std::string text = save_plan(p);
    CHECK(text.find("<LeaderStep DanceBeat=\"9\" ParentMove=\"Hop\" MoveBeat=\"3\" Foot=\"1\" X=\"0\" Z=\"10\"") != std::string::npos);
    CHECK(text.find("<PartnerStep ParentMove=\"Hop_P\" Foot=\"0\" X=\"0\" Z=\"-10\"") != std::string::npos);
    const size_t beat10 = text.find("<LeaderStep DanceBeat=\"10\" ParentMove=\"Hop\" MoveBeat=\"4\" Foot=\"0\" X=\"-20\" Z=\"0\"");
    REQUIRE(beat10 != std::string::npos);
    CHECK(text.find("<AndStep ParentMove=\"Hop\" Foot=\"1\" X=\"20\" Z=\"-10\"", beat10) < text.find("</LeaderStep>", beat10));
    CHECK(text.find("<LeaderStep DanceBeat=\"11\" ParentMove=\"Hop\" MoveBeat=\"5\" Foot=\"2\"") != std::string::npos);

    const DancePlan back = load_plan(text, "hop_plan.xml");
    CHECK(back == p);
    CHECK(check_plan(back, r, m).empty());
}
