// bvh.h: reading and writing Biovision Hierarchy (BVH) motion files.
//
// The reader takes any channel order per joint, End Sites, CRLF or LF line ends, tabs or
// spaces, "Frame Time:" written as one or two tokens, and scales every length by a unit factor.
// Position channels are accepted on the root only. Every error is a duet::Error
// "file:line: what was wrong (expected what)"; nothing is read past the buffer, and a frame
// count larger than the file can hold is refused before any memory is reserved.
#pragma once

#include "duet/motion.h"

#include <string>
#include <string_view>

namespace duet {

struct BvhOptions {
    double scale = 1.0;          // multiplies offsets and root positions (file units -> cm)
    bool drop_tpose = false;     // drop frame 0 when it is detected as a T-pose
    long long max_frames = 10'000'000;
};

// Parses BVH text; `name` is used in messages and stored as Motion::source.
Motion parse_bvh(std::string_view text, std::string_view name, const BvhOptions& options = {});
// Reads and parses a BVH file.
Motion read_bvh(const std::string& path, const BvhOptions& options = {});

// The BVH text of a motion, on its own channel layout; angles (degrees) and lengths with
// `decimals` decimals (6 keeps world positions within 1e-4 cm). Deterministic (no locale).
std::string format_bvh(const Motion& motion, int decimals = 6);
// Writes the bytes of format_bvh(motion, decimals) atomically, a megabyte at a time (no whole-file
// string: a long song's motion is not held twice).
void write_bvh(const std::string& path, const Motion& motion, int decimals = 6);

// True when frame 0 looks like a T-pose (every non-root joint within 3 degrees of its rest
// rotation) and frame 1 does not: the pose some releases prepend to the capture.
bool detect_tpose_first_frame(const Motion& motion);

// Local rotation from Euler angles (degrees) applied in the order of a joint's rotation channels.
glm::dquat rotation_from_channels(const std::vector<Channel>& channels, const double* degrees_per_channel);
// The inverse: angles (degrees) per channel of `channels` (position channels get 0).
void channels_from_rotation(const std::vector<Channel>& channels, const glm::dquat& q, double* degrees_out);

} // namespace duet
