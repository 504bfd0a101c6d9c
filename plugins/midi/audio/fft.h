// fft.h: a small in-place radix-2 FFT, enough for spectrograms (no FFTW: it is GPL).
#pragma once

#include <complex>
#include <vector>

namespace duet::audio {

// Precomputed twiddles and bit reversal for one power-of-two size.
class Fft {
public:
    // Throws duet::Error unless n is a power of two >= 2.
    explicit Fft(size_t n);
    size_t size() const { return n_; }
    // Forward transform in place (no scaling); data.size() must equal size().
    void forward(std::vector<std::complex<double>>& data) const;

private:
    size_t n_;
    std::vector<size_t> reversed_;                 // bit-reversed index of each index
    std::vector<std::complex<double>> twiddles_;   // exp(-2 pi i k / n), k < n/2
};

} // namespace duet::audio
