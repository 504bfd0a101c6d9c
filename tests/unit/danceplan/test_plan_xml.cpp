// The danceplan file: every plan round-trips, extension attributes, format errors.
#include "danceplan_test.h"
#include "generate.h"
#include "plan_xml.h"
#include "steady_song.h"
#include "duet/random.h"

using namespace duet;
using namespace duet::danceplan;

namespace {

// A plan with every kind of value the format has to carry, drawn from `rng`.
DancePlan random_plan(Random& rng) {
    DancePlan p;
    p.moves = int(rng.below(100));
    p.beats_per_second = 0.5 + rng.uniform() * 3;
    if (rng.below(2)) p.seed = (uint64_t(rng.next()) << 32) | rng.next();
    if (rng.below(2)) p.song = "songs/a \"b\" & <c>\n.mid";
    if (rng.below(2)) p.still_beats = int(rng.below(9));
    int beat = 0;
    double time = 0;
    const char* names[] = {"Mambo", "Mambo_P", "Ünïcode move", "a&b", "x<y>"};
    auto step = [&] {
        PlanStep s;
        s.move = names[rng.below(5)];
        s.beat_in_move = int(rng.below(8));
        s.foot = int(rng.below(3));
        s.x = (rng.uniform() - 0.5) * 100;
        s.z = double(int(rng.below(41)) - 20);
        s.rot = rng.below(2) ? -179.0 : rng.uniform() * 360 - 180;
        s.ik.hand = IKHand(rng.below(4));
        if (rng.below(4) == 0) s.ik.target = "Hip";
        if (rng.below(4) == 0) s.ik.grip = Grip(rng.below(3));
        return s;
    };
    int n = int(rng.below(40));
    for (int i = 0; i < n; ++i) {
        PlanBeat b;
        beat += 1 + int(rng.below(2));
        b.song_beat = beat - 1;
        if (rng.below(3)) b.time = (time += rng.uniform());
        unsigned kind = rng.below(4);
        if (kind != 3) b.leader = step();
        if (kind == 1 || kind == 2) b.partner = step();
        p.beats.push_back(b);
    }
    return p;
}

} // namespace

TEST_CASE("load(save(p)) == p and save(load(save(p))) == save(p) for random plans") {
    Random rng(99);
    for (int i = 0; i < 500; ++i) {
        DancePlan p = random_plan(rng);
        std::string bytes = save_plan(p);
        DancePlan back = load_plan(bytes, "random.xml");
        REQUIRE(back == p);
        REQUIRE(save_plan(back) == bytes);
    }
}

TEST_CASE("a generated plan round-trips and carries its extension attributes") {
    Rules r = dptest::rules_file(dptest::source_file("media/salsa/rules.xml"));
    MoveSet m = dptest::moves_file(dptest::source_file("media/salsa/moves.xml"));
    Song song = steady_song(180, 300);
    song.path = "songs/x.mid";
    GenerateOptions o;
    o.seed = 7;
    DancePlan p = generate(song, r, m, o);
    std::string bytes = save_plan(p);
    CHECK(bytes.find("<DancePlan Moves=\"" + std::to_string(p.moves) + "\" BeatsPerSecond=\"3\" Seed=\"7\" Song=\"songs/x.mid\" StillBeats=\"") != std::string::npos);
    CHECK(bytes.find("<LeaderStep DanceBeat=\"2\" ParentMove=\"Mambo\" MoveBeat=\"2\" Foot=\"1\" X=\"-20\" Z=\"20\" Rot=\"0\" Time=\"0.333333\">") != std::string::npos);
    DancePlan back = load_plan(bytes, "p.xml");
    CHECK(back == p);
    CHECK(save_plan(back) == bytes);
}

TEST_CASE("partner-only and empty beats use the extension elements") {
    DancePlan p;
    PlanBeat a;
    a.song_beat = 0;
    a.partner = PlanStep{"Mambo_P", 2, 1, -20, 20, 0, {IKHand::Both, "Opposite"}};
    PlanBeat b;
    b.song_beat = 1;
    b.time = 1.5;
    p.beats = {a, b};
    std::string bytes = save_plan(p);
    CHECK(bytes.find("<PartnerStep DanceBeat=\"1\" ParentMove=\"Mambo_P\" MoveBeat=\"3\" Foot=\"1\" X=\"-20\" Z=\"20\" Rot=\"0\" IK=\"1\" />") != std::string::npos);
    CHECK(bytes.find("<EmptyBeat DanceBeat=\"2\" Time=\"1.5\" />") != std::string::npos);
    CHECK(load_plan(bytes, "x") == p);
}

