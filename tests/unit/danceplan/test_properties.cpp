// Properties of generated plans over 1000 seeds, on the project's salsa files.
#include "check.h"
#include "danceplan_test.h"
#include "generate.h"
#include "model.h"
#include "plan_properties.h"
#include "plan_xml.h"
#include "steady_song.h"

using namespace duet;
using namespace duet::danceplan;
using namespace dptest;

TEST_CASE("salsa: 1000 seeds, every property holds and check finds nothing") {
    Rules r = rules_file(source_file("media/salsa/rules.xml"));
    MoveSet m = moves_file(source_file("media/salsa/moves.xml"));
    REQUIRE(!has_errors(lint(r, m)));
    int max_beats = 0;
    for (const Move& mv : m.moves) max_beats = std::max(max_beats, mv.beats);
    for (uint64_t seed = 0; seed < 1000; ++seed) {
        CAPTURE(seed);
        int beats = 40 + int(seed * 7919 % 900);  // 40..939 beats, lengths not multiples of 8
        Song song = steady_song(150 + double(seed % 60), beats);
        GenerateOptions o;
        o.seed = seed;
        o.combination_chance = double(seed % 11) / 10.0;
        o.parts = {{"Intro", 0.1}, {"Verse", 0.3}, {"Montuno", 0.85}};
        DancePlan p = generate(song, r, m, o);
        check_plan_properties(p, r, m, beats);
        REQUIRE(*p.still_beats < max_beats);
        REQUIRE(ends_with_ending(p, r));
        auto problems = check_plan(p, r, m);
        REQUIRE(problems.empty());
    }
}

TEST_CASE("same inputs and seed give byte-identical files; other seeds differ") {
    Rules r = rules_file(source_file("media/salsa/rules.xml"));
    MoveSet m = moves_file(source_file("media/salsa/moves.xml"));
    Song song = steady_song(180, 640);
    GenerateOptions o;
    o.seed = 42;
    std::string a = save_plan(generate(song, r, m, o));
    std::string b = save_plan(generate(song, r, m, o));
    CHECK(a == b);
    int different = 0;
    for (uint64_t s = 43; s < 53; ++s) {
        o.seed = s;
        different += save_plan(generate(song, r, m, o)) != a;
    }
    CHECK(different == 10);
}
