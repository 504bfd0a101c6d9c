// Known answers on the thesis' appendix files, loaded exactly as printed.
#include "danceplan_test.h"
#include "model.h"
#include "plan_xml.h"

using namespace duet;
using namespace duet::danceplan;
using namespace dptest;

TEST_CASE("the appendix rules load as printed" * doctest::test_suite("needs_appendix")) {
    REQUIRE_SHARED();
    Rules r = rules_file(appendix("rules.xml"));
    CHECK(r.names() == std::vector<std::string>{"Mambo", "Rumba", "Cumbia", "Diagonal", "Pasito", "TurnRight"});
    CHECK(r.find("Mambo")->edges.size() == 6);
    CHECK(r.find("TurnRight")->matches.size() == 2);
    CHECK(r.find("TurnRight")->matches[1].name == "TurnRight_P");
    CHECK(r.category_names() == std::vector<std::string>{"Intro", "Beginning", "Middle", "Ending"});
    const Combo& intro = r.categories[0].combos[0];
    CHECK(intro.name == "Standard");
    REQUIRE(intro.moves.size() == 4);
    CHECK(intro.moves[0].times == 2);
    CHECK(intro.moves[1].type == "RightTurn");  // the slip, kept as printed
    CHECK(intro.moves[1].line == 67);
    // Two count attributes disagree with what they count: warnings, not refusals.
    REQUIRE(r.problems.size() == 2);
    CHECK(r.problems[0].message == appendix("rules.xml") + ":65: <Combo Name=\"Standard\">: Moves=\"5\" but it holds 4 <Move> elements");
    CHECK(!r.problems[0].error());
}

TEST_CASE("the appendix moves resolve to the coordinates docs/formats.md works out" * doctest::test_suite("needs_appendix")) {
    REQUIRE_SHARED();
    MoveSet m = moves_file(appendix("moves.xml"));
    CHECK(m.leader_names().size() == 6);
    CHECK(m.partner_names().size() == 6);
    CHECK(m.problems.empty());
    const Move& mambo = *m.leader("Mambo");
    // Beats 1..4 of the file are beat_in_move 0..3.
    PlanStep s1 = resolve_step_on(mambo, 0), s2 = resolve_step_on(mambo, 1), s3 = resolve_step_on(mambo, 2), s4 = resolve_step_on(mambo, 3);
    CHECK((s1.foot == 0 && s1.x == 20 && s1.z == -20));
    CHECK((s2.foot == 1 && s2.x == -20 && s2.z == 20));
    CHECK((s3.foot == 0 && s3.x == 0 && s3.z == -20));
    CHECK((s4.foot == 2 && s4.x == 0 && s4.z == 0));
    PlanStep c1 = resolve_step_on(*m.leader("Cumbia"), 0);  // Dir (-1,-1), Override (35,15)
    CHECK((c1.x == -35 && c1.z == -15 && c1.rot == 90));
    CHECK(!std::signbit(resolve_step_on(*m.leader("Cumbia"), 2).x));  // 0 * SizeX 0 is 0, never -0
    CHECK(resolve_step_on(*m.leader("TurnRight"), 1).rot == -179);
    PlanStep p1 = resolve_step_on(*m.partner("Mambo_P"), 0);
    CHECK(p1.ik.hand == IKHand::Both);
    CHECK(p1.ik.target == "Opposite");
    CHECK(resolve_step_on(*m.partner("Cumbia_P"), 0).ik.hand == IKHand::Left);
    CHECK(resolve_step_on(*m.partner("TurnRight_P"), 0).ik.hand == IKHand::None);
    CHECK(m.partner("Mambo") == nullptr);
    CHECK(m.leader("Mambo_P") == nullptr);
}

TEST_CASE("lint on the appendix files: the RightTurn slip, the counts, the missing edge, the turns" * doctest::test_suite("needs_appendix")) {
    REQUIRE_SHARED();
    Rules r = rules_file(appendix("rules.xml"));
    MoveSet m = moves_file(appendix("moves.xml"));
    auto problems = lint(r, m);
    CHECK(!has_errors(problems));
    std::vector<std::string> messages;
    for (auto& p : problems) messages.push_back(p.message);
    std::string path = appendix("rules.xml");
    CHECK(std::count(messages.begin(), messages.end(),
                     path + ":67: <Move Type=\"RightTurn\"> in combination Intro/Standard: RightTurn: no such move; "
                            "did you mean TurnRight? (the combination is skipped)") == 1);
    CHECK(std::count(messages.begin(), messages.end(),
                     path + ":81: <Combo Name=\"Standard\"> of category Middle: no <Edge> joins TurnRight to Cumbia") == 1);
    // The two turns: TurnRight's -179, -179 make 358 degrees; TurnRight_P ends on those two steps,
    // her right foot still turned 179 degrees from her left (issue 17's turn check).
    const std::string moves_path = appendix("moves.xml");
    CHECK(std::count(messages.begin(), messages.end(),
                     moves_path + ":104: <Move Type=\"TurnRight\">: TurnRight ends at -358 degrees, not -360 (its steps' Rot "
                                  "should add up to whole quarter turns: a box, a place change, a spin)") == 1);
    CHECK(std::count(messages.begin(), messages.end(),
                     moves_path + ":248: <Move Type=\"TurnRight_P\">: TurnRight_P: its feet end turned 179 degrees apart "
                                  "(expected side by side, turned the same way, to start the next move)") == 1);
    // Both spin a left foot 358 degrees in one step, which the footplans would dance as 2 the
    // other way (move_end.h: step_turn_problem).
    CHECK(std::count_if(messages.begin(), messages.end(), [](const std::string& msg) {
              return msg.find("the left foot turns 358 degrees in one step, at most 180") != std::string::npos;
          }) == 2);
    CHECK(problems.size() == 8);
    // The Intro combination is skipped, the others are usable.
    Model model = build_model(r, m);
    CHECK(model.categories[0].empty());
    REQUIRE(model.categories[3].size() == 1);
    CHECK(model.categories[3][0].beats == 32);
    CHECK(model.ending == 3);
}

TEST_CASE("the appendix plan loads unchanged and saves back byte for byte" * doctest::test_suite("needs_appendix")) {
    REQUIRE_SHARED();
    std::string bytes = read_file(appendix("danceplan.xml"));
    DancePlan p = load_plan(bytes, "danceplan.xml");
    CHECK(p.moves == 6);
    CHECK(p.beats_per_second == 1);
    CHECK(!p.seed);
    REQUIRE(p.beats.size() == 16);
    const PlanBeat& b9 = p.beats[8];
    CHECK(b9.song_beat == 8);  // DanceBeat 9
    CHECK(b9.line == 27);
    CHECK(b9.leader->move == "Mambo");
    CHECK(b9.leader->beat_in_move == 0);  // MoveBeat 1
    CHECK(b9.partner->move == "TurnRight");
    CHECK(b9.partner->beat_in_move == 0);
    CHECK(b9.partner->ik.hand == IKHand::None);
    CHECK(p.beats[0].partner->ik.hand == IKHand::Both);
    CHECK(p.beats[14].partner->rot == -179);
    CHECK(p.time_of(p.beats[3]) == 3.0);
    CHECK(save_plan(p) == bytes);
}
