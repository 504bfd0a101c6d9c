// Where a move leaves the dancer (move_end.h), and the two lint checks built on it, on
// media/salsa's moves and on hand-written ones.
#include "danceplan_test.h"
#include "move_end.h"

#include "duet/footplan_convert.h"

using namespace duet;
using namespace duet::danceplan;
using dptest::moves_file;
using dptest::source_file;

namespace {

const MoveSet& salsa() {
    static const MoveSet m = moves_file(source_file("media/salsa/moves.xml"));
    return m;
}

// A one-move moves file: the leader's steps, the body of <Move Type="Spin">.
MoveSet one_move(const std::string& steps) {
    return load_moves("<MoveDetails>\n<Leader Total=\"1\">\n<Move Type=\"Spin\" SizeX=\"20\" SizeZ=\"20\" Beats=\"4\">\n" + steps +
                          "</Move>\n</Leader>\n<Partner Total=\"0\">\n</Partner>\n</MoveDetails>\n",
                      "spin.xml");
}

} // namespace

TEST_CASE("move_end: the basic returns, a spin turns 360 degrees, the cross-body lead changes places") {
    const MoveEnd basic = move_end(*salsa().leader("Mambo"));
    CHECK(basic.x == doctest::Approx(0));
    CHECK(basic.z == doctest::Approx(0));
    CHECK(basic.yaw == doctest::Approx(0));
    const MoveEnd spin = move_end(*salsa().partner("PartnerRightTurn_P"));
    CHECK(spin.yaw == doctest::Approx(-360));  // the sum along the support feet, not the wrapped 0
    CHECK(spin.feet_apart_deg == doctest::Approx(0));
    const MoveEnd cbl = move_end(*salsa().leader("CrossBodyLead"));
    CHECK(cbl.yaw == doctest::Approx(180));
    CHECK(cbl.x == doctest::Approx(20));
    CHECK(cbl.z == doctest::Approx(-40));
}

TEST_CASE("turn_problem: a spin of 350 degrees is named, a full one is not") {
    const std::string start = "<Step Foot=\"1\" DirX=\"0\" DirZ=\"1\" Rot=\"-120\" Beat=\"1\" />\n"
                              "<Step Foot=\"0\" DirX=\"0\" DirZ=\"-1\" Rot=\"-120\" Beat=\"2\" />\n";
    const MoveSet full = one_move(start + "<Step Foot=\"1\" DirX=\"0\" DirZ=\"1\" Rot=\"-120\" Beat=\"3\" />\n"
                                          "<Step Foot=\"0\" DirX=\"0\" DirZ=\"-1\" Rot=\"0\" Beat=\"4\" />\n");
    CHECK_FALSE(turn_problem(full.moves[0], full.path));
    const MoveSet short_turn = one_move(start + "<Step Foot=\"1\" DirX=\"0\" DirZ=\"1\" Rot=\"-110\" Beat=\"3\" />\n"
                                                "<Step Foot=\"0\" DirX=\"0\" DirZ=\"-1\" Rot=\"0\" Beat=\"4\" />\n");
    const auto p = turn_problem(short_turn.moves[0], short_turn.path);
    REQUIRE(p);
    CHECK_FALSE(p->error());
    CHECK(p->message == "spin.xml:3: <Move Type=\"Spin\">: Spin ends at -350 degrees, not -360 (its steps' Rot should add up to "
                        "whole quarter turns: a box, a place change, a spin)");
    const MoveSet open = one_move(start + "<Step Foot=\"1\" DirX=\"0\" DirZ=\"1\" Rot=\"-120\" Beat=\"4\" />\n");
    const auto apart = turn_problem(open.moves[0], open.path);
    REQUIRE(apart);  // the left foot at -240, the right at -360
    CHECK(apart->message.find("its feet end turned 120 degrees apart") != std::string::npos);
}

TEST_CASE("pair_problem: a place change needs her place change too") {
    const Move& cbl = *salsa().leader("CrossBodyLead");
    CHECK_FALSE(pair_problem(cbl, *salsa().partner("CrossBodyLead_P"), kPartnerDistance, "r.xml:1: <Match>"));
    CHECK_FALSE(pair_problem(*salsa().leader("Enchufla"), *salsa().partner("Enchufla_P"), kPartnerDistance, "r.xml:1: <Match>"));
    const auto p = pair_problem(cbl, *salsa().partner("Mambo_P"), kPartnerDistance, "r.xml:1: <Match Type=\"Mambo_P\"> of CrossBodyLead");
    REQUIRE(p);
    CHECK(p->message == "r.xml:1: <Match Type=\"Mambo_P\"> of CrossBodyLead: Mambo_P after CrossBodyLead: the partner ends 126 cm "
                        "from where the leader faces, turned -180 degrees from facing him (expected 70 cm apart, face to face, as "
                        "they started)");
    // A spin returns: any basic goes with it.
    CHECK_FALSE(pair_problem(*salsa().leader("HookTurn"), *salsa().partner("SuzieQ_P"), kPartnerDistance, "r.xml:1"));
}

