// A minimal firmware on the ibrrt Cortex-M port: build a world, plan with IB-RRT* from static
// storage, check every status, print the path over the board's console (semihosting), and hand
// the result to QEMU as the exit status (0 solved, 1 not solved, 2 an unexpected status).
#include <cinttypes>
#include <cstdint>
#include <cstdio>

#include "board.hpp"
#include "ibrrt/ibrrt.hpp"

namespace {

constexpr std::int32_t kNodes = 2048;
constexpr std::int32_t kPathCapacity = 128;
constexpr std::int64_t kIterations = 1500;

// Everything lives in .bss: no heap, nothing large on the stack.
ibrrt::StaticWorld<2, 8> g_world;
ibrrt::StaticPlanner<ibrrt::IbRrtStar, 2, kNodes> g_planner;
ibrrt::Vec<2> g_path[kPathCapacity];

// Prints "what: status" and says whether the status is the expected one.
bool expect(const char* what, ibrrt::Status got, ibrrt::Status want) {
  std::printf("%s: %s\n", what, ibrrt::to_string(got));
  return got == want;
}

// A float as a signed integer of thousandths (the image uses picolibc's integer-only printf).
long milli(float v) { return static_cast<long>(v * 1000.0f + (v < 0 ? -0.5f : 0.5f)); }

}  // namespace

int main() {
  using ibrrt::Status;
  ibrrt::cm::stack_paint();         // for stack_used()
  ibrrt::cm::stack_guard_enable();  // an overflow faults (status 5) instead of corrupting .data
  ibrrt::cm::clock_start();         // SysTick: ticks()
  std::printf("plan-2d on %s (%s)\n", ibrrt::cm::kBoardName, ibrrt::cm::kCoreName);

  // A 100 x 100 room with a wall that has a gap, a round pillar and a slanted bar.
  bool ok = expect("world init", g_world.init({{0, 0}, {100, 100}}, ibrrt::Robot<2>::point()),
                   Status::ok);
  ok = ok && expect("wall, lower part", g_world.add_box({50, 25}, {4, 50}), Status::ok);
  ok = ok && expect("wall, upper part", g_world.add_box({50, 85}, {4, 30}), Status::ok);
  ok = ok && expect("pillar", g_world.add_sphere({75, 40}, 8), Status::ok);
  ok = ok && expect("bar", g_world.add_capsule({15, 60}, {30, 80}, 2), Status::ok);
  ok = ok && expect("world finalize", g_world.finalize(), Status::ok);
  if (!ok) return 2;

  ibrrt::Params params;
  params.max_nodes = kNodes;
  // A goal inside the pillar is refused with a status, and the planner stays usable.
  if (!expect("init, goal in the pillar", g_planner.init(params, g_world, {10, 10}, {75, 40}),
              Status::invalid_goal)) {
    return 2;
  }
  if (!expect("init", g_planner.init(params, g_world, {10, 10}, {90, 20}), Status::ok)) return 2;

  const std::uint64_t t0 = ibrrt::cm::ticks();
  const Status solved = ibrrt::solve(g_planner, kIterations);
  const std::uint64_t instructions = (ibrrt::cm::ticks() - t0) * ibrrt::cm::kInstructionsPerTick;
  std::printf("solve %" PRId64 " iterations: %s, %" PRId32 " nodes, %" PRIu64
              " instructions (qemu -icount shift=0)\n",
              static_cast<std::int64_t>(g_planner.iterations()), ibrrt::to_string(solved),
              g_planner.node_count(), instructions);
  if (solved != Status::solved) return solved == Status::no_solution_yet ? 1 : 2;

  std::int32_t count = 0;
  if (!expect("best_path", g_planner.best_path(g_path, kPathCapacity, &count), Status::ok)) {
    return 2;
  }
  std::printf("cost %ld/1000, %" PRId32 " points\n", milli(g_planner.best_cost()), count);
  for (std::int32_t i = 0; i < count; ++i) {
    std::printf("point %" PRId32 " %ld %ld\n", i, milli(g_path[i][0]), milli(g_path[i][1]));
  }
  // Every segment of the answer is free: the world says so too.
  for (std::int32_t i = 0; i + 1 < count; ++i) {
    if (!g_world.motion_free(g_path[i], g_path[i + 1])) {
      std::printf("segment %" PRId32 " collides\n", i);
      return 2;
    }
  }
  std::printf("path checked: %" PRId32 " free segments; stack used %u of %u B\n", count - 1,
              static_cast<unsigned>(ibrrt::cm::stack_used()),
              static_cast<unsigned>(ibrrt::cm::stack_size()));
  return 0;
}
