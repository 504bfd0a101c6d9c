// raster.cpp: the display list to SVG text and to pixels.
#include "drawing.h"

#include "font.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace duet::viewer {

void Drawing::polygon(std::vector<glm::vec2> pts, Rgba fill, Rgba stroke, float w, std::string css, std::string attr) {
    Shape s;
    s.kind = Shape::Polygon;
    s.points = std::move(pts);
    s.fill = fill;
    s.stroke = stroke;
    s.width = w;
    s.css_class = std::move(css);
    s.attributes = std::move(attr);
    shapes.push_back(std::move(s));
}

void Drawing::line(glm::vec2 a, glm::vec2 b, Rgba stroke, float w) {
    Shape s;
    s.kind = Shape::Polyline;
    s.points = {a, b};
    s.stroke = stroke;
    s.width = w;
    shapes.push_back(std::move(s));
}

void Drawing::text(glm::vec2 at, std::string str, Rgba colour, float size, bool centred, std::string css) {
    Shape s;
    s.kind = Shape::Text;
    s.points = {at};
    s.fill = colour;
    s.text = std::move(str);
    s.size = size;
    s.centred = centred;
    s.css_class = std::move(css);
    shapes.push_back(std::move(s));
}

// ---- SVG -------------------------------------------------------------------------------

namespace {

std::string colour(Rgba c) {
    char b[16];
    std::snprintf(b, sizeof b, "#%02x%02x%02x", c.r, c.g, c.b);
    return b;
}

std::string num(float v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f", double(v));
    return b;
}

std::string escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '&') o += "&amp;";
        else if (c == '<') o += "&lt;";
        else if (c == '>') o += "&gt;";
        else if (c == '"') o += "&quot;";
        else o += c;
    }
    return o;
}

std::string paint(const char* what, Rgba c) {
    if (c.a == 0) return std::string(" ") + what + "=\"none\"";
    std::string s = std::string(" ") + what + "=\"" + colour(c) + "\"";
    if (c.a != 255) s += std::string(" ") + what + "-opacity=\"" + num(c.a / 255.0f) + "\"";
    return s;
}

} // namespace

std::string to_svg(const Drawing& d) {
    std::string o = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    o += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(d.width) + "\" height=\"" +
         std::to_string(d.height) + "\" viewBox=\"0 0 " + std::to_string(d.width) + " " + std::to_string(d.height) + "\">\n";
    o += "<rect width=\"100%\" height=\"100%\"" + paint("fill", d.background) + "/>\n";
    for (const Shape& s : d.shapes) {
        std::string cls = s.css_class.empty() ? "" : " class=\"" + s.css_class + "\"";
        std::string extra = s.attributes.empty() ? "" : " " + s.attributes;
        if (s.kind == Shape::Text) {
            o += "<text" + cls + " x=\"" + num(s.points[0].x) + "\" y=\"" + num(s.points[0].y) + "\" font-family=\"monospace\" font-size=\"" +
                 num(s.size) + "\"" + (s.centred ? " text-anchor=\"middle\"" : "") + paint("fill", s.fill) + ">" + escape(s.text) + "</text>\n";
            continue;
        }
        std::string pts;
        for (const auto& p : s.points) pts += (pts.empty() ? "" : " ") + num(p.x) + "," + num(p.y);
        if (s.kind == Shape::Polygon)
            o += "<polygon" + cls + extra + " points=\"" + pts + "\"" + paint("fill", s.fill) + paint("stroke", s.stroke) +
                 (s.stroke.a ? " stroke-width=\"" + num(s.width) + "\"" : "") + "/>\n";
        else
            o += "<polyline" + cls + extra + " points=\"" + pts + "\" fill=\"none\"" + paint("stroke", s.stroke) + " stroke-width=\"" +
                 num(s.width) + "\"/>\n";
    }
    o += "</svg>\n";
    return o;
}

// ---- pixels ----------------------------------------------------------------------------

