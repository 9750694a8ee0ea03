// The conformance suite: every planner, in 2D and 3D, over many seeds, must keep the same
// promises (OMPL's planner tests are the model).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "ibrrt/ibrrt.hpp"
#include "support/scenes.hpp"

using namespace ibrrt;
using namespace ibrrt::test;

namespace {

template <int Dim>
double path_length(const std::vector<Vec<Dim>>& path) {
  double len = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    len += (path[i].template cast<double>() - path[i - 1].template cast<double>()).norm();
  }
  return len;
}

struct RunResult {
  bool solved = false;
  double cost = 0;
  std::int64_t iterations = 0;
};

// Runs `iterations` steps, checking after each: the best cost never rises, the budget holds,
// and (every `validate_every` steps) the tree invariants with every edge collision-checked.
// At the end the path is checked independently.
template <template <int> class P, int Dim>
RunResult run_conformance(const World<Dim>& world, const Vec<Dim>& start, const Vec<Dim>& goal,
                          std::uint64_t seed, std::int64_t iterations, std::int32_t max_nodes,
                          double lower_bound, int validate_every) {
  Params params;
  params.seed = seed;
  params.max_nodes = max_nodes;
  Storage storage;
  P<Dim> planner;
  const std::size_t bytes = P<Dim>::bytes_required(params);
  REQUIRE(planner.init(params, world, start, goal, storage.aligned(bytes), bytes) == Status::ok);
  Scalar previous = planner.best_cost();
  for (std::int64_t i = 0; i < iterations; ++i) {
    const Status s = planner.step();
    if (s == Status::node_budget_reached) break;
    REQUIRE(s == Status::ok);
    REQUIRE(planner.node_count() <= max_nodes);
    const Scalar now = planner.best_cost();
    REQUIRE(now <= previous);  // the best cost never rises
    previous = now;
    if (validate_every > 0 && (i % validate_every == 0 || i + 1 == iterations)) {
      const InvariantReport rep = planner.check_invariants(true);
      INFO("invariant: " << rep.what << " at node " << rep.node << ", iteration " << i);
      REQUIRE(rep.status == Status::ok);
    }
  }
  RunResult result;
  result.iterations = planner.iterations();
  if (!planner.has_solution()) {
    std::int32_t n = -1;
    Vec<Dim> dummy;
    CHECK(planner.best_path(&dummy, 1, &n) == Status::no_solution_yet);
    CHECK(n == 0);
    return result;
  }
  std::vector<Vec<Dim>> path(static_cast<std::size_t>(planner.best_path_size()));
  std::int32_t n = 0;
  REQUIRE(planner.best_path(path.data(), static_cast<std::int32_t>(path.size()), &n) == Status::ok);
  REQUIRE(n == static_cast<std::int32_t>(path.size()));
  REQUIRE(n >= 2);
  CHECK(path.front() == start);  // exactly the start and the goal
  CHECK(path.back() == goal);
  for (std::size_t i = 1; i < path.size(); ++i) {
    REQUIRE(segment_free_independent<Dim>(world, path[i - 1], path[i]));
  }
  const double len = path_length<Dim>(path);
  CHECK(std::abs(len - double(planner.best_cost())) <= 1e-4 * len);  // its cost is its length
  CHECK(len >= lower_bound - 1e-3);  // never below the exact optimum
  CHECK(planner.first_solution_iteration() >= 1);
  CHECK(planner.first_solution_cost() >= planner.best_cost());
  result.solved = true;
  result.cost = len;
  return result;
}

template <template <int> class P>
void conformance_2d(int seeds, std::int64_t iterations, int min_solved) {
  Query2 q;
  const auto& world = cluttered_a(q);
  int solved = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    CAPTURE(seed);
    const RunResult r = run_conformance<P, 2>(world, q.start, q.goal, std::uint64_t(seed),
                                              iterations, 30000, kClutteredAOptimum, 1999);
    solved += r.solved ? 1 : 0;
  }
  CHECK(solved >= min_solved);  // a sanity floor; docs/results.md has the measured rates
}

template <template <int> class P>
void conformance_3d(int seeds, std::int64_t iterations) {
  Query3 q;
  const auto& world = walls_3d(q);
  const double straight = double((q.goal - q.start).norm());
  int solved = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    CAPTURE(seed);
    const RunResult r = run_conformance<P, 3>(world, q.start, q.goal, std::uint64_t(seed),
                                              iterations, 30000, straight, 1999);
    solved += r.solved ? 1 : 0;
  }
  CHECK(solved >= seeds * 3 / 4);
}

template <template <int> class P>
void infeasible(std::uint64_t seed) {
  Query2 q;
  const auto& world = enclosed_goal(q);
  const RunResult r = run_conformance<P, 2>(world, q.start, q.goal, seed, 3000, 4000, 0, 499);
  CHECK_FALSE(r.solved);
}

