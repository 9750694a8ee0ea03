// ibrrt — the transcendental functions the planners need, built so one seed gives one tree on
// every platform.
#pragma once

#include <cmath>

#include "ibrrt/config.hpp"

namespace ibrrt::inline IBRRT_ABI::detail {

// log and cube roots from +, -, *, / and sqrt alone (IEEE-exact operations), so the near
// radius — the only place the planners need transcendental functions — is bit-identical on every
// platform: picolibc's logf/powf and glibc's differ in the last bit for some arguments.
inline Scalar portable_log(Scalar x) {  // x > 0
  int e = 0;
  Scalar m = std::frexp(x, &e);  // x = m 2^e, m in [0.5, 1): exact
  if (m < Scalar(0.70710678)) {
    m *= 2;
    --e;
  }
  // log m = 2 atanh(t), t = (m - 1) / (m + 1), |t| < 0.172: 8 odd terms reach float precision.
  const Scalar t = (m - 1) / (m + 1);
  const Scalar t2 = t * t;
  Scalar sum = 0, power = t;
  for (int k = 1; k <= 15; k += 2) {
    sum += power / static_cast<Scalar>(k);
    power *= t2;
  }
  return 2 * sum + static_cast<Scalar>(e) * Scalar(0.69314718);
}

// x^(1/Dim) for x >= 0: sqrt in 2D, Newton's iteration for the cube root in 3D.
template <int Dim>
inline Scalar portable_root(Scalar x) {
  if (!(x > 0)) return 0;
  if constexpr (Dim == 2) {
    return std::sqrt(x);
  } else {
    int e = 0;
    (void)std::frexp(x, &e);
    Scalar y = std::ldexp(Scalar(1), e / 3);  // within a factor 2 of the root
    for (int i = 0; i < 8; ++i) y = (2 * y + x / (y * y)) / 3;
    return y;
  }
}

}  // namespace ibrrt::inline IBRRT_ABI::detail
