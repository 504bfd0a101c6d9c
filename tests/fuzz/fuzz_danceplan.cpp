// fuzz_danceplan: libFuzzer entry for the danceplan reader and writer. Any input must give a
// plan or a duet::Error; a plan that loads must come back equal from its own file, and that
// file must save to the same bytes (link duet_danceplan_core).
#include "plan_xml.h"

#include "duet/error.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    duet::DancePlan plan;
    try {
        plan = duet::danceplan::load_plan(std::string(reinterpret_cast<const char*>(data), size), "fuzz.xml");
    } catch (const duet::Error&) {
        return 0;  // bad input, reported: fine
    }
    std::string saved = duet::danceplan::save_plan(plan);
    duet::DancePlan back = duet::danceplan::load_plan(saved, "saved.xml");  // must not throw
    if (!(back == plan) || duet::danceplan::save_plan(back) != saved) __builtin_trap();
    return 0;
}
