// fuzz_moves: libFuzzer entry for the moves reader. Any input must give moves or a
// duet::Error; every step of every move a loaded file defines must resolve (link
// duet_danceplan_core).
#include "moves.h"

#include "duet/error.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        duet::danceplan::MoveSet set =
            duet::danceplan::load_moves(std::string(reinterpret_cast<const char*>(data), size), "fuzz.xml");
        for (const auto& move : set.moves)
            for (int beat = 0; beat < move.beats; ++beat) {
                (void)duet::danceplan::resolve_step_on(move, beat);
                (void)duet::danceplan::resolve_and_step_after(move, beat);
            }
    } catch (const duet::Error&) {
        // bad input, reported: fine
    }
    return 0;
}
