// plan:check — the places a plan leaves the rules.
#include "check.h"
#include "danceplan_test.h"
#include "generate.h"
#include "steady_song.h"

using namespace duet;
using namespace duet::danceplan;
using namespace dptest;

namespace {
// media/salsa's rules and moves and a plan generated from them (seed 9) that checks clean.
struct SalsaPlan {
    Rules rules = rules_file(source_file("media/salsa/rules.xml"));
    MoveSet moves = moves_file(source_file("media/salsa/moves.xml"));
    DancePlan plan;
    SalsaPlan() {
        GenerateOptions o;
        o.seed = 9;
        plan = generate(steady_song(180, 200), rules, moves, o);
        plan.source = "p.xml";
        REQUIRE(check_plan(plan, rules, moves).empty());
    }
};
} // namespace

TEST_CASE("check finds edits that leave the rules") {
    SalsaPlan f;
    Rules& r = f.rules;
    const MoveSet& m = f.moves;
    const DancePlan& p = f.plan;

    DancePlan a = p;
    a.beats[1].leader->x = 99;
    auto problems = check_plan(a, r, m);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].message.find("p.xml: beat 2: leader step Foot=1 X=99 Z=20 Rot=0 IK=None differs from Mambo beat 2") == 0);

    DancePlan b = p;
    b.beats.erase(b.beats.begin() + 3);  // a gap and a cut move
    problems = check_plan(b, r, m);
    CHECK(problems.size() >= 2);

    DancePlan c = p;
    c.beats[0].partner->move = "Rumba_P";
    problems = check_plan(c, r, m);
    REQUIRE(!problems.empty());
    CHECK(problems[0].message == "p.xml: beat 1: partner move Rumba_P is no <Match> of leader move Mambo");

    DancePlan d = p;
    d.moves += 1;
    problems = check_plan(d, r, m);
    REQUIRE(problems.size() == 1);
    CHECK(!problems[0].error());
}

// The partner steps are compared with the moves file one field at a time (check.cpp, compare() and
// partner()): each field changed alone is an error naming the partner, at that beat.
TEST_CASE("check refuses a partner step whose X, Z, IK or MoveBeat leaves the moves file") {
    SalsaPlan f;
    Rules& r = f.rules;
    const MoveSet& m = f.moves;
    const DancePlan& p = f.plan;
    REQUIRE(p.beats[2].partner);

    auto only_partner_error_at_beat_3 = [&](const DancePlan& bad, const std::string& what) {
        auto problems = check_plan(bad, r, m);
        INFO(what);
        REQUIRE(!problems.empty());
        CHECK(problems[0].error());
        CHECK(problems[0].message.find("p.xml: beat 3: partner ") == 0);
        CHECK(problems[0].message.find(what) != std::string::npos);
    };
    DancePlan x = p;
    x.beats[2].partner->x += 7;
    only_partner_error_at_beat_3(x, "X=" + format_number(x.beats[2].partner->x));
    DancePlan z = p;
    z.beats[2].partner->z -= 5;
    only_partner_error_at_beat_3(z, "Z=" + format_number(z.beats[2].partner->z));
    DancePlan ik = p;
    IKState& k = ik.beats[2].partner->ik;
    k.hand = k.hand == IKHand::Left ? IKHand::Right : IKHand::Left;
    only_partner_error_at_beat_3(ik, std::string("IK=") + ik_hand_name(k.hand));
    DancePlan beat = p;
    beat.beats[2].partner->beat_in_move += 1;
    only_partner_error_at_beat_3(beat, "partner MoveBeat=" + std::to_string(move_beat(*beat.beats[2].partner)) +
                                           " differs from the leader's " + std::to_string(move_beat(*p.beats[2].leader)));
}

// Active="False" takes a move out of generation; a plan that still dances it is refused.
TEST_CASE("check refuses a leader move that the rules mark inactive") {
    SalsaPlan f;
    Rules& r = f.rules;
    const MoveSet& m = f.moves;
    const DancePlan& p = f.plan;
    // The plan's second move (after the first one's 8 beats) made inactive.
    REQUIRE(p.beats.size() > 8);
    REQUIRE(p.beats[8].leader);
    REQUIRE(p.beats[8].leader->beat_in_move == 0);
    const std::string second = p.beats[8].leader->move;
    r.graph[size_t(r.index(second))].active = false;
    auto problems = check_plan(p, r, m);
    const std::string want = "p.xml: beat 9: leader move " + second + " is not Active in ";
    CHECK(std::any_of(problems.begin(), problems.end(), [&](const Problem& q) { return q.error() && q.message.find(want) == 0; }));
}
