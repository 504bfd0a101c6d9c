// The generator: parts and markers, the ending, regeneration, refusals, known answers.
#include "danceplan_test.h"
#include "generate.h"
#include "model.h"
#include "parts.h"
#include "plan_properties.h"
#include "plan_xml.h"
#include "steady_song.h"

using namespace duet;
using namespace duet::danceplan;
using namespace dptest;

namespace {

Rules salsa_rules() { return rules_file(source_file("tests/fixtures/salsa_thesis/rules.xml")); }
MoveSet salsa_moves() { return moves_file(source_file("tests/fixtures/salsa_thesis/moves.xml")); }

std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST_CASE("parts: fractions of the song's beats, in the rules' category order") {
    Rules r = salsa_rules();
    auto ends = part_ends(r, {{"Intro", 0.1}, {"Beginning", 0.3}, {"Middle", 0.85}});
    CHECK(ends == std::vector<double>{0.1, 0.3, 0.85, 1.0});
    CHECK(category_by_fraction(ends, 0, 100) == 0);
    CHECK(category_by_fraction(ends, 9, 100) == 0);
    CHECK(category_by_fraction(ends, 10, 100) == 1);
    CHECK(category_by_fraction(ends, 84, 100) == 2);
    CHECK(category_by_fraction(ends, 85, 100) == 3);
    CHECK(part_ends(r, {}) == std::vector<double>{0.25, 0.5, 0.75, 1.0});
    // A left-out category gets an empty part.
    CHECK(part_ends(r, {{"Intro", 0.2}, {"Middle", 0.9}}) == std::vector<double>{0.2, 0.2, 0.9, 1.0});
    CHECK(error_of([&] { part_ends(r, {{"Midle", 0.5}}); }) ==
          "parts: Midle: no such category in " + r.path + "; did you mean Middle? (expected one of: Intro, Beginning, Middle, Ending)");
    CHECK(error_of([&] { part_ends(r, {{"Intro", 0.5}, {"Beginning", 0.3}}); }).find("ends before Intro") != std::string::npos);
    CHECK(error_of([&] { part_ends(r, {{"Intro", 1.5}}); }).find("(expected the fraction") != std::string::npos);
}

TEST_CASE("markers decide the parts: by name, otherwise by where they start") {
    Rules r = salsa_rules();
    CHECK(category_of_marker(r, "Intro") == 0);
    CHECK(category_of_marker(r, "middle 2") == 2);
    CHECK(category_of_marker(r, "ENDING-fade") == 3);
    CHECK(category_of_marker(r, "Introduction") == -1);  // a longer word is not the category
    CHECK(category_of_marker(r, "Chorus") == -1);
    Song song = steady_song(180, 100);
    song.sections = {{"Intro", 0, 0}, {"Chorus", 0, 40.4}, {"Ending", 0, 90}};
    auto ends = part_ends(r, {{"Intro", 0.1}, {"Beginning", 0.3}, {"Middle", 0.85}});
    auto parts = song_parts(song, 100, r, ends);
    CHECK(parts[0] == 0);
    CHECK(parts[39] == 0);   // Intro runs to the next marker
    CHECK(parts[40] == 2);   // "Chorus" at beat 40: the fractions say Middle there
    CHECK(parts[89] == 2);
    CHECK(parts[90] == 3);
    CHECK(parts[99] == 3);
}

TEST_CASE("combinations come from the part of the song they start in") {
    Rules r = salsa_rules();
    MoveSet m = salsa_moves();
    // Only combinations, and a song whose only marker makes it all Beginning until the end.
    Song song = steady_song(180, 400);
    song.sections = {{"Beginning", 0, 0}};
    GenerateOptions o;
    o.combination_chance = 1;
    for (uint64_t seed = 0; seed < 20; ++seed) {
        o.seed = seed;
        DancePlan p = generate(song, r, m, o);
        auto moves = danced_moves(p);
        // The first move (Mambo), then Beginning's Mambo Rumba Mambo Cumbia over and over, then the Ending.
        const std::vector<std::string> beginning{"Mambo", "Rumba", "Mambo", "Cumbia"};
        const std::vector<std::string> ending{"Mambo", "Mambo", "TurnRight", "Mambo"};
        // Near the end, when no whole combination fits before the ending any more, up to three
        // independent moves fill in (each 8 beats; the combination is 32).
        REQUIRE(moves.size() >= 1 + ending.size());
        size_t body = moves.size() - 1 - ending.size();
        REQUIRE(body >= 4 * 9);
        for (size_t i = 0; i < body - body % 4; ++i) CHECK(moves[1 + i].leader == beginning[i % 4]);
        CHECK(ends_with_ending(p, r));
    }
}

TEST_CASE("the ending finishes on the song's last beats and the still beats are stated") {
    Rules r = salsa_rules();
    MoveSet m = salsa_moves();
    GenerateOptions o;
    o.seed = 3;
    DancePlan p = generate(steady_song(180, 101), r, m, o);
    CHECK(p.beats.size() == 96);
    CHECK(*p.still_beats == 5);
    CHECK(ends_with_ending(p, r));
    // A song shorter than the ending: no ending, a warning, whole moves only.
    DancePlan s = generate(steady_song(180, 20), r, m, o);
    CHECK(s.beats.size() == 16);
    CHECK(*s.still_beats == 4);
    CHECK(std::any_of(s.warnings.begin(), s.warnings.end(), [](const std::string& w) {
        return w == "generate: no combination of category Ending fits in the song's 20 beats; the plan ends without one";
    }));
    // Shorter than a move: an empty plan that leaves every beat still.
    DancePlan e = generate(steady_song(180, 5), r, m, o);
    CHECK(e.beats.empty());
    CHECK(*e.still_beats == 5);
}

TEST_CASE("times, tempo, seed and song come from the song") {
    Rules r = salsa_rules();
    MoveSet m = salsa_moves();
    Song song = steady_song(120, 64);
    song.path = "songs/slow.mid";
    song.beats[10].time += 0.01;  // a beat off the grid keeps its own time
    GenerateOptions o;
    o.seed = 11;
    DancePlan p = generate(song, r, m, o);
    CHECK(p.beats_per_second == 2);
    CHECK(*p.seed == 11);
    CHECK(*p.song == "songs/slow.mid");
    CHECK(*p.beats[10].time == doctest::Approx(5.01));
    CHECK(*p.beats[11].time == 5.5);
}

TEST_CASE("regenerate_from_song_beat keeps whole moves before the beat and generates the rest") {
    Rules r = salsa_rules();
    MoveSet m = salsa_moves();
    Song song = steady_song(180, 500);
    GenerateOptions o;
    o.seed = 5;
    DancePlan p = generate(song, r, m, o);
    o.seed = 6;
    DancePlan q = regenerate_from_song_beat(p, 99, song, r, m, o);  // song beat 99 is inside the move of song beats 96..103
    for (int i = 0; i < 96; ++i) REQUIRE(q.beats[size_t(i)] == p.beats[size_t(i)]);
    check_plan_properties(q, r, m, 500);
    CHECK(ends_with_ending(q, r));
    CHECK(q != p);
    CHECK(*q.seed == 6);
    // Cut at that move's own first beat, it is the same cut (a beat earlier would be the move before).
    CHECK(save_plan(regenerate_from_song_beat(p, 96, song, r, m, o)) == save_plan(q));
    CHECK(save_plan(regenerate_from_song_beat(p, 95, song, r, m, o)) != save_plan(q));
    // From the first beat it is a fresh plan with the new seed.
    CHECK(save_plan(regenerate_from_song_beat(p, 0, song, r, m, o)) == save_plan(generate(song, r, m, o)));
}

TEST_CASE("generation refuses rules with errors and lists them all") {
    Rules r = salsa_rules();
    MoveSet m = salsa_moves();
    GenerateOptions o;
    o.first = "Mamba";
    std::string e = error_of([&] { generate(steady_song(180, 100), r, m, o); });
    CHECK(e == "generate: the rules and moves have 1 error:\n  " + r.path + ": first move Mamba: no such move; did you mean Mambo?");
    o.first = "";
    o.combination_chance = 2;
    CHECK(error_of([&] { generate(steady_song(180, 100), r, m, o); }) == "generate: combination_chance = 2 (expected 0..1)");
    o.combination_chance = 0.5;
    CHECK(error_of([&] { generate(Song{}, r, m, o); }) == "generate: the song  has no beats (expected a song with a beat grid)");
}

TEST_CASE("a combination naming an unknown move is skipped with a warning (the appendix rules)" * doctest::test_suite("needs_appendix")) {
    REQUIRE_SHARED();
    Rules r = rules_file(appendix("rules.xml"));
    MoveSet m = moves_file(appendix("moves.xml"));
    Song song = steady_song(180, 400);
    song.sections = {{"Intro", 0, 0}};  // the whole song is Intro, whose only combo names RightTurn
    GenerateOptions o;
    o.combination_chance = 1;
    o.seed = 1;
    DancePlan p = generate(song, r, m, o);
    // No combination can be used, so every choice falls back to an Edge; the plan is whole.
    check_plan_properties(p, r, m, 400);
    CHECK(std::any_of(p.warnings.begin(), p.warnings.end(),
                      [](const std::string& w) { return w.find("RightTurn: no such move; did you mean TurnRight? (the combination is skipped)") != std::string::npos; }));
}

TEST_CASE("known answer: the first moves for seed 7 (guards the cross-platform sequence)") {
    // Derived from duet::Random's PCG32 sequence; it changes only if the generator's order of
    // draws changes, which must then be deliberate (plans written before would differ).
    Rules r = salsa_rules();
    MoveSet m = salsa_moves();
    GenerateOptions o;
    o.seed = 7;
    o.combination_chance = 0.4;
    o.parts = {{"Intro", 0.1}, {"Beginning", 0.3}, {"Middle", 0.85}};
    DancePlan p = generate(steady_song(180, 200), r, m, o);
    std::string names;
    for (auto& d : danced_moves(p)) names += d.leader + " ";
    INFO(names);
    CHECK(names == "Mambo Mambo Mambo Mambo Mambo Rumba Mambo Cumbia Mambo TurnRight Cumbia Mambo TurnRight Cumbia "
                   "Mambo Mambo TurnRight Cumbia Mambo Cumbia Cumbia Mambo Mambo TurnRight Mambo ");
}
