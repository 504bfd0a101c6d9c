// The dances that know their music: every dance in media/ declares its Tempo and Meter; the
// cha-cha, bachata and merengue lint clean, their plans over 1000 seeds obey their rules, and
// every move of theirs brings the feet back to the stance it started from. Plus the music
// attributes' bad values.
#include "check.h"
#include "danceplan_test.h"
#include "generate.h"
#include "model.h"
#include "plan_properties.h"
#include "plan_xml.h"
#include "steady_song.h"

#include "duet/footplan_convert.h"

#include <cmath>

using namespace duet;
using namespace duet::danceplan;
using namespace dptest;

namespace {

struct DanceCase {
    const char* name;
    double min_bpm, max_bpm;
    int meter;
};
constexpr DanceCase kDances[] = {{"salsa", 150, 220, 4}, {"waltz", 130, 200, 3}, {"cha-cha", 100, 140, 4},
                                 {"bachata", 110, 150, 4}, {"merengue", 110, 160, 4}};

Rules dance_rules(const std::string& name) { return rules_file(source_file("media/" + name + "/rules.xml")); }
MoveSet dance_moves(const std::string& name) { return moves_file(source_file("media/" + name + "/moves.xml")); }

// World (x, z, yaw) of both feet after each step of `move`, from the stance (feet 20 cm apart):
// the active foot lands at (x, z) in the support foot's frame, turned by rot.
struct Spot { double x, z, yaw; };
void put(const PlanStep& s, Spot feet[2]) {
    if (s.foot == kFootNone) return;
    const Spot& sup = feet[1 - s.foot];
    const double t = sup.yaw * M_PI / 180;
    // The support foot's forward (cos, -sin) and right (sin, cos) in world x, z.
    feet[s.foot] = {sup.x + s.x * std::cos(t) + s.z * std::sin(t), sup.z - s.x * std::sin(t) + s.z * std::cos(t),
                    sup.yaw + s.rot};
}
void walk(const Move& move, Spot feet[2]) {
    for (int b = 0; b < move.beats; ++b) {
        put(resolve_step_on(move, b), feet);
        if (auto a = resolve_and_step_after(move, b)) put(*a, feet);
    }
}

} // namespace

TEST_CASE("every dance in media/ declares its tempo range and meter") {
    for (const DanceCase& d : kDances) {
        CAPTURE(d.name);
        Rules r = dance_rules(d.name);
        REQUIRE(r.music.min_bpm);
        CHECK(*r.music.min_bpm == d.min_bpm);
        CHECK(*r.music.max_bpm == d.max_bpm);
        CHECK(*r.music.numerator == d.meter);
        CHECK(*r.music.denominator == 4);
        CHECK(!r.music.count);
    }
}

TEST_CASE("rules without the music attributes (the appendix's) say nothing about the music") {
    Rules r = load_rules("<DanceRules><MoveGraph><Move Type=\"A\" /></MoveGraph></DanceRules>", "x.xml");
    CHECK(r.music.empty());
    Rules c = load_rules("<DanceRules Count=\"Dotted-Quarter\"><MoveGraph><Move Type=\"A\" /></MoveGraph></DanceRules>", "x.xml");
    CHECK(*c.music.count == "dotted-quarter");
}

