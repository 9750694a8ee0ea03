// Bad input to the planners gets a status and leaves nothing corrupted.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "ibrrt/ibrrt.hpp"
#include "support/scenes.hpp"

using namespace ibrrt;
using namespace ibrrt::test;

namespace {
alignas(16) std::byte g_storage[8 << 20];
}

TEST_CASE("validate() accepts the defaults and rejects each field out of range") {
  CHECK(validate(Params{}) == Status::ok);
  const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
  auto bad = [](auto mutate) {
    Params p;
    mutate(p);
    return validate(p);
  };
  CHECK(bad([](Params& p) { p.max_nodes = 1; }) == Status::invalid_argument);
  CHECK(bad([](Params& p) { p.max_nodes = -5; }) == Status::invalid_argument);
  CHECK(bad([](Params& p) { p.max_nodes = kMaxNodesLimit + 1; }) == Status::invalid_argument);
  CHECK(bad([](Params& p) { p.gamma = -1; }) == Status::invalid_argument);
  CHECK(bad([nan](Params& p) { p.gamma = nan; }) == Status::invalid_argument);
  CHECK(bad([](Params& p) { p.gamma = kInfinity; }) == Status::invalid_argument);
  CHECK(bad([](Params& p) { p.max_neighbours = 0; }) == Status::invalid_argument);
  CHECK(bad([](Params& p) { p.max_neighbours = kMaxNeighboursLimit + 1; }) ==
        Status::invalid_argument);
  CHECK(bad([](Params& p) { p.max_edge_length = 0; }) == Status::invalid_argument);
  CHECK(bad([nan](Params& p) { p.max_edge_length = nan; }) == Status::invalid_argument);
  CHECK(bad([](Params& p) { p.extend_step = -1; }) == Status::invalid_argument);
  CHECK(bad([](Params& p) { p.sample_attempts = 0; }) == Status::invalid_argument);
  CHECK(bad([](Params& p) { p.prune_budget = 0; }) == Status::invalid_argument);
  CHECK(bad([](Params& p) { p.prune_budget = kMaxPruneBudget + 1; }) == Status::invalid_argument);
  CHECK(bad([](Params& p) { p.recycle_candidates = 0; }) == Status::invalid_argument);
  CHECK(bad([](Params& p) { p.recycle_candidates = kMaxRecycleCandidates + 1; }) ==
        Status::invalid_argument);
  CHECK(bad([](Params& p) { p.budget_policy = static_cast<BudgetPolicy>(7); }) ==
        Status::invalid_argument);
  CHECK(bad([](Params& p) { p.sampling = static_cast<Sampling>(7); }) == Status::invalid_argument);
  // The defaults are the paper's: no pruning, a full budget stops the run; bounded_params()
  // leaves both alone.
  CHECK_FALSE(Params{}.prune);
  CHECK(Params{}.budget_policy == BudgetPolicy::stop);
  CHECK_FALSE(bounded_params(Params{}).prune);
  CHECK(bounded_params(Params{}).budget_policy == BudgetPolicy::stop);
  CHECK(bad([](Params& p) {
          p.prune = true;
          p.budget_policy = BudgetPolicy::recycle;
        }) == Status::ok);
  CHECK(PlannerBase<2>::bytes_required([] {
          Params p;
          p.max_nodes = 0;
          return p;
        }()) == 0);
}

// docs/design.md's sizing formula, written again from its table (not from detail/layout.hpp):
// every array rounded up to 16 bytes; positions N·Dim·S, costs N·S, parents, first_child,
// next_sibling and hash_next 4N each, the tree tag N, cell heads 4·max(64, N/4), and three near
// lists of K 12-byte entries.
std::size_t documented_bytes(int dim, std::int64_t n, std::int64_t k) {
  auto r16 = [](std::int64_t b) { return static_cast<std::size_t>((b + 15) / 16 * 16); };
  const std::int64_t s = 4;  // sizeof(Scalar): float
  return r16(n * dim * s) + r16(n * s) + 4 * r16(4 * n) + r16(n) +
         r16(4 * std::max<std::int64_t>(64, n / 4)) + r16(3 * k * 12);
}

