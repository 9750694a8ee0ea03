// ibrrt cortex-m port — the firmware: IB-RRT* on built-in scenes from static storage, results
// over semihosting, and the run's status as the exit status QEMU returns.
//
// Arguments come from semihosting's command line (qemu -semihosting-config ...,arg=...); the
// first word is the program's name. All optional:
//   --seed N         PRNG seed (default 1)
//   --iterations N   iterations per job (defaults: job.hpp)
//   --job 2d|3d      run one of the image's jobs only
//   --check-assert   call the assert sink (the test checks its message and status 3)
//   --check-fault    read the stack guard (MemManage fault: status 5)
//   --check-overflow recurse until the stack overflows into the guard (status 5)
//   --wcet P         (ibrrt_cm_wcet only) instead of the jobs: planner P (rrt-star, b-rrt-star,
//                    ib-rrt-star, birrt, empty for the timer's floor, or all) in the bounded
//                    mode with a recycled budget, every iteration timed into a histogram
//                    (src/wcet.hpp); --iterations N (default 10^6) and --job 2d|3d apply
//   --tuned          with --wcet: tuned_params() (informed, pruning, path bias, path opt) under the
//   caps
// Exit status: 0 every job solved (and the libccd check agreed), 1 a job found no path,
// 2 bad arguments or a job that could not start, 3 an IBRRT_ASSERT fired (board.cpp),
// 4 libccd disagreed with the analytic collision tests, 5 a fault (board.cpp), 99 an unexpected
// exception (startup.c).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "board.hpp"
#include "ibrrt/ibrrt.hpp"
#include "job.hpp"
#include "scenes.hpp"
#if IBRRT_CM_WCET
#include "wcet.hpp"
#endif

#ifndef IBRRT_CM_NODES
#define IBRRT_CM_NODES 4096
#endif
#ifndef IBRRT_CM_IMAGE
#define IBRRT_CM_IMAGE "ibrrt_cm"
#endif

