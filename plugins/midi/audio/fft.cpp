// fft.cpp: iterative Cooley-Tukey, decimation in time.
#include "fft.h"

#include <duet/error.h>

#include <cmath>
#include <numbers>
#include <string>

namespace duet::audio {

Fft::Fft(size_t n) : n_(n) {
    if (n < 2 || (n & (n - 1)) != 0)
        throw Error("fft: size " + std::to_string(n) + " is not a power of two (expected 2, 4, 8, ...)");
    size_t bits = 0;
    while ((size_t(1) << bits) < n) ++bits;
    reversed_.resize(n);
    for (size_t i = 0; i < n; ++i) {
        size_t r = 0;
        for (size_t b = 0; b < bits; ++b)
            if (i & (size_t(1) << b)) r |= size_t(1) << (bits - 1 - b);
        reversed_[i] = r;
    }
    twiddles_.resize(n / 2);
    for (size_t k = 0; k < n / 2; ++k) {
        double angle = -2.0 * std::numbers::pi * double(k) / double(n);
        twiddles_[k] = {std::cos(angle), std::sin(angle)};
    }
}

void Fft::forward(std::vector<std::complex<double>>& data) const {
    if (data.size() != n_)
        throw Error("fft: got " + std::to_string(data.size()) + " values (expected " + std::to_string(n_) + ")");
    for (size_t i = 0; i < n_; ++i)
        if (i < reversed_[i]) std::swap(data[i], data[reversed_[i]]);
    for (size_t len = 2; len <= n_; len <<= 1) {
        size_t half = len / 2, step = n_ / len;
        for (size_t start = 0; start < n_; start += len) {
            for (size_t k = 0; k < half; ++k) {
                std::complex<double> odd = data[start + k + half] * twiddles_[k * step];
                data[start + k + half] = data[start + k] - odd;
                data[start + k] += odd;
            }
        }
    }
}

} // namespace duet::audio