namespace {

constexpr int kSS = 3;  // supersampling per axis

// One horizontal band of the supersampled picture: sample rows y0 .. y0 + h - 1 of a picture
// `full_h` samples tall. Drawing into bands one after another gives the same samples as drawing
// into one canvas the picture's size (every sample is computed from the shapes alone, in their
// order), with memory bounded by the band: a whole chart page at 3x3 floats would be over 1 GB.
struct Canvas {
    int w, h, y0, full_h;
    std::vector<float> rgb;  // premultiplied over an opaque background
    Canvas(int w_, int h_, int y0_, int full_h_) : w(w_), h(h_), y0(y0_), full_h(full_h_), rgb(size_t(w_) * size_t(h_) * 3) {}
    void clear(Rgba bg) {
        for (size_t i = 0; i < size_t(w) * size_t(h); ++i) {
            rgb[i * 3] = bg.r;
            rgb[i * 3 + 1] = bg.g;
            rgb[i * 3 + 2] = bg.b;
        }
    }
    void blend(int x, int y, Rgba c, float cover) {
        if (x < 0 || y < y0 || x >= w || y >= y0 + h) return;
        float a = c.a / 255.0f * cover;
        float* p = &rgb[(size_t(y - y0) * size_t(w) + size_t(x)) * 3];
        p[0] += (c.r - p[0]) * a;
        p[1] += (c.g - p[1]) * a;
        p[2] += (c.b - p[2]) * a;
    }
};

// Even-odd scanline fill at sample centres (coordinates already scaled to the canvas).
void fill_polygon(Canvas& cv, const std::vector<glm::vec2>& pts, Rgba c) {
    if (pts.size() < 3 || c.a == 0) return;
    float ymin = pts[0].y, ymax = pts[0].y;
    for (const auto& p : pts) ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
    int y0 = std::max(0, int(std::floor(ymin))), y1 = std::min(cv.full_h - 1, int(std::ceil(ymax)));
    y0 = std::max(y0, cv.y0), y1 = std::min(y1, cv.y0 + cv.h - 1);
    std::vector<float> xs;
    for (int y = y0; y <= y1; ++y) {
        float sy = y + 0.5f;
        xs.clear();
        for (size_t i = 0; i < pts.size(); ++i) {
            glm::vec2 a = pts[i], b = pts[(i + 1) % pts.size()];
            if ((a.y <= sy && b.y > sy) || (b.y <= sy && a.y > sy)) xs.push_back(a.x + (sy - a.y) / (b.y - a.y) * (b.x - a.x));
        }
        std::sort(xs.begin(), xs.end());
        for (size_t k = 0; k + 1 < xs.size(); k += 2) {
            int xa = std::max(0, int(std::ceil(xs[k] - 0.5f))), xb = std::min(cv.w - 1, int(std::floor(xs[k + 1] - 0.5f)));
            for (int x = xa; x <= xb; ++x) cv.blend(x, y, c, 1.0f);
        }
    }
}

void stroke_segment(Canvas& cv, glm::vec2 a, glm::vec2 b, float width, Rgba c) {
    glm::vec2 d = b - a;
    float len = glm::length(d);
    if (len < 1e-4f) return;
    glm::vec2 n = glm::vec2(-d.y, d.x) / len * (width * 0.5f);
    fill_polygon(cv, {a + n, b + n, b - n, a - n}, c);
}

void draw_text(Canvas& cv, const Shape& s) {
    const Font& f = Font::builtin();
    // Whole-number scales of the pixel font keep it legible; 13 px is scale 1.
    float scale = std::max(1.0f, std::round(s.size / 13.0f)) * kSS;
    float x = s.points[0].x * kSS, base = s.points[0].y * kSS;
    if (s.centred) x -= f.text_width(s.text) * scale * 0.5f;
    float top = base - f.line_height * scale * 0.8f;  // the baseline sits about 80% down the line
    for (char ch : s.text) {
        const Glyph& g = f.glyph(ch);
        int gw = int(std::lround((g.u1 - g.u0) * f.width)), gh = int(std::lround((g.v1 - g.v0) * f.height));
        int ux = int(std::lround(g.u0 * f.width)), vy = int(std::lround(g.v0 * f.height));
        for (int gy = 0; gy < gh; ++gy)
            for (int gx = 0; gx < gw; ++gx) {
                float cover = f.alpha[size_t(vy + gy) * size_t(f.width) + size_t(ux + gx)] / 255.0f;
                if (cover <= 0) continue;
                int px = int(std::floor(x + (g.x0 + gx) * scale)), py = int(std::floor(top + (g.y0 + gy) * scale));
                for (int sy = 0; sy < int(scale); ++sy)
                    for (int sx = 0; sx < int(scale); ++sx) cv.blend(px + sx, py + sy, s.fill, cover);
            }
        x += g.advance * scale;
    }
}

} // namespace

