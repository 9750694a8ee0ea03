// The near radius's log and roots are the project's own (bit-identical on every platform); they
// must also be accurate.
#include <doctest/doctest.h>

#include <cmath>

#include "ibrrt/detail/portable_math.hpp"

using namespace ibrrt;

TEST_CASE("portable_log agrees with std::log to float precision") {
  for (double x = 1.0; x < 1e8; x *= 1.37) {
    const auto xf = static_cast<Scalar>(x);
    const double want = std::log(static_cast<double>(xf));
    const double got = static_cast<double>(detail::portable_log(xf));
    CHECK(std::abs(got - want) <= 4e-7 * (1.0 + std::abs(want)));
  }
  CHECK(detail::portable_log(Scalar(1)) == Scalar(0));
}

TEST_CASE("portable_root is sqrt in 2D and an accurate cube root in 3D") {
  for (double x = 1e-6; x < 1e9; x *= 1.91) {
    const auto xf = static_cast<Scalar>(x);
    CHECK(detail::portable_root<2>(xf) == std::sqrt(xf));
    const double want = std::cbrt(static_cast<double>(xf));
    CHECK(std::abs(static_cast<double>(detail::portable_root<3>(xf)) - want) <= 3e-7 * want);
  }
  CHECK(detail::portable_root<3>(Scalar(0)) == Scalar(0));
}
