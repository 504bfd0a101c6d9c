// The second dance: a 3/4 waltz with box steps, generated on a 3/4 song.
#include "check.h"
#include "danceplan_test.h"
#include "generate.h"
#include "model.h"
#include "plan_properties.h"
#include "steady_song.h"

using namespace duet;
using namespace duet::danceplan;
using namespace dptest;

TEST_CASE("the waltz files lint clean") {
    Rules r = rules_file(source_file("media/waltz/rules.xml"));
    MoveSet m = moves_file(source_file("media/waltz/moves.xml"));
    auto problems = lint(r, m);
    for (auto& p : problems) MESSAGE(p.message);
    CHECK(problems.empty());
    CHECK(m.leader("Box")->beats == 6);
    CHECK(m.leader("ForwardHesitation")->beats == 3);
}

TEST_CASE("a box step closes: six relative steps bring both feet back where they started") {
    MoveSet m = moves_file(source_file("media/waltz/moves.xml"));
    for (const char* name : {"Box", "Box_P"}) {
        CAPTURE(name);
        // World positions with no turning: each step puts the active foot relative to the other.
        double left[2] = {0, 0}, right[2] = {0, 0};
        if (std::string(name) == "Box") left[1] = -20; else right[1] = 20;
        const Move& box = *m.find(name);
        for (int b = 0; b < box.beats; ++b) {
            PlanStep s = resolve_step_on(box, b);
            double* active = s.foot == kFootLeft ? left : right;
            double* support = s.foot == kFootLeft ? right : left;
            active[0] = support[0] + s.x;
            active[1] = support[1] + s.z;
        }
        CHECK(left[0] == 0);
        CHECK(right[0] == 0);
        CHECK(right[1] - left[1] == 20);
    }
}

TEST_CASE("waltz on a 3/4 song: 1000 seeds, every property, bars of three") {
    Rules r = rules_file(source_file("media/waltz/rules.xml"));
    MoveSet m = moves_file(source_file("media/waltz/moves.xml"));
    for (uint64_t seed = 0; seed < 1000; ++seed) {
        CAPTURE(seed);
        int beats = 30 + int(seed * 104729 % 700);
        Song song = steady_song(84, beats, 3);
        GenerateOptions o;
        o.seed = seed;
        o.combination_chance = 0.3;
        DancePlan p = generate(song, r, m, o);
        check_plan_properties(p, r, m, beats);
        REQUIRE(*p.still_beats < 6);
        if (beats >= 30 + 6) REQUIRE(ends_with_ending(p, r));
        for (const PlanBeat& b : p.beats) REQUIRE(b.leader->move != "UnderarmTurn");
        // Every move is whole bars: moves start on the first beat of a bar.
        for (const auto& d : danced_moves(p)) REQUIRE(song.beats[size_t(d.first_beat - 1)].beat == 1);
        REQUIRE(check_plan(p, r, m).empty());
    }
}