TEST_CASE("a bad Tempo, Meter or Count names the file, the line and what is expected") {
    auto message = [](const std::string& root) {
        try {
            load_rules("<?xml version=\"1.0\" ?>\n" + root + "<MoveGraph><Move Type=\"A\" /></MoveGraph></DanceRules>", "d.xml");
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("(accepted)");
    };
    CHECK(message("<DanceRules Tempo=\"fast\">") ==
          "d.xml:2: <DanceRules>: Tempo=\"fast\" is not a tempo range (expected \"MIN-MAX\" in beats per minute, 20 to 600, MIN below MAX, e.g. Tempo=\"150-220\")");
    CHECK(message("<DanceRules Tempo=\"220-150\">").find("d.xml:2: <DanceRules>: Tempo=\"220-150\" runs backwards") == 0);
    CHECK(message("<DanceRules Tempo=\"150-150\">").find("runs backwards or is empty") != std::string::npos);
    CHECK(message("<DanceRules Tempo=\"10-150\">").find("is not a tempo range") != std::string::npos);
    CHECK(message("<DanceRules Tempo=\"150-\">").find("is not a tempo range") != std::string::npos);
    CHECK(message("<DanceRules Meter=\"4/0\">") ==
          "d.xml:2: <DanceRules>: Meter=\"4/0\" is not a meter (expected \"BEATS/NOTE\": 1 to 16 beats a bar, a note of 1, 2, 4, 8 or 16, e.g. Meter=\"4/4\" or \"3/4\")");
    CHECK(message("<DanceRules Meter=\"3/3\">").find("is not a meter") != std::string::npos);
    CHECK(message("<DanceRules Meter=\"three\">").find("is not a meter") != std::string::npos);
    CHECK(message("<DanceRules Count=\"sixteenth\">").find("Count=\"sixteenth\" (expected one of: quarter, eighth, half") != std::string::npos);
    CHECK(message("<DanceRules Tempo=\"100-140\" Meter=\"4/4\">") == "(accepted)");
}

TEST_CASE("cha-cha, bachata, merengue: lint clean, every move returns to the stance") {
    for (const char* name : {"cha-cha", "bachata", "merengue"}) {
        CAPTURE(name);
        Rules r = dance_rules(name);
        MoveSet m = dance_moves(name);
        auto problems = lint(r, m);
        for (auto& p : problems) MESSAGE(p.message);
        CHECK(problems.empty());
        for (const Move& move : m.moves) {
            CAPTURE(move.type);
            Spot start[2] = {{0, -10, 0}, {0, 10, 0}};
            Spot feet[2] = {start[0], start[1]};
            walk(move, feet);
            for (int f = 0; f < 2; ++f) {
                CHECK(std::abs(feet[f].x - start[f].x) < 0.5);
                CHECK(std::abs(feet[f].z - start[f].z) < 0.5);
                CHECK(std::abs(std::remainder(feet[f].yaw, 360.0)) < 0.5);
            }
        }
    }
}

TEST_CASE("cha-cha, bachata, merengue: 1000 seeds each, every property holds and check finds nothing") {
    for (const char* name : {"cha-cha", "bachata", "merengue"}) {
        CAPTURE(name);
        Rules r = dance_rules(name);
        MoveSet m = dance_moves(name);
        for (uint64_t seed = 0; seed < 1000; ++seed) {
            CAPTURE(seed);
            int beats = 16 + int(seed * 7919 % 600);
            Song song = steady_song(*r.music.min_bpm + double(seed % 40), beats);
            GenerateOptions o;
            o.seed = seed;
            o.combination_chance = double(seed % 11) / 10.0;
            DancePlan p = generate(song, r, m, o);
            check_plan_properties(p, r, m, beats);
            REQUIRE(*p.still_beats < 8);
            if (beats >= 16 + 8) REQUIRE(ends_with_ending(p, r));
            const auto danced = danced_moves(p);
            for (const auto& d : danced) REQUIRE(song.beats[size_t(d.first_beat - 1)].beat == 1);
            if (std::string(name) == "cha-cha") {
                // Its chasses: a step on the "and" of beats 3 and 7 of every move, for each dancer
                // (the spot turn's spin has more, on the "and" of 1 and 2).
                int ands = 0;
                for (const PlanBeat& b : p.beats)
                    if (move_beat(*b.leader) == 3 || move_beat(*b.leader) == 7) ands += (b.leader_and ? 1 : 0) + (b.partner_and ? 1 : 0);
                REQUIRE(ands == 4 * int(danced.size()));
            }
            REQUIRE(check_plan(p, r, m).empty());
        }
    }
}

TEST_CASE("half-beat steps: kept through the plan file, and quick in the footplans") {
    Rules r = dance_rules("cha-cha");
    MoveSet m = dance_moves("cha-cha");
    const Move& basic = *m.leader("Basic");
    REQUIRE(basic.and_step_after(2));  // Beat="3.5": the "and" after the third beat
    CHECK(!basic.and_step_after(3));
    CHECK(basic.and_step_after(2)->foot == kFootRight);
    Song song = steady_song(120, 64);
    GenerateOptions o;
    o.seed = 3;
    DancePlan p = generate(song, r, m, o);
    REQUIRE(p.beats.at(2).leader_and);  // every move's "3-and"
    REQUIRE(p.beats.at(2).partner_and);
    const std::string bytes = save_plan(p);
    CHECK(bytes.find("<AndStep ParentMove=") != std::string::npos);
    CHECK(bytes.find("<PartnerAndStep ParentMove=") != std::string::npos);
    DancePlan back = load_plan(bytes, "cha-cha.xml");
    CHECK(back == p);
    CHECK(save_plan(back) == bytes);
    CHECK(check_plan(back, r, m).empty());
    // A plan that drops a half-beat step leaves the moves: check says where.
    back.beats.at(2).leader_and.reset();
    auto problems = check_plan(back, r, m);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].message.find("leader has no step on beat 3.5 of") != std::string::npos);

    // In the footplan the "and" touches down half a beat after its beat, and quick steps swing
    // for half of a half beat: 0.125 s at 120 bpm.
    FootplanResult fr = make_footplans(p, song);
    int quick = 0;
    for (const Footstep& s : fr.footplan.leader.steps) {
        const double beat = (s.touch_down - song.beats[0].time) / 0.5;
        const bool half = std::abs(beat - std::round(beat)) > 0.25;
        if (!half) continue;
        ++quick;
        CHECK(std::abs(s.touch_down - s.lift_off - 0.125) < 1e-6);
    }
    int leader_ands = 0;
    for (const PlanBeat& b : p.beats) leader_ands += b.leader_and ? 1 : 0;
    CHECK(leader_ands >= 2 * int(danced_moves(p).size()));  // two chasses a move, and a spin's "and"s
    CHECK(quick == leader_ands);
}
