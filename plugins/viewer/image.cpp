// image.cpp: PNG in and out through libpng's memory callbacks.
#include "image.h"

#include "duet/error.h"

#include <png.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace duet::viewer {

void Image::flip_rows() {
    size_t row = size_t(width) * 4;
    std::vector<uint8_t> tmp(row);
    for (int y = 0; y < height / 2; ++y) {
        uint8_t* a = &rgba[size_t(y) * row];
        uint8_t* b = &rgba[size_t(height - 1 - y) * row];
        std::memcpy(tmp.data(), a, row);
        std::memcpy(a, b, row);
        std::memcpy(b, tmp.data(), row);
    }
}

namespace {

void write_to_string(png_structp png, png_bytep data, png_size_t n) {
    static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), n);
}
void flush_nothing(png_structp) {}

struct Reader {
    std::string_view bytes;
    size_t pos = 0;
};

void read_from_view(png_structp png, png_bytep out, png_size_t n) {
    auto* r = static_cast<Reader*>(png_get_io_ptr(png));
    if (r->bytes.size() - r->pos < n) png_error(png, "truncated PNG data");
    std::memcpy(out, r->bytes.data() + r->pos, n);
    r->pos += n;
}

// libpng reports errors by longjmp; its message is kept here and thrown after the jump.
void on_error(png_structp png, png_const_charp message) {
    auto* text = static_cast<std::string*>(png_get_error_ptr(png));
    *text = message ? message : "libpng error";
    png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

} // namespace

std::string encode_png(const Image& image, int level) {
    std::string out, error;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, on_error, on_warning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) throw Error("viewer: cannot create a PNG writer");
    std::vector<png_bytep> rows(size_t(image.height));
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        throw Error("viewer: PNG encoding failed: " + error);
    }
    png_set_write_fn(png, &out, write_to_string, flush_nothing);
    png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8, PNG_COLOR_TYPE_RGBA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, std::clamp(level, 0, 9));
    // The Up filter compresses rendered frames well at a fraction of the adaptive filters' cost.
    png_set_filter(png, PNG_FILTER_TYPE_BASE, level <= 3 ? PNG_FILTER_UP : PNG_ALL_FILTERS);
    for (int y = 0; y < image.height; ++y) rows[size_t(y)] = const_cast<png_bytep>(image.at(0, y));
    png_set_rows(png, info, rows.data());
    png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
    png_destroy_write_struct(&png, &info);
    return out;
}

Image decode_png(std::string_view bytes, const std::string& name) {
    if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
        throw Error(name + ": byte 0: not a PNG file (expected the PNG signature)");
    std::string error;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, on_error, on_warning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) throw Error("viewer: cannot create a PNG reader");
    Reader reader{bytes, 0};
    Image img;
    std::vector<png_bytep> rows;
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        throw Error(name + ": bad PNG: " + error);
    }
    png_set_read_fn(png, &reader, read_from_view);
    png_read_info(png, info);
    png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
    if (w == 0 || h == 0 || w > 16384 || h > 16384) png_error(png, "image size out of range (1..16384)");
    png_set_expand(png);
    png_set_strip_16(png);
    png_set_gray_to_rgb(png);
    png_set_add_alpha(png, 0xFF, PNG_FILLER_AFTER);
    png_read_update_info(png, info);
    img = Image(int(w), int(h));
    rows.resize(h);
    for (png_uint_32 y = 0; y < h; ++y) rows[y] = img.at(0, int(y));
    png_read_image(png, rows.data());
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
    return img;
}

double mean_abs_difference(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height)
        throw Error("viewer: images differ in size: " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                    " and " + std::to_string(b.width) + "x" + std::to_string(b.height));
    if (a.rgba.empty()) return 0;
    double sum = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i) sum += std::abs(int(a.rgba[i]) - int(b.rgba[i]));
    return sum / double(a.rgba.size());
}

} // namespace duet::viewer
