// yuv.cpp: RGBA to yuv420p in integers, vectorized by the compiler at -O3 (CMakeLists.txt).
#include "yuv.h"

#include "duet/error.h"

namespace duet::viewer {

void to_yuv420p(const Image& image, std::vector<uint8_t>& out) {
    const int w = image.width, h = image.height;
    if (w % 2 || h % 2) throw Error("viewer: yuv420p needs an even width and height");
    const size_t luma = size_t(w) * size_t(h), chroma = luma / 4;
    out.resize(luma + 2 * chroma);
    uint8_t* y_plane = out.data();
    uint8_t* u_plane = y_plane + luma;
    uint8_t* v_plane = u_plane + chroma;
    // BT.601's matrix (Y = 16 + (65.481 R + 128.553 G + 24.966 B) / 255 and so on) in 16-bit
    // fixed point: the coefficients times 1024 / 255, rounded so that each chroma row sums to 0.
    // Two passes, Y and then U and V: each loop on its own vectorizes (bench_viewer: yuv420p).
    for (int y = 0; y < h; ++y) {
        const uint8_t* p = image.at(0, y);
        uint8_t* o = y_plane + size_t(y) * size_t(w);
        for (int x = 0; x < w; ++x) {
            const int r = p[4 * x], g = p[4 * x + 1], b = p[4 * x + 2];
            o[x] = uint8_t(((263 * r + 516 * g + 100 * b + 512) >> 10) + 16);
        }
    }
    const int cw = w / 2;
    for (int y = 0; y < h / 2; ++y) {
        const uint8_t* top = image.at(0, 2 * y);
        const uint8_t* bottom = image.at(0, 2 * y + 1);
        uint8_t* u = u_plane + size_t(y) * size_t(cw);
        uint8_t* v = v_plane + size_t(y) * size_t(cw);
        for (int x = 0; x < cw; ++x) {
            const int i = 8 * x;
            // Sums of the four pixels: the fixed point's 1024 and the 4 divided out together (>> 12).
            const int r = top[i] + top[i + 4] + bottom[i] + bottom[i + 4];
            const int g = top[i + 1] + top[i + 5] + bottom[i + 1] + bottom[i + 5];
            const int b = top[i + 2] + top[i + 6] + bottom[i + 2] + bottom[i + 6];
            u[x] = uint8_t(((-152 * r - 298 * g + 450 * b + 2048) >> 12) + 128);
            v[x] = uint8_t(((450 * r - 377 * g - 73 * b + 2048) >> 12) + 128);
        }
    }
}

} // namespace duet::viewer
