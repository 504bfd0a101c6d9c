// fuzz_footplan: libFuzzer entry for the footplan CSV reader (plugins/stepspace/synthesis/
// footplan_csv.h). Any input must give a footplan or a duet::Error; a footplan it accepts must
// format and parse back to the same text (link duet_stepspace_core).
#include "footplan_csv.h"

#include "duet/error.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    duet::DancerFootplan plan;
    try {
        plan = duet::stepspace::parse_footplan_csv(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.csv");
    } catch (const duet::Error&) {
        return 0;  // bad input, reported: fine
    }
    // Accepted: its own output must read back, and format the same (6 decimals are a fixed point).
    const std::string once = duet::stepspace::format_footplan_csv(plan);
    std::string twice;
    try {
        twice = duet::stepspace::format_footplan_csv(duet::stepspace::parse_footplan_csv(once, "again.csv"));
    } catch (const duet::Error&) {
        std::abort();  // duet wrote a footplan it cannot read
    }
    if (twice != once) std::abort();
    return 0;
}
