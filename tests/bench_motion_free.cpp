// bench_motion_free — what one World::motion_free call costs: a point robot among the 11 boxes
// of 2D-Cluttered (A), on 5-unit segments drawn anywhere in the bounds and then near the boxes
// (the expensive case). A measurement, not a test: ctest does not run it, and nothing in it can
// fail but a world that refuses the scene. Built with the tests (tests/CMakeLists.txt):
//   build/release/tests/bench_motion_free [ROUNDS]
// prints nanoseconds per call and the share of free segments for each set. Run it on an idle
// core (e.g. `taskset -c 1 nice -n -5 ...`); a build beside it changes the figures.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "ibrrt/detail/rng.hpp"
#include "ibrrt/world.hpp"

namespace {

using ibrrt::Vec;
using ibrrt::detail::Pcg32;

// Each coordinate drawn in its own statement: one sequence whatever the argument order.
Vec<2> uniform_vec(Pcg32& rng, float lo, float hi) {
  const float x = rng.uniform(lo, hi);
  const float y = rng.uniform(lo, hi);
  return Vec<2>(x, y);
}

Vec<2> unit_vec(Pcg32& rng) {
  for (;;) {
    const Vec<2> v = uniform_vec(rng, -1.0f, 1.0f);
    const float n = v.norm();
    if (n > 0.1f && n <= 1.0f) return v / n;
  }
}

// Times `rounds` passes over the segments; returns ns per call and sets *free_share.
double time_calls(const ibrrt::World<2>& w, const std::vector<Vec<2>>& from,
                  const std::vector<Vec<2>>& to, int rounds, double* free_share) {
  std::int64_t free_count = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int r = 0; r < rounds; ++r) {
    for (std::size_t i = 0; i < from.size(); ++i) free_count += w.motion_free(from[i], to[i]);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double calls = static_cast<double>(rounds) * static_cast<double>(from.size());
  *free_share = static_cast<double>(free_count) / calls;
  return 1e9 * seconds / calls;
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 500;
  if (rounds < 1) {
    std::fprintf(stderr, "usage: %s [ROUNDS >= 1]\n", argv[0]);
    return 2;
  }
  ibrrt::StaticWorld<2, 11> w;
  const float boxes[11][4] = {{31, -67.5f, 2, 27}, {10, -80, 43, 2}, {10, -55, 43, 2},
                              {20, -65, 3, 10},    {20, -75, 3, 10}, {10, -60, 3, 10},
                              {10, -70, 3, 10},    {0, -65, 3, 10},  {0, -75, 3, 10},
                              {-10, -60, 3, 10},   {-10, -70, 3, 10}};
  bool ok = w.init(ibrrt::Aabb<2>{Vec<2>(-100, -100), Vec<2>(100, 100)},
                   ibrrt::Robot<2>::point()) == ibrrt::Status::ok;
  for (const auto& b : boxes) {
    ok = ok && w.add_box(Vec<2>(b[0], b[1]), Vec<2>(b[2], b[3])) == ibrrt::Status::ok;
  }
  ok = ok && w.finalize() == ibrrt::Status::ok;
  if (!ok) {
    std::fprintf(stderr, "bench_motion_free: the world refused 2D-Cluttered (A)\n");
    return 1;
  }

  Pcg32 rng(77);
  constexpr std::size_t kSegments = 4096;
  std::vector<Vec<2>> from(kSegments), to(kSegments);
  for (std::size_t i = 0; i < kSegments; ++i) {
    do {
      from[i] = uniform_vec(rng, -100, 100);
      to[i] = from[i] + 5.0f * unit_vec(rng);
    } while (!w.in_bounds(to[i]));
  }
  double share = 0;
  const double anywhere = time_calls(w, from, to, rounds, &share);
  std::printf(
      "motion_free, point robot, 2D-Cluttered (A), |ab| = 5, anywhere: %.1f ns per call, "
      "%.1f%% free\n",
      anywhere, 100 * share);

  for (std::size_t i = 0; i < kSegments; ++i) {
    do {
      const float x = rng.uniform(-20, 40);
      const float y = rng.uniform(-90, -45);
      from[i] = Vec<2>(x, y);
      to[i] = from[i] + 5.0f * unit_vec(rng);
    } while (!w.in_bounds(to[i]));
  }
  const double near = time_calls(w, from, to, rounds, &share);
  std::printf("motion_free near the boxes: %.1f ns per call, %.1f%% free\n", near, 100 * share);
  return 0;
}
