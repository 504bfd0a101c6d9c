// The radix-2 FFT against a direct DFT, and its refusals.
#include <doctest/doctest.h>

#include "fft.h"

#include <duet/error.h>

#include <cmath>
#include <numbers>

using duet::audio::Fft;

TEST_CASE("fft matches a direct DFT") {
    for (size_t n : {2u, 8u, 64u, 1024u}) {
        std::vector<std::complex<double>> x(n);
        for (size_t i = 0; i < n; ++i) x[i] = {std::sin(0.37 * double(i * i)), std::cos(1.3 * double(i))};
        std::vector<std::complex<double>> expected(n);
        for (size_t k = 0; k < n; ++k)
            for (size_t i = 0; i < n; ++i)
                expected[k] += x[i] * std::polar(1.0, -2.0 * std::numbers::pi * double(k * i % n) / double(n));
        Fft fft(n);
        fft.forward(x);
        double worst = 0;
        for (size_t k = 0; k < n; ++k) worst = std::max(worst, std::abs(x[k] - expected[k]));
        CHECK_MESSAGE(worst < 1e-9 * double(n), "n = ", n, " worst error ", worst);
    }
}

TEST_CASE("fft of a pure tone peaks at its bin") {
    const size_t n = 512;
    std::vector<std::complex<double>> x(n);
    for (size_t i = 0; i < n; ++i) x[i] = std::cos(2 * std::numbers::pi * 37.0 * double(i) / double(n));
    Fft(n).forward(x);
    CHECK(std::abs(x[37]) == doctest::Approx(n / 2.0).epsilon(1e-9));
    CHECK(std::abs(x[36]) < 1e-9);
}

TEST_CASE("fft refuses sizes that are not powers of two, and wrong buffers") {
    CHECK_THROWS_AS(Fft(0), duet::Error);
    CHECK_THROWS_AS(Fft(1000), duet::Error);
    Fft fft(16);
    std::vector<std::complex<double>> wrong(15);
    CHECK_THROWS_WITH_AS(fft.forward(wrong), doctest::Contains("expected 16"), duet::Error);
}
