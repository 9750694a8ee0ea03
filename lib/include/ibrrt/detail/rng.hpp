// ibrrt — the project's own PRNG and uniform mapping, so one seed gives one sequence on every
// platform and standard library (std::uniform_real_distribution differs between them).
#pragma once

#include <cstdint>

#include "ibrrt/config.hpp"

namespace ibrrt::inline IBRRT_ABI::detail {

// PCG32 (O'Neill 2014): 64-bit LCG state, XSH-RR output. Small, fast, statistically sound.
class Pcg32 {
 public:
  explicit Pcg32(std::uint64_t seed = 1, std::uint64_t stream = 0x5851f42d4c957f2dULL) {
    seed_with(seed, stream);
  }

  void seed_with(std::uint64_t seed, std::uint64_t stream) {
    state_ = 0;
    inc_ = (stream << 1u) | 1u;
    next_u32();
    state_ += seed;
    next_u32();
  }

  std::uint32_t next_u32() {
    const std::uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + inc_;
    const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
    const auto rot = static_cast<std::uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }

  // Uniform in [0, 1): the top 24 bits (float's mantissa) scaled exactly by 2^-24.
  float next_unit_float() { return static_cast<float>(next_u32() >> 8) * 0x1.0p-24f; }

  // Uniform in [0, 1) with 53 bits, for double-precision users.
  double next_unit_double() {
    const std::uint64_t hi = next_u32() >> 5;  // 27 bits
    const std::uint64_t lo = next_u32() >> 6;  // 26 bits
    return static_cast<double>((hi << 26) | lo) * 0x1.0p-53;
  }

  // Uniform in [lo, hi] as a Scalar (hi reachable only through rounding).
  Scalar uniform(Scalar lo, Scalar hi) {
    if constexpr (sizeof(Scalar) == sizeof(float)) {
      return lo + static_cast<Scalar>(next_unit_float()) * (hi - lo);
    } else {
      return lo + static_cast<Scalar>(next_unit_double()) * (hi - lo);
    }
  }

  std::uint64_t state() const { return state_; }

 private:
  std::uint64_t state_ = 0;
  std::uint64_t inc_ = 1;
};

}  // namespace ibrrt::inline IBRRT_ABI::detail
