// font.cpp: building the atlas from ImGui's default font.
#include "font.h"

#include "duet/error.h"

#include <imgui.h>

#include <cstring>

namespace duet::viewer {

namespace {

Font build() {
    Font f;
    ImFontAtlas atlas;
    ImFontConfig cfg;
    cfg.SizePixels = 13.0f;
    cfg.OversampleH = cfg.OversampleV = 1;
    cfg.PixelSnapH = true;
    ImFont* font = atlas.AddFontDefault(&cfg);
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    atlas.GetTexDataAsAlpha8(&pixels, &w, &h);
    if (!font || !pixels || w <= 0 || h <= 0) throw Error("viewer: cannot build the built-in font atlas");
    f.width = w;
    f.height = h;
    f.alpha.assign(pixels, pixels + size_t(w) * size_t(h));
    f.line_height = font->FontSize;
    f.white_u = (atlas.TexUvWhitePixel.x);
    f.white_v = (atlas.TexUvWhitePixel.y);
    for (int c = 32; c < 128; ++c) {
        const ImFontGlyph* g = font->FindGlyph(ImWchar(c));
        Glyph& out = f.glyphs[c - 32];
        if (!g) g = font->FindGlyph(ImWchar('?'));
        out = {g->X0, g->Y0, g->X1, g->Y1, g->U0, g->V0, g->U1, g->V1, g->AdvanceX};
    }
    return f;
}

} // namespace

const Font& Font::builtin() {
    static const Font font = build();
    return font;
}

const Glyph& Font::glyph(char c) const {
    unsigned char u = static_cast<unsigned char>(c);
    if (u < 32 || u >= 128) u = '?';
    return glyphs[u - 32];
}

float Font::text_width(std::string_view text) const {
    float w = 0;
    for (char c : text) w += glyph(c).advance;
    return w;
}

} // namespace duet::viewer
