// The deterministic generator: fixed sequence, unbiased ranges.
#include <doctest/doctest.h>

#include <vector>

#include "duet/random.h"

TEST_CASE("the same seed gives the same sequence; different seeds differ") {
    duet::Random a(7), b(7), c(8);
    bool differs = false;
    for (int i = 0; i < 1000; ++i) {
        uint32_t x = a.next();
        CHECK(x == b.next());
        if (x != c.next()) differs = true;
    }
    CHECK(differs);
}

TEST_CASE("the sequence is pinned, so that every platform and every change agrees") {
    // PCG32 (XSH-RR, multiplier 6364136223846793005, increment 1442695040888963407) seeded as
    // Random::reseed does; integer arithmetic only, so these are the same everywhere. A change
    // here changes every generated danceplan: do it knowingly.
    duet::Random r(42);
    CHECK(r.next() == 3270867926u);
    CHECK(r.next() == 1795671209u);
    CHECK(r.next() == 1924641435u);
}

TEST_CASE("below(n) covers [0, n) evenly and uniform() stays in [0, 1)") {
    duet::Random r(1);
    std::vector<int> counts(6);
    for (int i = 0; i < 60000; ++i) counts[r.below(6)]++;
    for (int c : counts) CHECK(c == doctest::Approx(10000).epsilon(0.05));
    for (int i = 0; i < 10000; ++i) {
        double u = r.uniform();
        CHECK((u >= 0.0 && u < 1.0));
    }
}
