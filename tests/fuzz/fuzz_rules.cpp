// fuzz_rules: libFuzzer entry for the rules reader and lint. Any input must give rules or a
// duet::Error: never a crash, a hang, or a read past the buffer (link duet_danceplan_core).
#include "model.h"
#include "moves.h"
#include "rules.h"

#include "duet/error.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        duet::danceplan::Rules rules =
            duet::danceplan::load_rules(std::string(reinterpret_cast<const char*>(data), size), "fuzz.xml");
        // Linted against an empty moves set, every name is unknown: exercises every message.
        duet::danceplan::MoveSet none;
        none.path = "none.xml";
        (void)duet::danceplan::lint(rules, none);
    } catch (const duet::Error&) {
        // bad input, reported: fine
    }
    return 0;
}
