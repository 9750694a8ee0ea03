// The per-iteration work bound of the bounded mode (docs/design.md), held counter by counter
// against every iteration of every planner on cluttered scenes. Counts, not time.
#include <doctest/doctest.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ibrrt/ibrrt.hpp"
#include "support/counters.hpp"
#include "support/scenes.hpp"

using namespace ibrrt;
using namespace ibrrt::test;

namespace {

// removal: pruning, recycling, path bias and path optimisation on, at a budget the run fills,
// so that all do work.
template <template <int> class P, int Dim>
void hold_bound(const World<Dim>& world, const Vec<Dim>& start, const Vec<Dim>& goal,
                std::uint64_t seed, std::int64_t iterations, bool removal = false) {
  Params params = bounded_params(Params{});
  params.seed = seed;
  params.max_nodes = 60000;
  if (removal) {
    params.max_nodes = 3000;
    params.sampling = Sampling::informed;
    params.prune = true;
    params.budget_policy = BudgetPolicy::recycle;
    params.path_bias = Scalar(0.5);  // tuned_params() over the bounded caps
    params.path_bias_radius = Scalar(0.5);
    params.path_opt = true;
  }
  const IterationCounters bound = work_bound<Dim>(P<Dim>::kKind, params, world);
  std::vector<std::byte> buf(P<Dim>::bytes_required(params) + kStorageAlignment);
  auto addr = reinterpret_cast<std::uintptr_t>(buf.data());
  void* storage = reinterpret_cast<void*>((addr + 15) / 16 * 16);
  P<Dim> planner;
  REQUIRE(planner.init(params, world, start, goal, storage, P<Dim>::bytes_required(params)) ==
          Status::ok);
  IterationCounters worst{};
  for (std::int64_t i = 0; i < iterations; ++i) {
    const Status s = planner.step();
    if (s == Status::node_budget_reached) break;
    REQUIRE(s == Status::ok);
    const IterationCounters& c = planner.last_iteration();
    for_each_counter([&](const char* name, auto field) {
      INFO(name << " at iteration " << i);
      REQUIRE(c.*field <= bound.*field);
      worst.*field = c.*field > worst.*field ? c.*field : worst.*field;
    });
  }
  MESSAGE(std::string(P<Dim>::kName)
          << " " << Dim << "D worst: cells " << worst.hash_cells << "/" << bound.hash_cells
          << ", visits " << worst.hash_nodes << "/" << bound.hash_nodes << ", motions "
          << worst.motion_checks << "/" << bound.motion_checks << ", propagation "
          << worst.propagation_steps << "/" << bound.propagation_steps << ", removal steps "
          << worst.removal_steps << "/" << bound.removal_steps << ", removed " << worst.removed
          << "/" << bound.removed << ", unlink steps " << worst.unlink_steps << "/"
          << bound.unlink_steps);
  if (removal) {
    CHECK(worst.removed > 0);  // the removal counters were exercised
    CHECK(worst.path_bias_steps > 0);
    CHECK(worst.path_opt_checks == bound.path_opt_checks);  // the optimiser used its whole cap
    CHECK(worst.path_opt_walk > 0);
    CHECK(planner.node_count() <= params.max_nodes);
  } else {
    CHECK(worst.removed == 0);
    CHECK(bound.removed == 0);
    CHECK(worst.path_opt_checks == 0);
    CHECK(bound.path_opt_walk == 0);
  }
  // The bounded mode still plans: every planner here finds a path, and the caps do bind.
  CHECK(planner.has_solution());
  CHECK(planner.check_invariants(true).status == Status::ok);
}

template <template <int> class P>
void both_dims(std::int64_t iterations) {
  Query2 q2;
  const auto& w2 = cluttered_a(q2);
  hold_bound<P, 2>(w2, q2.start, q2.goal, 7, iterations);
  Query3 q3;
  const auto& w3 = walls_3d(q3);
  hold_bound<P, 3>(w3, q3.start, q3.goal, 8, iterations);
  // With pruning and recycling (a full budget for most of the run).
  hold_bound<P, 2>(w2, q2.start, q2.goal, 7, iterations / 2, true);
  hold_bound<P, 3>(w3, q3.start, q3.goal, 8, iterations / 2, true);
}

}  // namespace

