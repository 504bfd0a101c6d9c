// drawing.h: a tiny 2-D display list — filled polygons, polylines and text — written out as SVG
// or rasterized to an Image, so the chart's SVG and PNG always show the same thing.
#pragma once

#include "image.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace duet::viewer {

struct Rgba {
    uint8_t r = 0, g = 0, b = 0, a = 255;
};

struct Shape {
    enum Kind { Polygon, Polyline, Text } kind = Polygon;
    std::vector<glm::vec2> points;  // Polygon, Polyline; Text: points[0] is the baseline start
    Rgba fill{0, 0, 0, 0};          // Polygon fill; Text colour
    Rgba stroke{0, 0, 0, 0};        // Polygon outline, Polyline colour
    float width = 1;                // stroke width, px
    std::string text;               // Text
    float size = 13;                // Text: pixel height (13 = the font's own size)
    bool centred = false;           // Text: centred on points[0].x
    std::string css_class;          // SVG class (the tests count class="step")
    std::string attributes;         // extra SVG attributes, written as they are
};

struct Drawing {
    int width = 0, height = 0;
    Rgba background{255, 255, 255, 255};
    std::vector<Shape> shapes;

    void polygon(std::vector<glm::vec2> pts, Rgba fill, Rgba stroke = {0, 0, 0, 0}, float width = 1,
                 std::string css = "", std::string attributes = "");
    void line(glm::vec2 a, glm::vec2 b, Rgba stroke, float width = 1);
    void text(glm::vec2 at, std::string s, Rgba colour, float size = 13, bool centred = false, std::string css = "");
};

std::string to_svg(const Drawing& d);
// Rasterized with 3x3 supersampling per pixel; text with the built-in pixel font. Drawn
// `band_rows` pixel rows at a time: the same pixels for any band, and about 108 bytes of
// working memory per pixel of a band (the default, 96 rows of 1500 px: 16 MB).
Image to_image(const Drawing& d, int band_rows = 96);

} // namespace duet::viewer
