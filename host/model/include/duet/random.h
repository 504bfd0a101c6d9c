// duet/random.h: a seeded random generator whose sequence is the same on every platform.
//
// The standard library's distributions are implementation-defined, so plans generated with
// them could differ between compilers. This is PCG32 (O'Neill 2014) with our own, exact,
// integer-only range reduction.
#pragma once

#include <cstdint>

namespace duet {

class Random {
public:
    explicit Random(uint64_t seed = 0) { reseed(seed); }
    void reseed(uint64_t seed) {
        state_ = 0;
        next();
        state_ += seed;
        next();
    }
    // 32 uniformly distributed bits.
    uint32_t next() {
        uint64_t old = state_;
        state_ = old * 6364136223846793005ULL + 1442695040888963407ULL;
        uint32_t xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
        uint32_t rot = uint32_t(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
    }
    // Uniform integer in [0, n), without modulo bias; n > 0.
    uint32_t below(uint32_t n) {
        uint32_t threshold = (0u - n) % n;
        for (;;) {
            uint32_t r = next();
            if (r >= threshold) return r % n;
        }
    }
    // Uniform double in [0, 1) with 32 bits of resolution (exact on every platform).
    double uniform() { return next() * (1.0 / 4294967296.0); }

private:
    uint64_t state_ = 0;
};

} // namespace duet