TEST_CASE("move_end counts the steps on the \"and\": a turn finished on a half beat is whole") {
    // The third turning step falls on 2.5: without it the move would end at -240 degrees.
    const MoveSet m = one_move("<Step Foot=\"1\" DirX=\"0\" DirZ=\"1\" Rot=\"-120\" Beat=\"1\" />\n"
                               "<Step Foot=\"0\" DirX=\"0\" DirZ=\"-1\" Rot=\"-120\" Beat=\"2\" />\n"
                               "<Step Foot=\"1\" DirX=\"0\" DirZ=\"1\" Rot=\"-120\" Beat=\"2.5\" />\n"
                               "<Step Foot=\"0\" DirX=\"0\" DirZ=\"-1\" Rot=\"0\" Beat=\"4\" />\n");
    REQUIRE(m.moves.size() == 1);
    CHECK(move_end(m.moves[0]).yaw == doctest::Approx(-360));
    CHECK_FALSE(turn_problem(m.moves[0], m.path));
}

TEST_CASE("step_turn_problem: a foot turning more than half a turn in one step is named, at its line") {
    // Three Rot="-120" steps spin 360 degrees, but the left foot on beat 2 turns from 0 to -240
    // (the right foot's -120 and its own -120): the footplans would turn it 120 the other way.
    const MoveSet three = one_move("<Step Foot=\"1\" DirX=\"0\" DirZ=\"1\" Rot=\"-120\" Beat=\"1\" />\n"
                                   "<Step Foot=\"0\" DirX=\"0\" DirZ=\"-1\" Rot=\"-120\" Beat=\"2\" />\n"
                                   "<Step Foot=\"1\" DirX=\"0\" DirZ=\"1\" Rot=\"-120\" Beat=\"3\" />\n"
                                   "<Step Foot=\"0\" DirX=\"0\" DirZ=\"-1\" Rot=\"0\" Beat=\"4\" />\n");
    CHECK_FALSE(turn_problem(three.moves[0], three.path));  // it does end turned 360
    const auto p = step_turn_problem(three.moves[0], three.path);
    REQUIRE(p);
    CHECK_FALSE(p->error());
    CHECK(p->message == "spin.xml:5: <Move Type=\"Spin\">: beat 2: the left foot turns 240 degrees in one step, at most 180 (a spin "
                        "is several steps: add steps on the \"and\", Beat=\"N.5\")");
    // The same spin in six steps of 60 degrees (each foot turns 120 a step) is fine.
    std::string six;
    for (int i = 0; i < 6; ++i)
        six += "<Step Foot=\"" + std::to_string(1 - i % 2) + "\" DirX=\"0\" DirZ=\"" + (i % 2 ? "-1" : "1") + "\" Rot=\"-60\" Beat=\"" +
               std::to_string(1 + i / 2) + (i % 2 ? ".5" : "") + "\" />\n";
    const MoveSet spread = one_move(six + "<Step Foot=\"1\" DirX=\"0\" DirZ=\"1\" Rot=\"0\" Beat=\"4\" />\n");
    REQUIRE(spread.moves[0].steps.size() == 7);
    CHECK(move_end(spread.moves[0]).yaw == doctest::Approx(-360));
    CHECK_FALSE(turn_problem(spread.moves[0], spread.path));
    CHECK_FALSE(step_turn_problem(spread.moves[0], spread.path));
    // A turn on the "and" counts in its place: 170 on beat 1, then 200 on 1.5 is named there.
    const MoveSet half = one_move("<Step Foot=\"1\" DirX=\"0\" DirZ=\"1\" Rot=\"170\" Beat=\"1\" />\n"
                                  "<Step Foot=\"0\" DirX=\"0\" DirZ=\"-1\" Rot=\"30\" Beat=\"1.5\" />\n"
                                  "<Step Foot=\"1\" DirX=\"0\" DirZ=\"1\" Rot=\"160\" Beat=\"4\" />\n");
    const auto h = step_turn_problem(half.moves[0], half.path);
    REQUIRE(h);
    CHECK(h->message.find("spin.xml:5: <Move Type=\"Spin\">: beat 1.5: the left foot turns 200 degrees in one step") == 0);
}

TEST_CASE("every move of every dance in media/ turns each foot at most half a turn a step") {
    for (const char* dance : {"salsa", "waltz", "cha-cha", "bachata", "merengue"}) {
        const MoveSet m = moves_file(source_file(std::string("media/") + dance + "/moves.xml"));
        for (const Move& mv : m.moves) {
            CAPTURE(mv.type);
            const auto p = step_turn_problem(mv, m.path);
            CHECK_MESSAGE(!p, (p ? p->message : std::string()));
        }
    }
}
