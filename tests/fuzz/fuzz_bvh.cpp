// fuzz_bvh: libFuzzer entry for the BVH reader and writer and the contact detector. Any input
// must give a Motion or a duet::Error: never a crash, a hang, or a read past the buffer (build
// with -fsanitize=fuzzer,address,undefined and link duet_stepspace_core).
#include "duet/bvh.h"
#include "contacts.h"

#include "duet/error.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    duet::BvhOptions options;
    options.max_frames = 1 << 14;  // keep each run small
    try {
        duet::Motion m = duet::parse_bvh(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.bvh", options);
        if (m.frames() > 0) {
            (void)m.world_pose(m.duration() / 3);
            (void)duet::format_bvh(m);
            if (m.skeleton.find("LeftFoot") >= 0 && m.skeleton.find("RightFoot") >= 0) (void)duet::stepspace::detect_contacts(m);
        }
    } catch (const duet::Error&) {
        // bad input, reported: fine
    }
    return 0;
}
