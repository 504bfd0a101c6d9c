// yuv.h: a frame as the planar YUV 4:2:0 that H.264 and VP9 store (ffmpeg's yuv420p), so that
// ffmpeg neither converts it nor reads the 4-byte RGBA pixels through its pipe (encoder.cpp).
#pragma once

#include "image.h"

#include <cstdint>
#include <vector>

namespace duet::viewer {

// `image` (even width and height) as yuv420p in `out`: the Y plane, then U, then V, each row by
// row from the top. ITU-R BT.601 in limited range (Y 16..235, U and V 16..240), what ffmpeg makes
// of RGB by default; each U and V sample is the mean of its 2 x 2 pixels. Alpha is ignored.
void to_yuv420p(const Image& image, std::vector<uint8_t>& out);

} // namespace duet::viewer
