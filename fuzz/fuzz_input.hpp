// ibrrt fuzz — decoding a fuzzer's bytes into values, and the check that stops on a finding.
//
// The same decoder serves libFuzzer and the replay drivers (replay_main.cpp), so a corpus file
// means the same thing to both. Reads past the end give zeros: every input decodes to something,
// and a short input is the "all defaults" case that libFuzzer starts from.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>

// A broken invariant: print where and what, then abort (libFuzzer reports it as a crash, the
// replay test fails).
#define FUZZ_CHECK(cond, ...)                                                            \
  do {                                                                                   \
    if (!(cond)) {                                                                       \
      std::fprintf(stderr, "%s:%d: FUZZ_CHECK(%s) failed: ", __FILE__, __LINE__, #cond); \
      std::fprintf(stderr, __VA_ARGS__);                                                 \
      std::fputc('\n', stderr);                                                          \
      std::abort();                                                                      \
    }                                                                                    \
  } while (0)

namespace ibrrt::fuzz {

// A finding already reported and not yet fixed, named in docs/robustness.md ("Findings"). The
// replay tests check everything (a known finding fails its regression input until it is fixed);
// a campaign lists the known ones in IBRRT_FUZZ_KNOWN (comma-separated; fuzz/run.sh passes
// fuzz/known-findings) so that it looks for new ones instead of finding the same one again.
inline bool known(const char* id) {
  const char* list = std::getenv("IBRRT_FUZZ_KNOWN");
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(id);
  for (const char* p = list; (p = std::strstr(p, id)) != nullptr; p += n) {
    const bool starts = p == list || p[-1] == ',';
    const bool ends = p[n] == '\0' || p[n] == ',';
    if (starts && ends) return true;
  }
  return false;
}

class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::size_t remaining() const { return size_ - at_; }
  bool empty() const { return at_ >= size_; }

  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : std::uint8_t{0}; }
  // The k-th byte from the end (0 past the start), whatever the cursor: settings added to a
  // target later read these, so the inputs already in the corpus keep their meaning otherwise.
  std::uint8_t tail(std::size_t k) const { return k < size_ ? data_[size_ - 1 - k] : 0; }
  std::uint16_t u16() {
    const auto lo = byte();
    return static_cast<std::uint16_t>(lo | (byte() << 8));
  }
  std::uint32_t u32() {
    const std::uint32_t lo = u16();
    return lo | (static_cast<std::uint32_t>(u16()) << 16);
  }
  bool flag() { return (byte() & 1u) != 0; }

  // An integer in [lo, hi] (inclusive), from one byte when the range fits, else two.
  int range(int lo, int hi) {
    const auto span = static_cast<std::uint32_t>(hi - lo) + 1;
    const std::uint32_t v = span <= 256 ? byte() : u16();
    return lo + static_cast<int>(v % span);
  }

  // A float in [0, 1] with 65536 steps; both ends are reachable exactly.
  float unit() { return static_cast<float>(u16()) / 65535.0f; }
  float uniform(float lo, float hi) {
    const float t = unit();
    return t >= 1.0f ? hi : lo + t * (hi - lo);
  }
  // 2^k for k in [lo_exp, hi_exp]: scales that span orders of magnitude.
  float power_of_two(int lo_exp, int hi_exp) { return std::ldexp(1.0f, range(lo_exp, hi_exp)); }
  // Any bit pattern: NaN, infinities, denormals, -0 (for the "hostile" inputs).
  float raw_float() {
    const std::uint32_t bits = u32();
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

// The lines of text as an editor counts them (a last line without '\n' counts).
inline int count_lines(std::string_view text) {
  int n = 1;
  for (char c : text) n += c == '\n';
  return n;
}

// True when the n values at v are all finite.
inline bool all_finite(const double* v, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

}  // namespace ibrrt::fuzz
