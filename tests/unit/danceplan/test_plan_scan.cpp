// The fast plan scanner (plan_scan.h) and the tinyxml2 reader read every file the same way: the
// scanner either gives the tinyxml2 reader's plan (line numbers too) or gives up, and it gives
// up on every file the tinyxml2 reader refuses.
#include <filesystem>

#include "danceplan_test.h"
#include "generate.h"
#include "plan_scan.h"
#include "plan_xml.h"
#include "steady_song.h"
#include "duet/random.h"

using namespace duet;
using namespace duet::danceplan;

namespace {

std::vector<int> lines(const DancePlan& p) {
    std::vector<int> v;
    for (const PlanBeat& b : p.beats) v.push_back(b.line);
    return v;
}

// The property itself, for any bytes: returns whether the scanner took the file.
bool scanner_agrees(const std::string& bytes) {
    std::optional<DancePlan> fast = scan_plan(bytes, "p.xml");
    try {
        DancePlan slow = parse_plan(bytes, "p.xml");
        if (fast) {
            REQUIRE(*fast == slow);
            REQUIRE(lines(*fast) == lines(slow));
            REQUIRE(fast->source == slow.source);
        }
    } catch (const Error& e) {
        INFO("tinyxml2 reader refused it: " << e.what());
        REQUIRE_FALSE(fast.has_value());
    }
    return fast.has_value();
}

DancePlan salsa_plan(int beats, uint64_t seed) {
    static const Rules r = dptest::rules_file(dptest::source_file("media/salsa/rules.xml"));
    static const MoveSet m = dptest::moves_file(dptest::source_file("media/salsa/moves.xml"));
    Song song = steady_song(180, beats);
    song.path = "media/songs/steady.mid";
    GenerateOptions o;
    o.seed = seed;
    o.combination_chance = 0.4;
    return generate(song, r, m, o);
}

} // namespace

TEST_CASE("the scanner reads generated plans exactly as the tinyxml2 reader does") {
    for (uint64_t seed = 1; seed <= 20; ++seed) {
        std::string bytes = save_plan(salsa_plan(40 + int(seed) * 37, seed));
        CHECK(scanner_agrees(bytes));
    }
    std::string hour = save_plan(salsa_plan(180 * 60, 3));
    CHECK(scanner_agrees(hour));
}

TEST_CASE("hand-made layouts, partner-only and empty beats") {
    std::string head = "<?xml version=\"1.0\" ?>\n<DancePlan Moves=\"1\" BeatsPerSecond=\"2\">\n";
    std::string tail = "</DancePlan>\n";
    CHECK(scanner_agrees(head + tail));
    CHECK(scanner_agrees(head + "<EmptyBeat DanceBeat=\"1\" Time=\"0\" />\n<PartnerStep DanceBeat=\"3\" ParentMove=\"M_P\" MoveBeat=\"2\" "
                                "Foot=\"1\" X=\"1e2\" Z=\"-0\" Rot=\"3.5\" IK=\"2\" IKTarget=\"Hip\" />\n" + tail));
    CHECK(scanner_agrees(head + "<LeaderStep DanceBeat=\"1\" ParentMove=\"M\" MoveBeat=\"1\" Foot=\"0\" X=\"0\" Z=\"0\" Rot=\"0\">\n"
                                "<PartnerStep ParentMove=\"M_P\" Foot=\"1\" X=\"0\" Z=\"0\" Rot=\"0\" IK=\"0\" MoveBeat=\"4\" />\n"
                                "</LeaderStep>\n" + tail));
    // Other spacing, entities and comments are the tinyxml2 reader's.
    CHECK_FALSE(scanner_agrees(head + "<!-- a comment -->\n" + tail));
    CHECK_FALSE(scanner_agrees("<?xml version=\"1.0\" ?>\n<DancePlan Moves=\"1\" BeatsPerSecond=\"2\" Song=\"a&amp;b\">\n" + tail));
    CHECK_FALSE(scanner_agrees(head + "  <EmptyBeat DanceBeat=\"1\" />\n" + tail));
    CHECK_FALSE(scanner_agrees(head + "<EmptyBeat DanceBeat='1' />\n" + tail));
    // Problems: the scanner gives up, the tinyxml2 reader names them.
    CHECK_FALSE(scanner_agrees(head + "<EmptyBeat DanceBeat=\"2\" />\n<EmptyBeat DanceBeat=\"2\" />\n" + tail));
    CHECK_FALSE(scanner_agrees(head + "<EmptyBeat DanceBeat=\"1\" DanceBeat=\"2\" />\n" + tail));
    CHECK_FALSE(scanner_agrees(head + "<EmptyBeat DanceBeat=\"1\" Time=\"-1\" />\n" + tail));
    CHECK_FALSE(scanner_agrees(head + "<EmptyBeat DanceBeat=\"1\" Foot=\"1\" />\n" + tail));
    CHECK_FALSE(scanner_agrees(head + "<EmptyBeat DanceBeat=\"1\" />\n"));
}