// Params::max_motion_checks: a parent pass that runs out of checks goes on in the next step.
// Which samples become vertices depends on positions alone (a sample joins when some near entry
// reaches it), so with the full passes resumed the capped run inserts the same vertices, in the
// same order, as the uncapped one, however the rewire cap changes their parents and costs.
template <template <int> class P, int Dim>
void resumed_passes(const World<Dim>& world, const Vec<Dim>& start, const Vec<Dim>& goal) {
  constexpr std::int32_t kNodes = 1500;
  Params uncapped = bounded_params(Params{});
  uncapped.max_motion_checks = 0;
  uncapped.max_nodes = kNodes;
  Params capped = uncapped;
  capped.max_motion_checks = 1;
  const std::size_t bytes = P<Dim>::bytes_required(uncapped);
  REQUIRE(P<Dim>::bytes_required(capped) == bytes);
  Storage a, b;
  P<Dim> pa, pb;
  REQUIRE(pa.init(uncapped, world, start, goal, a.aligned(bytes), bytes) == Status::ok);
  REQUIRE(pb.init(capped, world, start, goal, b.aligned(bytes), bytes) == Status::ok);
  const std::uint32_t bound = work_bound<Dim>(P<Dim>::kKind, capped, world).motion_checks;
  CHECK(bound == (P<Dim>::kKind == PlannerKind::rrt_star ? 2u : 1u));
  std::int64_t resumed = 0;
  for (std::int64_t i = 0; i < 200000 && pb.node_count() < kNodes; ++i) {
    const Status s = pb.step();
    if (s == Status::node_budget_reached) break;
    REQUIRE(s == Status::ok);
    const IterationCounters& c = pb.last_iteration();
    REQUIRE(c.motion_checks <= bound);
    if (c.samples == 0 && c.motion_checks > 0) ++resumed;  // a pass that went on
  }
  for (std::int64_t i = 0; i < 200000 && pa.node_count() < pb.node_count(); ++i) {
    const Status s = pa.step();
    if (s == Status::node_budget_reached) break;
    REQUIRE(s == Status::ok);
  }
  MESSAGE(std::string(P<Dim>::kName) << " " << Dim << "D: " << pb.iterations() << " capped steps ("
                                     << resumed << " resumed passes) against " << pa.iterations());
  CHECK(resumed > 0);
  CHECK(pb.iterations() > pa.iterations());
  REQUIRE(pa.node_count() == pb.node_count());
  const TreeView<Dim> va = pa.tree_view(), vb = pb.tree_view();
  REQUIRE(va.size() == vb.size());
  std::int32_t differ = 0;
  for (NodeIndex n = 0; n < va.size(); ++n) {
    if (va.position(n) != vb.position(n)) ++differ;
  }
  CHECK(differ == 0);
  CHECK(pb.check_invariants(true).status == Status::ok);
}

template <template <int> class P>
void resumed_both_dims() {
  Query2 q2;
  resumed_passes<P, 2>(cluttered_a(q2), q2.start, q2.goal);
  Query3 q3;
  resumed_passes<P, 3>(walls_3d(q3), q3.start, q3.goal);
}

TEST_CASE("bounded mode: capped parent passes resume and insert the uncapped run's vertices") {
  resumed_both_dims<RrtStar>();
  resumed_both_dims<BRrtStar>();
  resumed_both_dims<IbRrtStar>();
}

TEST_CASE("bounded mode: RRT* never exceeds its per-iteration bound") { both_dims<RrtStar>(40000); }
TEST_CASE("bounded mode: B-RRT* never exceeds its per-iteration bound") {
  both_dims<BRrtStar>(40000);
}
TEST_CASE("bounded mode: IB-RRT* never exceeds its per-iteration bound") {
  both_dims<IbRrtStar>(40000);
}
TEST_CASE("bounded mode: BiRRT never exceeds its per-iteration bound") { both_dims<BiRrt>(40000); }

TEST_CASE("the unbounded (paper) mode has no bound on propagation or grid rebuilds") {
  const IterationCounters b = work_bound<2>(PlannerKind::ib_rrt_star, Params{},
                                            [] {
                                              Query2 q;
                                              return std::ref(cluttered_a(q));
                                            }()
                                                .get());
  CHECK(b.propagation_steps == ~std::uint32_t{0});
  CHECK(b.hash_rebuild_nodes == ~std::uint32_t{0});
  CHECK(b.removed == 0);  // no pruning, no recycling: nothing is removed
  CHECK(b.unlink_steps == 0);
}

TEST_CASE("the removal bound: prune_budget steps, plus the recycled leaves' search") {
  Query2 q;
  const World<2>& w = cluttered_a(q);
  Params p = bounded_params(Params{});
  p.prune = true;
  p.prune_budget = 100;
  p.budget_policy = BudgetPolicy::recycle;
  p.recycle_candidates = 5;
  const IterationCounters ib = work_bound<2>(PlannerKind::ib_rrt_star, p, w);
  CHECK(ib.removal_steps == 100 + 5 + kRecycleSweep);
  CHECK(ib.removed == 101);
  CHECK(ib.unlink_steps ==
        std::uint32_t(101) * std::uint32_t(p.max_query_visits + p.max_unlink_steps));
  const IterationCounters rrt = work_bound<2>(PlannerKind::rrt_star, p, w);
  CHECK(rrt.removal_steps == 100 + 2 * (5 + kRecycleSweep));  // two leaves until the goal joins
  CHECK(rrt.removed == 102);
  // Unbounded walks (the paper's mode) leave the unlink steps unbounded.
  Params paper = p;
  paper.max_query_visits = 0;
  CHECK(work_bound<2>(PlannerKind::ib_rrt_star, paper, w).unlink_steps == ~std::uint32_t{0});
}

TEST_CASE("bounded-mode caps are validated") {
  Params p = bounded_params(Params{});
  CHECK(validate(p) == Status::ok);
  p.max_near_cells = 26;
  CHECK(validate(p) == Status::invalid_argument);
  p = bounded_params(Params{});
  p.propagation_budget = -1;
  CHECK(validate(p) == Status::invalid_argument);
  p = bounded_params(Params{});
  p.max_motion_checks = -1;
  CHECK(validate(p) == Status::invalid_argument);
}