namespace {

// The sample rows a shape can touch, from its points, its stroke and, for text, the font's line.
void sample_rows(const Shape& s, float& lo, float& hi) {
    lo = 1e30f, hi = -1e30f;
    for (const auto& p : s.points) lo = std::min(lo, p.y * kSS), hi = std::max(hi, p.y * kSS);
    float margin = s.width * kSS + 2;
    if (s.kind == Shape::Text) margin = 4 * Font::builtin().line_height * std::max(1.0f, std::round(s.size / 13.0f)) * kSS;
    lo -= margin, hi += margin;
}

void draw_shape(Canvas& cv, const Shape& s) {
    std::vector<glm::vec2> pts;
    for (const auto& p : s.points) pts.push_back(p * float(kSS));
    if (s.kind == Shape::Polygon) {
        fill_polygon(cv, pts, s.fill);
        if (s.stroke.a)
            for (size_t i = 0; i < pts.size(); ++i) stroke_segment(cv, pts[i], pts[(i + 1) % pts.size()], s.width * kSS, s.stroke);
    } else if (s.kind == Shape::Polyline) {
        for (size_t i = 0; i + 1 < pts.size(); ++i) stroke_segment(cv, pts[i], pts[i + 1], s.width * kSS, s.stroke);
    } else {
        draw_text(cv, s);
    }
}

} // namespace

Image to_image(const Drawing& d, int band_rows) {
    std::vector<std::pair<float, float>> rows(d.shapes.size());
    for (size_t i = 0; i < d.shapes.size(); ++i) sample_rows(d.shapes[i], rows[i].first, rows[i].second);
    Image img(d.width, d.height);
    band_rows = std::max(1, band_rows);
    Canvas cv(d.width * kSS, std::min(band_rows, std::max(1, d.height)) * kSS, 0, d.height * kSS);
    for (int top = 0; top < d.height; top += band_rows) {
        int n = std::min(band_rows, d.height - top);
        cv.y0 = top * kSS;
        cv.h = n * kSS;
        cv.clear(d.background);
        for (size_t i = 0; i < d.shapes.size(); ++i)
            if (rows[i].second >= float(cv.y0) && rows[i].first < float(cv.y0 + cv.h)) draw_shape(cv, d.shapes[i]);
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < d.width; ++x) {
                float sum[3] = {0, 0, 0};
                for (int sy = 0; sy < kSS; ++sy)
                    for (int sx = 0; sx < kSS; ++sx) {
                        const float* p = &cv.rgb[(size_t(y * kSS + sy) * size_t(cv.w) + size_t(x * kSS + sx)) * 3];
                        for (int k = 0; k < 3; ++k) sum[k] += p[k];
                    }
                uint8_t* o = img.at(x, top + y);
                for (int k = 0; k < 3; ++k) o[k] = uint8_t(std::clamp(std::lround(sum[k] / (kSS * kSS)), 0L, 255L));
                o[3] = 255;
            }
    }
    return img;
}

} // namespace duet::viewer