TEST_CASE("random plans, with entities and non-ASCII names, load the same either way") {
    // load_plan picks the reader; parse_plan is tinyxml2's alone.
    Random rng(5);
    const char* names[] = {"Mambo", "Mambo_P", "Ünïcode", "a&b", "x<y>"};
    for (int i = 0; i < 200; ++i) {
        DancePlan p;
        p.moves = int(rng.below(9));
        p.beats_per_second = 0.5 + rng.uniform() * 3;
        int beat = 0;
        for (int k = int(rng.below(20)); k > 0; --k) {
            PlanBeat b;
            b.song_beat = beat += 1 + int(rng.below(2));
            PlanStep s;
            s.move = names[rng.below(5)];
            s.foot = int(rng.below(3));
            s.x = rng.uniform() * 10;
            b.leader = s;
            if (rng.below(2)) b.partner = s;
            p.beats.push_back(b);
        }
        std::string bytes = save_plan(p);
        scanner_agrees(bytes);
        CHECK(load_plan(bytes, "p.xml") == parse_plan(bytes, "p.xml"));
    }
}

TEST_CASE("the scanner gives up on every broken plan fixture") {
    namespace fs = std::filesystem;
    int n = 0;
    for (const auto& f : fs::directory_iterator(dptest::source_file("tests/fixtures/bad/xml"))) {
        std::string name = f.path().filename().string();
        if (name.rfind("plan_", 0) != 0 || f.path().extension() != ".xml") continue;
        INFO(name);
        scanner_agrees(read_file(f.path().string()));
        ++n;
    }
    CHECK(n > 5);
}

TEST_CASE("single-byte damage anywhere: the scanner agrees or gives up") {
    std::string good = save_plan(salsa_plan(60, 9));
    Random rng(17);
    const char bytes[] = "<>/\"'=& \n\r\t0-9.eE_aZ";
    for (int i = 0; i < 3000; ++i) {
        std::string s = good;
        size_t at = rng.below(unsigned(s.size()));
        switch (rng.below(3)) {
        case 0: s[at] = bytes[rng.below(sizeof bytes - 1)]; break;
        case 1: s.erase(at, 1); break;
        default: s.insert(at, 1, bytes[rng.below(sizeof bytes - 1)]);
        }
        scanner_agrees(s);
    }
}

TEST_CASE("the scanner reads the steps on the \"and\" (the cha-cha's chasses, the salsa's spins)") {
    const Rules r = dptest::rules_file(dptest::source_file("media/cha-cha/rules.xml"));
    const MoveSet m = dptest::moves_file(dptest::source_file("media/cha-cha/moves.xml"));
    GenerateOptions o;
    o.seed = 5;
    const std::string bytes = save_plan(generate(steady_song(120, 256), r, m, o));
    REQUIRE(bytes.find("<PartnerAndStep ") != std::string::npos);
    CHECK(scanner_agrees(bytes));
    // Other orders and a partner's "and" without her step: the tinyxml2 reader decides.
    std::string head = "<?xml version=\"1.0\" ?>\n<DancePlan Moves=\"1\" BeatsPerSecond=\"2\">\n"
                       "<LeaderStep DanceBeat=\"1\" ParentMove=\"M\" MoveBeat=\"1\" Foot=\"0\" X=\"0\" Z=\"0\" Rot=\"0\">\n";
    std::string tail = "</LeaderStep>\n</DancePlan>\n";
    std::string partner = "<PartnerStep ParentMove=\"M_P\" Foot=\"1\" X=\"0\" Z=\"0\" Rot=\"0\" IK=\"0\" />\n";
    std::string leader_and = "<AndStep ParentMove=\"M\" Foot=\"1\" X=\"0\" Z=\"20\" Rot=\"-60\" />\n";
    std::string partner_and = "<PartnerAndStep ParentMove=\"M_P\" Foot=\"0\" X=\"0\" Z=\"-20\" Rot=\"60\" IK=\"1\" />\n";
    CHECK(scanner_agrees(head + partner + leader_and + partner_and + tail));
    CHECK(scanner_agrees(head + leader_and + tail));
    CHECK_FALSE(scanner_agrees(head + leader_and + partner + tail));
    CHECK_FALSE(scanner_agrees(head + partner_and + tail));
    CHECK_FALSE(scanner_agrees(head + partner + partner_and + leader_and + tail));
    CHECK_FALSE(scanner_agrees(head + tail));
}