template <template <int> class P>
void small_budget() {
  // The budget is a promise: the planner stops inserting exactly at max_nodes.
  Query2 q;
  const auto& world = cluttered_a(q);
  Params params;
  params.max_nodes = 50;
  Storage storage;
  P<2> planner;
  const std::size_t bytes = P<2>::bytes_required(params);
  REQUIRE(planner.init(params, world, q.start, q.goal, storage.aligned(bytes), bytes) ==
          Status::ok);
  const Status s = solve(planner, 100000);
  CHECK((s == Status::node_budget_reached || s == Status::solved));
  CHECK(planner.node_count() == 50);
  CHECK(planner.step() == Status::node_budget_reached);
  CHECK(planner.check_invariants(true).status == Status::ok);
}

}  // namespace

TEST_CASE("conformance: RRT* 2D") { conformance_2d<RrtStar>(8, 20000, 7); }
TEST_CASE("conformance: B-RRT* 2D") { conformance_2d<BRrtStar>(8, 20000, 7); }
TEST_CASE("conformance: IB-RRT* 2D") { conformance_2d<IbRrtStar>(8, 20000, 8); }
// RRT-Connect's greedy goal tree barely grows out of (A)'s zig-zag corridor: about half the
// seeds connect within 20k iterations.
TEST_CASE("conformance: BiRRT 2D") { conformance_2d<BiRrt>(8, 20000, 3); }
TEST_CASE("conformance: RRT* 3D") { conformance_3d<RrtStar>(6, 20000); }
TEST_CASE("conformance: B-RRT* 3D") { conformance_3d<BRrtStar>(6, 20000); }
TEST_CASE("conformance: IB-RRT* 3D") { conformance_3d<IbRrtStar>(6, 20000); }
TEST_CASE("conformance: BiRRT 3D") { conformance_3d<BiRrt>(6, 20000); }

// Validate mode: every invariant, every edge collision-checked, after every single iteration.
template <template <int> class P>
void validate_every_iteration() {
  Query2 q2;
  const auto& w2 = cluttered_a(q2);
  Query3 q3;
  const auto& w3 = walls_3d(q3);
  for (std::uint64_t seed : {3u, 4u}) {
    (void)run_conformance<P, 2>(w2, q2.start, q2.goal, seed, 3000, 4000, kClutteredAOptimum, 1);
    (void)run_conformance<P, 3>(w3, q3.start, q3.goal, seed, 2000, 4000, 0, 1);
  }
}
TEST_CASE("invariants after every iteration: RRT*") { validate_every_iteration<RrtStar>(); }
TEST_CASE("invariants after every iteration: B-RRT*") { validate_every_iteration<BRrtStar>(); }
TEST_CASE("invariants after every iteration: IB-RRT*") { validate_every_iteration<IbRrtStar>(); }
TEST_CASE("invariants after every iteration: BiRRT") { validate_every_iteration<BiRrt>(); }
TEST_CASE("an infeasible scene reports no path") {
  for (std::uint64_t seed : {1u, 2u}) {
    infeasible<RrtStar>(seed);
    infeasible<BRrtStar>(seed);
    infeasible<IbRrtStar>(seed);
    infeasible<BiRrt>(seed);
  }
}
TEST_CASE("the node budget is never exceeded") {
  small_budget<RrtStar>();
  small_budget<BRrtStar>();
  small_budget<IbRrtStar>();
  small_budget<BiRrt>();
}

template <template <int> class P>
void small_budget_recycling() {
  // With BudgetPolicy::recycle a full budget does not end the run: each iteration first frees a
  // leaf, and the count never passes the budget (tests/test_prune.cpp checks much more).
  Query2 q;
  const auto& world = cluttered_a(q);
  Params params;
  params.max_nodes = 50;
  params.budget_policy = BudgetPolicy::recycle;
  Storage storage;
  P<2> planner;
  const std::size_t bytes = P<2>::bytes_required(params);
  REQUIRE(planner.init(params, world, q.start, q.goal, storage.aligned(bytes), bytes) ==
          Status::ok);
  for (int i = 0; i < 3000; ++i) {
    REQUIRE(planner.step() == Status::ok);
    REQUIRE(planner.node_count() <= 50);
  }
  CHECK(planner.iterations() == 3000);
  CHECK(planner.budget_reached());
  CHECK(planner.check_invariants(true).status == Status::ok);
}

TEST_CASE("recycling keeps a full budget running, within the budget") {
  small_budget_recycling<RrtStar>();
  small_budget_recycling<BRrtStar>();
  small_budget_recycling<IbRrtStar>();
  small_budget_recycling<BiRrt>();
}

TEST_CASE("longer runs on 2D-Cluttered (A) approach the optimum from above") {
  // The optimal planners keep improving: within 8% after 40k iterations on these seeds (about
  // 5% is typical; see docs/results.md for the convergence curves).
  Query2 q;
  const auto& world = cluttered_a(q);
  for (std::uint64_t seed : {11u, 12u}) {
    const RunResult ib = run_conformance<IbRrtStar, 2>(world, q.start, q.goal, seed, 40000, 50000,
                                                       kClutteredAOptimum, 0);
    REQUIRE(ib.solved);
    CHECK(ib.cost <= 1.08 * kClutteredAOptimum);
    const RunResult rrt = run_conformance<RrtStar, 2>(world, q.start, q.goal, seed, 40000, 50000,
                                                      kClutteredAOptimum, 0);
    REQUIRE(rrt.solved);
    CHECK(rrt.cost <= 1.08 * kClutteredAOptimum);
  }
}