TEST_CASE("the grip: <IK Grip> in the moves file, IKGrip in the plan only when not palm") {
    std::string moves = read_file(dptest::source_file("tests/fixtures/salsa_thesis/moves.xml"));
    const std::string ik = "<IK Hand=\"Both\" Target=\"Opposite\" />";
    size_t at = moves.find(ik);
    REQUIRE(at != std::string::npos);
    moves.replace(at, ik.size(), "<IK Hand=\"Both\" Target=\"Opposite\" Grip=\"Cup\" />");
    MoveSet m = load_moves(moves, "moves.xml");
    int cups = 0, palms = 0;
    for (const Move& mv : m.moves)
        for (const MoveStep& st : mv.steps) {
            cups += st.ik.grip == Grip::Cup;
            palms += st.ik.on() && st.ik.grip == Grip::Palm;
        }
    CHECK(cups == 1);
    CHECK(palms > 0);  // no Grip: palm

    DancePlan p;
    PlanBeat a;
    a.song_beat = 0;
    a.leader = PlanStep{"Mambo", 0, 0, 20, -20, 0, {IKHand::Both, "Opposite", Grip::Closed}};
    a.partner = PlanStep{"Mambo_P", 0, 1, -20, 20, 0, {IKHand::Both, "Opposite"}};
    p.beats = {a};
    std::string bytes = save_plan(p);
    CHECK(bytes.find("Rot=\"0\" IK=\"1\" IKGrip=\"closed\">") != std::string::npos);
    CHECK(bytes.find("IK=\"1\" />") != std::string::npos);  // the partner's palm: no attribute
    CHECK(load_plan(bytes, "x") == p);
}

TEST_CASE("plan format errors name the file, line and element") {
    auto message = [](const std::string& xml) {
        try {
            load_plan(xml, "p.xml");
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    CHECK(message("<DancePlan Moves=\"1\" BeatsPerSecond=\"0\">\n</DancePlan>") ==
          "p.xml:1: <DancePlan>: BeatsPerSecond=\"0\" (expected a tempo > 0)");
    CHECK(message("<DancePlan Moves=\"1\" BeatsPerSecond=\"1\">\n<LeaderStep DanceBeat=\"1\" ParentMove=\"M\" MoveBeat=\"1\" Foot=\"0\" X=\"1e999\" Z=\"0\" Rot=\"0\" />\n</DancePlan>") ==
          "p.xml:2: <LeaderStep>: X=\"1e999\" is not a number (expected a finite decimal number)");
    CHECK(message("<DancePlan Moves=\"1\" BeatsPerSecond=\"1\">\n<LeaderStep DanceBeat=\"1\" ParentMove=\"M\" MoveBeat=\"1\" Foot=\"0\" X=\"1\" Z=\"0\" Rot=\"0\" Time=\"2\" />\n"
                  "<EmptyBeat DanceBeat=\"2\" Time=\"1\" />\n</DancePlan>") ==
          "p.xml:3: <EmptyBeat>: Time=\"1\" is before the previous beat's 2 (expected times that never go back)");
    CHECK(message("") == "p.xml: empty (expected <DancePlan>)");
    CHECK(message(" \n\t\n") == "p.xml: empty (expected <DancePlan>)");
    CHECK(message("<DancePlan Moves=\"1\" BeatsPerSecond=\"1\">\n<LeaderStep DanceBeat=\"1\" ParentMove=\"M\" MoveBeat=\"1\" Foot=\"0\" X=\"1\" Z=\"0\" Rot=\"0\" IK=\"1\" IKGrip=\"fist\" />\n</DancePlan>") ==
          "p.xml:2: <LeaderStep>: IKGrip=\"fist\" (expected one of: palm, cup, closed)");
    CHECK(message(std::string(kMaxXmlBytes + 1, ' ')).find("file too large") != std::string::npos);
}
