// The PRNG is the project's own so that a seed means the same sequence everywhere.
#include <doctest/doctest.h>

#include <cstdint>

#include "ibrrt/detail/rng.hpp"

using ibrrt::detail::Pcg32;

TEST_CASE("PCG32 matches the reference generator's published output") {
  // pcg32-global-demo / pcg32_srandom_r(&rng, 42u, 54u): the first six outputs.
  Pcg32 rng(42u, 54u);
  const std::uint32_t expected[] = {0xa15c02b7u, 0x7b47f409u, 0xba1d3330u,
                                    0x83d2f293u, 0xbfa4784bu, 0xcbed606eu};
  for (std::uint32_t e : expected) CHECK(rng.next_u32() == e);
}

TEST_CASE("unit floats lie in [0, 1) and fill it evenly") {
  Pcg32 rng(7u, 3u);
  int buckets[10] = {};
  constexpr int kDraws = 200000;
  for (int i = 0; i < kDraws; ++i) {
    const float u = rng.next_unit_float();
    REQUIRE(u >= 0.0f);
    REQUIRE(u < 1.0f);
    ++buckets[static_cast<int>(u * 10.0f)];
  }
  // Each bucket expects 20000 draws; 5 sigma of a binomial(200000, 0.1) is about 670.
  for (int b : buckets) CHECK(std::abs(b - kDraws / 10) < 700);
}

TEST_CASE("uniform(lo, hi) stays in range and the same seed repeats the sequence") {
  Pcg32 a(123u, 9u), b(123u, 9u), c(124u, 9u);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const float x = a.uniform(-100.0f, 100.0f);
    CHECK(x >= -100.0f);
    CHECK(x <= 100.0f);
    CHECK(x == b.uniform(-100.0f, 100.0f));
    differs = differs || (x != c.uniform(-100.0f, 100.0f));
  }
  CHECK(differs);
}
