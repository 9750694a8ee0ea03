// No heap, Eigen's way: EIGEN_RUNTIME_NO_MALLOC with allocation forbidden after init. This file is
// linked (tests/no_heap_link.cmake) against a copy of the library compiled with
// IBRRT_EIGEN_NO_MALLOC, whose config.hpp routes eigen_assert to the assert sink even under
// NDEBUG, so the check holds in release builds too. Every planner, every robot among every
// obstacle kind, 2D and 3D (tests/no_heap_link/planning_loop.hpp), runs with
// Eigen::internal::set_is_malloc_allowed(false); any Eigen heap allocation in lib/ reaches the
// sink below. Fixed-size Eigen types never allocate, so this guards the library against dynamic
// ones (MatrixX, VectorX, heap temporaries) creeping in.
#include "no_heap_link/planning_loop.hpp"  // first: ibrrt's config.hpp must precede Eigen

#include <doctest/doctest.h>

#include <cstdio>
#include <cstring>

#ifndef EIGEN_RUNTIME_NO_MALLOC
#error \
    "test_eigen_no_malloc needs the IBRRT_EIGEN_NO_MALLOC library copy (tests/no_heap_link.cmake)"
#endif

namespace {
int g_failures = 0;
char g_last[1024] = "";
}  // namespace

// The assert sink of this test: records what failed (Eigen's "is_malloc_allowed()" check, or any
// IBRRT_ASSERT), so a test can both expect and forbid it.
extern "C" void ibrrt_assert_failed(const char* file, int line, const char* expression) {
  ++g_failures;
  std::snprintf(g_last, sizeof g_last, "%s:%d: %s", file, line, expression);
}

TEST_CASE("the check is live: an Eigen heap allocation while forbidden reaches the sink") {
  g_failures = 0;
  Eigen::internal::set_is_malloc_allowed(false);
  {
    Eigen::VectorXf v(64);  // a dynamic-size vector: Eigen's aligned_malloc
    v.setZero();
    CHECK(v.sum() == 0.0f);
  }
  Eigen::internal::set_is_malloc_allowed(true);
  INFO("last failure: " << g_last);
  CHECK(g_failures >= 1);
  CHECK(std::strstr(g_last, "malloc") != nullptr);
#ifdef NDEBUG
  MESSAGE("NDEBUG is defined: the check is on in this release build");
#endif
}

TEST_CASE("no Eigen allocation after init: every planner, robot and obstacle kind, 2D and 3D") {
  g_failures = 0;
  g_last[0] = '\0';
  int runs = 0;
  const bool ok = ibrrt::no_heap::every_robot_every_planner(
      [] { Eigen::internal::set_is_malloc_allowed(false); },
      [] { Eigen::internal::set_is_malloc_allowed(true); },
      [&runs](const char* name, const ibrrt::no_heap::Outcome& o) {
        ++runs;
        INFO(name << ": init " << ibrrt::to_string(o.init) << ", solve "
                  << ibrrt::to_string(o.solve));
        CHECK(o.init == ibrrt::Status::ok);
      });
  CHECK(ok);
  CHECK(runs == 24);
  INFO("last failure: " << g_last);
  CHECK(g_failures == 0);
}
