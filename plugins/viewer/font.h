// font.h: the HUD's and the chart's font — Dear ImGui's built-in ProggyClean (13 px), rasterized
// once into an alpha atlas through ImFontAtlas. Only the atlas is used, not ImGui's drawing.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace duet::viewer {

struct Glyph {
    float x0, y0, x1, y1;  // quad in pixels relative to the pen (y down from the line's top)
    float u0, v0, u1, v1;  // atlas coordinates 0..1
    float advance;
};

struct Font {
    int width = 0, height = 0;   // the atlas
    std::vector<uint8_t> alpha;  // width * height coverage values
    float line_height = 13;
    float white_u = 0, white_v = 0;  // a fully covered texel, for solid rectangles

    // The shared font (built on first use).
    static const Font& builtin();
    // The glyph of a character; '?' for characters outside printable ASCII.
    const Glyph& glyph(char c) const;
    // Width in pixels of a string at scale 1.
    float text_width(std::string_view text) const;

    Glyph glyphs[96];  // printable ASCII 32..127
};

} // namespace duet::viewer