// The same size from every planner's own bytes_required().
template <int Dim>
void check_every_planner(const Params& p, std::size_t want) {
  CHECK(RrtStar<Dim>::bytes_required(p) == want);
  CHECK(BRrtStar<Dim>::bytes_required(p) == want);
  CHECK(IbRrtStar<Dim>::bytes_required(p) == want);
  CHECK(BiRrt<Dim>::bytes_required(p) == want);
  CHECK(PlannerBase<Dim>::bytes_required(p) == want);
}

TEST_CASE("bytes per node: exactly 30 in 2D and 34 in 3D, plus 4,608 B, all storage included") {
  static_assert(sizeof(Scalar) == 4, "the documented figures are for float");
  // The headline (README, docs/design.md): with N a multiple of 16 (every array then a whole
  // number of 16-byte blocks) and N >= 256 (the cell heads then N/4), storage is exactly
  // 30 N + 36 K bytes in 2D and 34 N + 36 K in 3D; with the default K = 128, 36 K = 4,608.
  REQUIRE(Params{}.max_neighbours == 128);
  for (const std::int32_t n : {256, 1024, 4096, 65536, 100000, 1 << 20, kMaxNodesLimit}) {
    CAPTURE(n);
    Params p;
    p.max_nodes = n;
    const auto nn = static_cast<std::size_t>(n);
    check_every_planner<2>(p, 30 * nn + 4608);
    check_every_planner<3>(p, 34 * nn + 4608);
  }
  // Any N and K: the formula with its roundings, and the same for every planner.
  for (const std::int32_t n : {2, 3, 17, 100, 255, 257, 1001, 4099, 100003}) {
    for (const std::int32_t k : {1, 7, 32, 128, kMaxNeighboursLimit}) {
      CAPTURE(n);
      CAPTURE(k);
      Params p;
      p.max_nodes = n;
      p.max_neighbours = k;
      check_every_planner<2>(p, documented_bytes(2, n, k));
      check_every_planner<3>(p, documented_bytes(3, n, k));
    }
  }
  Params p;
  p.max_nodes = 100000;
  MESSAGE("bytes per node at N = 100,000: 2D "
          << double(PlannerBase<2>::bytes_required(p)) / p.max_nodes << ", 3D "
          << double(PlannerBase<3>::bytes_required(p)) / p.max_nodes);
  // Pruning and recycling need no storage of their own (the free list reuses the grid link);
  // nor does the bounded mode beyond its smaller K.
  Params removal = p;
  removal.prune = true;
  removal.budget_policy = BudgetPolicy::recycle;
  CHECK(PlannerBase<2>::bytes_required(removal) == PlannerBase<2>::bytes_required(p));
  CHECK(PlannerBase<3>::bytes_required(removal) == PlannerBase<3>::bytes_required(p));
  const Params bounded = bounded_params(p);
  CHECK(PlannerBase<2>::bytes_required(bounded) ==
        documented_bytes(2, bounded.max_nodes, bounded.max_neighbours));
  // The static wrapper owns exactly that much.
  CHECK(StaticPlanner<IbRrtStar, 2, 4096>::kStorageBytes == 30 * 4096 + 4608);
  CHECK(StaticPlanner<IbRrtStar, 3, 4096>::kStorageBytes == 34 * 4096 + 4608);
  CHECK(StaticPlanner<IbRrtStar, 2, 4096>::kStorageBytes == PlannerBase<2>::bytes_required([] {
          Params q;
          q.max_nodes = 4096;
          return q;
        }()));
}