namespace {

using namespace ibrrt;

constexpr std::int32_t kNodes = IBRRT_CM_NODES;
constexpr std::int64_t kMaxTimedIterations = 4096;  // per-iteration counts kept (16 bits each)
constexpr std::int32_t kMaxObstacles = 16;

// Everything the planners touch lives here, in .bss: no heap, no stack-sized arrays.
#if IBRRT_CM_JOB_2D
StaticWorld<2, kMaxObstacles> g_world_2d;
StaticPlanner<IbRrtStar, 2, kNodes> g_planner_2d;
#endif
#if IBRRT_CM_JOB_3D
StaticWorld<3, kMaxObstacles> g_world_3d;
StaticPlanner<IbRrtStar, 3, kNodes> g_planner_3d;
#endif
std::uint16_t g_iteration_ticks[kMaxTimedIterations];

// For --check-overflow: 256 bytes of stack per call, far more calls than the stack holds.
[[gnu::noinline]] int recurse(int depth) {
  volatile char pad[256];
  pad[0] = static_cast<char>(depth);
  return depth > (1 << 20) ? depth : recurse(depth + 1) + pad[0];
}

void console(const char* line) {
  cm::write(line);
  cm::write("\n");
}

bool parse_u64(const char* s, std::uint64_t& out) {
  if (s == nullptr || *s == '\0') return false;
  std::uint64_t v = 0;
  for (; *s != '\0'; ++s) {
    if (*s < '0' || *s > '9' || v > (~std::uint64_t{0} - 9) / 10) return false;
    v = v * 10 + static_cast<std::uint64_t>(*s - '0');
  }
  out = v;
  return true;
}

#if IBRRT_CM_WCET
#if !(IBRRT_CM_JOB_2D && IBRRT_CM_JOB_3D)
#error "the --wcet jobs need both worlds (JOBS 2d3d)"
#endif
// The --wcet jobs: the four planners in both dimensions, run one at a time, so they share one
// storage buffer sized for the largest layout they can ask for (the planner objects themselves
// hold no nodes).
constexpr std::size_t wcet_bytes(int dim, bool tuned) {
  cm::WcetSpec spec;
  spec.max_nodes = kNodes;
  spec.tuned = tuned;
  const Params p = cm::wcet_params(spec);
  return dim == 2 ? PlannerBase<2>::bytes_required(p) : PlannerBase<3>::bytes_required(p);
}
constexpr std::size_t kWcetStorage = std::max(std::max(wcet_bytes(2, false), wcet_bytes(2, true)),
                                              std::max(wcet_bytes(3, false), wcet_bytes(3, true)));
static_assert(kWcetStorage > 0, "the --wcet parameters are out of range");
alignas(kStorageAlignment) std::byte g_wcet_storage[kWcetStorage];
RrtStar<2> g_rrt_star_2d;
BRrtStar<2> g_b_rrt_star_2d;
IbRrtStar<2> g_ib_rrt_star_2d;
BiRrt<2> g_birrt_2d;
RrtStar<3> g_rrt_star_3d;
BRrtStar<3> g_b_rrt_star_3d;
IbRrtStar<3> g_ib_rrt_star_3d;
BiRrt<3> g_birrt_3d;
cm::TickHistogram g_histogram;

template <class PlannerT, int Dim, std::int32_t MaxObstacles>
int wcet_one(const char* which, const cm::SceneTable& scene, StaticWorld<Dim, MaxObstacles>& world,
             PlannerT& planner, const cm::WcetSpec& spec) {
  if (std::strcmp(which, "all") != 0 && std::strcmp(which, PlannerT::kName) != 0) return 0;
  return cm::run_wcet(scene, world, planner, g_wcet_storage, sizeof(g_wcet_storage), spec,
                      &cm::ticks, cm::kInstructionsPerTick, g_histogram, console);
}

// Every planner `which` names on the scenes `only` allows (nullptr: both). The worst status.
int run_wcet_jobs(const char* which, const char* only, const cm::WcetSpec& spec) {
  int status = 0;
  auto merge = [&status](int s) { status = s > status ? s : status; };
  if (std::strcmp(which, "empty") == 0 || std::strcmp(which, "all") == 0) {
    cm::run_empty_loop(spec.iterations, &cm::ticks, g_histogram, cm::kInstructionsPerTick, console);
  }
  if (only == nullptr || std::strcmp(only, "2d") == 0) {
    merge(wcet_one(which, cm::kClutteredA, g_world_2d, g_rrt_star_2d, spec));
    merge(wcet_one(which, cm::kClutteredA, g_world_2d, g_b_rrt_star_2d, spec));
    merge(wcet_one(which, cm::kClutteredA, g_world_2d, g_ib_rrt_star_2d, spec));
    merge(wcet_one(which, cm::kClutteredA, g_world_2d, g_birrt_2d, spec));
  }
  if (only == nullptr || std::strcmp(only, "3d") == 0) {
    merge(wcet_one(which, cm::kBarriers3d, g_world_3d, g_rrt_star_3d, spec));
    merge(wcet_one(which, cm::kBarriers3d, g_world_3d, g_b_rrt_star_3d, spec));
    merge(wcet_one(which, cm::kBarriers3d, g_world_3d, g_ib_rrt_star_3d, spec));
    merge(wcet_one(which, cm::kBarriers3d, g_world_3d, g_birrt_3d, spec));
  }
  return status;
}

bool wcet_planner_name(const char* s) {
  for (const char* name : {"rrt-star", "b-rrt-star", "ib-rrt-star", "birrt", "empty", "all"}) {
    if (s != nullptr && std::strcmp(s, name) == 0) return true;
  }
  return false;
}
#endif

cm::Timing timing() {
  cm::Timing t;
  t.ticks = &cm::ticks;
  t.per_iteration = g_iteration_ticks;
  t.capacity = kMaxTimedIterations;
  t.instructions_per_tick = cm::kInstructionsPerTick;
  return t;
}

#if IBRRT_CM_JOB_2D && IBRRT_CM_JOB_3D
// libccd as built for the target against lib's exact analytic tests: random segments through the
// obstacles of a world, each decided both ways (World::set_force_ccd routes every pair to
// libccd). They may differ only for a segment that passes within World::kContactMargin of an
// obstacle; none of these fixed sets does. Returns the number of disagreements.
template <int Dim, std::int32_t MaxObstacles>
int check_ccd(const char* name, StaticWorld<Dim, MaxObstacles>& world, const float* lo,
              const float* hi) {
  constexpr int kSegments = 500;
  std::uint32_t x = 0x1234'5678u;
  auto uniform = [&x](float l, float h) {
    x ^= x << 13;  // xorshift32
    x ^= x >> 17;
    x ^= x << 5;
    return l + (h - l) * static_cast<float>(x >> 8) * (1.0f / 16777216.0f);
  };
  int disagreements = 0;
  int collisions = 0;
  CollisionStats stats;
  std::uint64_t ccd_ticks = 0;
  for (int i = 0; i < kSegments; ++i) {
    Vec<Dim> a;
    Vec<Dim> b;
    for (int k = 0; k < Dim; ++k) a[k] = uniform(lo[k], hi[k]);
    for (int k = 0; k < Dim; ++k) b[k] = uniform(lo[k], hi[k]);
    world.set_force_ccd(false);
    const bool analytic = world.motion_free(a, b);
    world.set_force_ccd(true);
    const std::uint64_t t0 = cm::ticks();
    const bool ccd = world.motion_free(a, b, &stats);
    ccd_ticks += cm::ticks() - t0;
    disagreements += analytic != ccd ? 1 : 0;
    collisions += analytic ? 0 : 1;
  }
  world.set_force_ccd(false);
  cm::Line()
      .str("target ccd_check ")
      .str(name)
      .str(" segments ")
      .i64(kSegments)
      .str(" colliding ")
      .i64(collisions)
      .str(" disagreements ")
      .i64(disagreements)
      .str(" ccd_calls ")
      .u64(stats.ccd_calls)
      .str(" instructions_per_ccd_call ")
      .u64(stats.ccd_calls ? ccd_ticks * cm::kInstructionsPerTick / stats.ccd_calls : 0)
      .emit(console);
  return disagreements;
}

// Both worlds, in the parts of the scenes where the obstacles are. Exit status 4 on a
// disagreement.
int check_ccd() {
  const float lo2[] = {-20, -90};
  const float hi2[] = {40, -45};
  const float lo3[] = {-25, -45, -45};
  const float hi3[] = {25, 45, 45};
  const int d = check_ccd("cluttered-a", g_world_2d, lo2, hi2) +
                check_ccd("barriers-3d", g_world_3d, lo3, hi3);
  return d == 0 ? 0 : 4;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  cm::stack_paint();
  cm::stack_guard_enable();
  cm::clock_start();

  std::uint64_t seed = 1;
  std::uint64_t iterations = 0;  // 0: the per-job default
  const char* only = nullptr;
  [[maybe_unused]] const char* wcet = nullptr;
  [[maybe_unused]] bool tuned = false;
  // argv[0] is crt0's placeholder, argv[1] the command line's program name.
  for (int i = 2; i < argc; ++i) {
    const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
    bool ok = true;
    if (std::strcmp(argv[i], "--check-assert") == 0) {
      ibrrt_assert_failed(__FILE__, __LINE__, "--check-assert");
    } else if (std::strcmp(argv[i], "--check-fault") == 0) {
      (void)*static_cast<const volatile std::uint32_t*>(cm::stack_guard());
      cm::Line().str("--check-fault: no fault").emit(console);
      return 2;
    } else if (std::strcmp(argv[i], "--check-overflow") == 0) {
      cm::Line().str("--check-overflow: no fault at depth ").i64(recurse(0)).emit(console);
      return 2;
#if IBRRT_CM_WCET
    } else if (std::strcmp(argv[i], "--wcet") == 0) {
      ok = wcet_planner_name(value);
      wcet = value;
    } else if (std::strcmp(argv[i], "--tuned") == 0) {
      tuned = true;
      continue;  // no value
#endif
    } else if (std::strcmp(argv[i], "--seed") == 0) {
      ok = parse_u64(value, seed);
    } else if (std::strcmp(argv[i], "--iterations") == 0) {
      ok = parse_u64(value, iterations) && iterations > 0 && iterations <= (1u << 30);
    } else if (std::strcmp(argv[i], "--job") == 0) {
      ok = value != nullptr && (std::strcmp(value, "2d") == 0 || std::strcmp(value, "3d") == 0);
      only = value;
    } else {
      ok = false;
    }
    if (!ok) {
      cm::Line()
          .str(
              "usage: [--seed N] [--iterations N] [--job 2d|3d] [--check-assert] "
              "[--check-fault] [--check-overflow] [--wcet PLANNER [--tuned]]; bad argument '")
          .str(argv[i])
          .str("'")
          .emit(console);
      return 2;
    }
    ++i;
  }

  cm::Line()
      .str("target image " IBRRT_CM_IMAGE " board ")
      .str(cm::kBoardName)
      .str(" ")
      .str(cm::kCoreName)
      .str(" nodes ")
      .i64(kNodes)
      .emit(console);
#if IBRRT_CM_WCET
  if (wcet != nullptr) {
    cm::WcetSpec w;
    w.seed = seed;
    w.max_nodes = kNodes;
    w.tuned = tuned;
    if (iterations) w.iterations = static_cast<std::int64_t>(iterations);
    const int s = run_wcet_jobs(wcet, only, w);
    cm::Line().str("target exit ").i64(s).emit(console);
    return s;
  }
#endif
  cm::JobSpec spec;
  spec.seed = seed;
  spec.max_nodes = kNodes;
  int status = 0;
  auto merge = [&status](int s) { status = s > status ? s : status; };
  [[maybe_unused]] auto wants = [only](const char* job) {
    return only == nullptr || std::strcmp(only, job) == 0;
  };
#if IBRRT_CM_JOB_2D
  if (wants("2d")) {
    spec.iterations = iterations ? static_cast<std::int64_t>(iterations) : cm::kDefaultIterations2d;
    merge(cm::plan_scene(cm::kClutteredA, g_world_2d, g_planner_2d, spec, timing(), console));
  }
#endif
#if IBRRT_CM_JOB_3D
  if (wants("3d")) {
    spec.iterations = iterations ? static_cast<std::int64_t>(iterations) : cm::kDefaultIterations3d;
    merge(cm::plan_scene(cm::kBarriers3d, g_world_3d, g_planner_3d, spec, timing(), console));
  }
#endif
#if IBRRT_CM_JOB_2D && IBRRT_CM_JOB_3D
  if (only == nullptr) merge(check_ccd());  // needs both worlds built
#endif
  cm::Line()
      .str("target stack_used ")
      .u64(cm::stack_used())
      .str(" of ")
      .u64(cm::stack_size())
      .emit(console);
  cm::Line().str("target exit ").i64(status).emit(console);
  return status;
}
