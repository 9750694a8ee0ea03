// Bad input to the planners gets a status and leaves nothing corrupted.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "ibrrt/ibrrt.hpp"
#include "scenes.hpp"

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

TEST_CASE("bytes per node: at most 32 in 2D and 40 in 3D, all storage included") {
  Params p;
  p.max_nodes = 100000;
  const double per_node_2d = double(PlannerBase<2>::bytes_required(p)) / p.max_nodes;
  const double per_node_3d = double(PlannerBase<3>::bytes_required(p)) / p.max_nodes;
  MESSAGE("bytes per node: 2D " << per_node_2d << ", 3D " << per_node_3d);
  CHECK(per_node_2d <= 32);
  CHECK(per_node_3d <= 40);
  // Pruning and recycling need no storage of their own (the free list reuses the grid link).
  Params removal = p;
  removal.prune = true;
  removal.budget_policy = BudgetPolicy::recycle;
  CHECK(PlannerBase<2>::bytes_required(removal) == PlannerBase<2>::bytes_required(p));
  CHECK(PlannerBase<3>::bytes_required(removal) == PlannerBase<3>::bytes_required(p));
  // The static wrapper owns exactly that much.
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
  // A good init after all that works, and a too-small path buffer is reported.
  REQUIRE(planner.init(params, w, q.start, q.goal, g_storage, need) == Status::ok);
  CHECK(planner.best_path(out, 4, &n) == Status::no_solution_yet);
  (void)solve_until(planner,
                    [](const P<2>& p) { return p.has_solution() || p.iterations() > 5000; });
  if (planner.has_solution()) {
    CHECK(planner.best_path(out, 1, &n) == Status::buffer_too_small);
  }
}

TEST_CASE("bad init input: RRT*") { bad_init_cases<RrtStar>(); }
TEST_CASE("bad init input: B-RRT*") { bad_init_cases<BRrtStar>(); }
TEST_CASE("bad init input: IB-RRT*") { bad_init_cases<IbRrtStar>(); }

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
