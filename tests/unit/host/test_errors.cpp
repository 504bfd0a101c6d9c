// Message helpers: places and closest names.
#include <doctest/doctest.h>

#include "duet/error.h"

TEST_CASE("places in messages") {
    CHECK(duet::at_line("rules.xml", 12, "no such move") == "rules.xml:12: no such move");
    CHECK(duet::at_line("rules.xml", 0, "empty") == "rules.xml: empty");
    CHECK(duet::at_byte("song.mid", 14, "truncated") == "song.mid: byte 14: truncated");
}

TEST_CASE("closest names: swapped words, typos, and nothing when nothing is close") {
    std::vector<std::string> moves{"Mambo", "TurnRight", "TurnLeft", "Cumbia", "Rumba"};
    CHECK(duet::closest_name("RightTurn", moves) == "TurnRight");
    CHECK(duet::closest_name("Mamba", moves) == "Mambo");
    CHECK(duet::closest_name("rumba", moves) == "Rumba");
    CHECK(duet::closest_name("Helicopter", moves) == "");
    CHECK(duet::did_you_mean("RightTurn", moves) == "; did you mean TurnRight?");
    CHECK(duet::did_you_mean("Zzzzzz", moves) == "");
}
