// ibrrt cortex-m port — the job's line formatter, the libm agreement hash and the timing report.
#include "job.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace ibrrt::cm {

void Line::put(char c) {
  if (size_ + 1 < kCapacity) {
    buf_[size_++] = c;
    buf_[size_] = '\0';
  }
}

Line& Line::str(const char* s) {
  while (*s != '\0') put(*s++);
  return *this;
}

Line& Line::u64(std::uint64_t v) {
  char digits[20];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  while (n > 0) put(digits[--n]);
  return *this;
}

Line& Line::i64(std::int64_t v) {
  if (v < 0) {
    put('-');
    return u64(0 - static_cast<std::uint64_t>(v));
  }
  return u64(static_cast<std::uint64_t>(v));
}

Line& Line::hex32(std::uint32_t v) {
  for (int shift = 28; shift >= 0; shift -= 4) put("0123456789abcdef"[(v >> shift) & 0xFu]);
  return *this;
}

std::uint32_t float_bits(float v) {
  std::uint32_t b;
  std::memcpy(&b, &v, sizeof(b));
  return b;
}

Line& Line::bits(float v) { return hex32(float_bits(v)); }

// Exact: a float is M * 2^-shift with a 24-bit M, so its integer part and decimal digits come
// from integer arithmetic alone (no float formatting that could differ between C libraries).
Line& Line::fixed(float v, int decimals) {
  if (std::isnan(v)) return str("nan");
  const std::uint32_t b = float_bits(v);
  if (b >> 31) put('-');
  if (std::isinf(v)) return str("inf");
  const auto biased = static_cast<int>((b >> 23) & 0xFFu);
  const std::uint64_t mantissa = (b & 0x7F'FFFFu) | (biased != 0 ? 0x80'0000u : 0u);
  const int shift = 150 - (biased != 0 ? biased : 1);  // value = mantissa * 2^-shift
  std::uint64_t integer = 0;
  std::uint64_t frac = 0;
  int frac_shift = 0;  // frac / 2^frac_shift is the fractional part
  if (shift <= 0) {
    if (shift < -39) return str("big");  // |v| >= 2^63: not in any scene
    integer = mantissa << -shift;
  } else if (shift <= 59) {
    integer = mantissa >> shift;
    frac = mantissa & ((std::uint64_t{1} << shift) - 1);
    frac_shift = shift;
  }  // else |v| < 2^-35: rounds to 0 at any decimals we print
  char digits[12] = {};
  decimals = std::clamp(decimals, 0, 10);
  for (int i = 0; i < decimals; ++i) {
    frac *= 10;  // frac < 2^59, so no overflow
    digits[i] = static_cast<char>(frac_shift ? frac >> frac_shift : 0);
    if (frac_shift) frac &= (std::uint64_t{1} << frac_shift) - 1;
  }
  // Round half up on the exact remainder.
  if (frac_shift && (frac << 1) >= (std::uint64_t{1} << frac_shift)) {
    int i = decimals - 1;
    while (i >= 0 && digits[i] == 9) digits[i--] = 0;
    if (i >= 0) {
      ++digits[i];
    } else {
      ++integer;
    }
  }
  u64(integer);
  if (decimals > 0) put('.');
  for (int i = 0; i < decimals; ++i) put(static_cast<char>('0' + digits[i]));
  return *this;
}

std::uint32_t libm_hash() {
  std::uint32_t h = 2166136261u;
  auto mix = [&h](float f) {
    const std::uint32_t b = float_bits(f);
    for (int k = 0; k < 4; ++k) {
      h ^= (b >> (8 * k)) & 0xFFu;
      h *= 16777619u;
    }
  };
  for (std::int32_t n = 2; n <= 16385; ++n) {
    const auto x = static_cast<float>(n);
    mix(std::pow(std::log(x) / x, 1.0f / 2.0f));
    mix(std::pow(std::log(x) / x, 1.0f / 3.0f));
  }
  return h;
}

void report_timing(const Timing& timing, std::int64_t iterations, std::uint32_t max_ticks,
                   std::uint32_t max_steady_ticks, std::int64_t slowest, const IterationCounters& c,
                   std::uint64_t total_ticks, LineSink out, JobResult& result) {
  const std::int64_t n = std::min(iterations, timing.capacity);
  std::uint32_t median = 0;
  std::uint32_t p99 = 0;
  if (n > 0) {
    std::uint16_t* begin = timing.per_iteration;
    std::nth_element(begin, begin + n / 2, begin + n);
    median = begin[n / 2];
    std::nth_element(begin, begin + n * 99 / 100, begin + n);
    p99 = begin[n * 99 / 100];
  }
  const std::uint32_t k = timing.instructions_per_tick;
  result.median_ticks = median;
  result.max_ticks = max_ticks;
  result.total_ticks = total_ticks;
  Line()
      .str("target ticks_per_iteration median ")
      .u64(median)
      .str(" p99 ")
      .u64(p99)
      .str(" max ")
      .u64(max_ticks)
      .str(" total ")
      .u64(total_ticks)
      .str(" over ")
      .i64(n)
      .emit(out);
  Line()
      .str("target instructions_per_iteration median ")
      .u64(std::uint64_t{median} * k)
      .str(" p99 ")
      .u64(std::uint64_t{p99} * k)
      .str(" max ")
      .u64(std::uint64_t{max_ticks} * k)
      .str(" total ")
      .u64(total_ticks * k)
      .str(" max_without_rebuild ")
      .u64(std::uint64_t{max_steady_ticks} * k)
      .str(" (ticks x ")
      .u64(k)
      .str(", qemu -icount shift=0)")
      .emit(out);
  Line()
      .str("target slowest_iteration ")
      .i64(slowest)
      .str(" samples ")
      .u64(c.samples)
      .str(" state_checks ")
      .u64(c.state_checks)
      .str(" motion_checks ")
      .u64(c.motion_checks)
      .str(" narrowphase ")
      .u64(c.narrowphase)
      .str(" near_entries ")
      .u64(c.near_entries)
      .str(" hash_nodes ")
      .u64(c.hash_nodes)
      .str(" hash_rebuild_nodes ")
      .u64(c.hash_rebuild_nodes)
      .str(" rewired ")
      .u64(c.rewired)
      .str(" propagation_steps ")
      .u64(c.propagation_steps)
      .emit(out);
}

}  // namespace ibrrt::cm
