// plan:check — the places a plan leaves the rules.
#include "check.h"
#include "danceplan_test.h"
#include "generate.h"
#include "steady_song.h"

using namespace duet;
using namespace duet::danceplan;
using namespace dptest;

TEST_CASE("check finds edits that leave the rules") {
    Rules r = rules_file(source_file("media/salsa/rules.xml"));
    MoveSet m = moves_file(source_file("media/salsa/moves.xml"));
    GenerateOptions o;
    o.seed = 9;
    DancePlan p = generate(steady_song(180, 200), r, m, o);
    p.source = "p.xml";
    REQUIRE(check_plan(p, r, m).empty());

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