template <template <int> class P>
void bad_init_cases() {
  Query2 q;
  const auto& w = cluttered_a(q);
  Params params;
  params.max_nodes = 1000;
  const std::size_t need = P<2>::bytes_required(params);
  P<2> planner;
  CHECK(planner.step() == Status::not_initialized);  // step() before init
  CHECK(planner.init(params, w, q.start, q.goal, g_storage, need - 1) == Status::storage_too_small);
  CHECK(planner.init(params, w, q.start, q.goal, nullptr, need) == Status::storage_too_small);
  CHECK(planner.init(params, w, q.start, q.goal, g_storage + 4, need) ==
        Status::storage_misaligned);
  CHECK(planner.init(params, w, v<2>(-200, 0), q.goal, g_storage, need) == Status::invalid_start);
  CHECK(planner.init(params, w, v<2>(0, -65), q.goal, g_storage, need) == Status::invalid_start);
  CHECK(planner.init(params, w, v<2>(0, -70), q.goal, g_storage, need) == Status::invalid_start);
  CHECK(planner.init(params, w, q.start, v<2>(20, -65), g_storage, need) == Status::invalid_goal);
  CHECK(planner.init(params, w, q.start, v<2>(std::nanf(""), 0), g_storage, need) ==
        Status::invalid_goal);
  Params broken = params;
  broken.max_neighbours = 0;
  CHECK(planner.init(broken, w, q.start, q.goal, g_storage, need) == Status::invalid_argument);
  // After a failed init the planner is unusable, not half-initialised.
  CHECK(planner.step() == Status::not_initialized);
  CHECK(solve(planner, 10) == Status::not_initialized);
  std::int32_t n = 5;
  Vec<2> out[4];
  CHECK(planner.best_path(out, 4, &n) == Status::not_initialized);
  CHECK(n == 0);
  // A world that is not finalised is refused.
  StaticWorld<2, 4> open_world;
  REQUIRE(open_world.init(Aabb<2>{v<2>(0, 0), v<2>(10, 10)}, Robot<2>::point()) == Status::ok);
  CHECK(planner.init(params, open_world, v<2>(1, 1), v<2>(9, 9), g_storage, need) ==
        Status::world_not_finalized);
  // A good init after all that works.
  REQUIRE(planner.init(params, w, q.start, q.goal, g_storage, need) == Status::ok);
  CHECK(planner.best_path(out, 4, &n) == Status::no_solution_yet);
  CHECK(n == 0);

  // A too-small path buffer is reported. On a scene every planner solves within a few hundred
  // iterations (2D-Cluttered (A) took BiRRT over 25,000 with seed 1, and with max_nodes = 1000
  // the paper's planners stop at the budget first, so the check used to be skipped): one wall
  // between start and goal, so a path has at least three points.
  static StaticWorld<2, 1> wall;
  REQUIRE(wall.init(Aabb<2>{v<2>(0, 0), v<2>(100, 100)}, Robot<2>::point()) == Status::ok);
  REQUIRE(wall.add_box(v<2>(50, 50), v<2>(10, 60)) == Status::ok);
  REQUIRE(wall.finalize() == Status::ok);
  Params roomy = params;
  roomy.max_nodes = 20000;
  const std::size_t roomy_need = P<2>::bytes_required(roomy);
  REQUIRE(roomy_need <= sizeof(g_storage));
  REQUIRE(planner.init(roomy, wall, v<2>(10, 50), v<2>(90, 50), g_storage, roomy_need) ==
          Status::ok);
  (void)solve_until(planner,
                    [](const P<2>& p) { return p.has_solution() || p.iterations() >= 20000; });
  REQUIRE(planner.has_solution());
  const std::int32_t size = planner.best_path_size();
  REQUIRE(size >= 3);
  std::vector<Vec<2>> path(static_cast<std::size_t>(size));
  n = 5;
  CHECK(planner.best_path(path.data(), 1, &n) == Status::buffer_too_small);
  CHECK(planner.best_path(path.data(), size - 1, &n) == Status::buffer_too_small);
  CHECK(planner.best_path(path.data(), size, &n) == Status::ok);
  CHECK(n == size);
  CHECK(path.front() == v<2>(10, 50));
  CHECK(path.back() == v<2>(90, 50));
}

TEST_CASE("bad init input: RRT*") { bad_init_cases<RrtStar>(); }
TEST_CASE("bad init input: B-RRT*") { bad_init_cases<BRrtStar>(); }
TEST_CASE("bad init input: IB-RRT*") { bad_init_cases<IbRrtStar>(); }
TEST_CASE("bad init input: BiRRT") { bad_init_cases<BiRrt>(); }

TEST_CASE("StaticPlanner refuses params larger than its capacity") {
  Query2 q;
  const auto& w = cluttered_a(q);
  static StaticPlanner<IbRrtStar, 2, 256> planner;
  Params p;
  p.max_nodes = 256;
  CHECK(planner.init(p, w, q.start, q.goal) == Status::ok);
  p.max_nodes = 257;
  CHECK(planner.init(p, w, q.start, q.goal) == Status::storage_too_small);
  p.max_nodes = 256;
  p.max_neighbours = StaticPlanner<IbRrtStar, 2, 256>::capacity_params().max_neighbours + 1;
  CHECK(planner.init(p, w, q.start, q.goal) == Status::storage_too_small);
}
