// image.h: an RGBA8 image in memory and its PNG encoding (libpng).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace duet::viewer {

struct Image {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // rows top to bottom, 4 bytes a pixel

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgba(size_t(w) * size_t(h) * 4, 0) {}
    uint8_t* at(int x, int y) { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
    const uint8_t* at(int x, int y) const { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
    void flip_rows();  // OpenGL reads bottom-up
};

// PNG bytes of the image. `level` is zlib's 0-9: frames favour speed (1), charts size (9).
std::string encode_png(const Image& image, int level = 1);
// An RGBA image from PNG bytes (any bit depth or colour type). `name` is for the error message.
Image decode_png(std::string_view bytes, const std::string& name);

// Mean absolute difference per channel (0..255) of two images of the same size; throws if the
// sizes differ.
double mean_abs_difference(const Image& a, const Image& b);

} // namespace duet::viewer
