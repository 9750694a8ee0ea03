// The per-iteration work bound of the bounded mode (docs/design.md), held counter by counter
// against every iteration of every planner on cluttered scenes. Counts, not time.
#include <doctest/doctest.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ibrrt/ibrrt.hpp"
#include "scenes.hpp"

using namespace ibrrt;
using namespace ibrrt::test;

namespace {

template <template <int> class P, int Dim>
void hold_bound(const World<Dim>& world, const Vec<Dim>& start, const Vec<Dim>& goal,
                std::uint64_t seed, std::int64_t iterations) {
  Params params = bounded_params(Params{});
  params.seed = seed;
  params.max_nodes = 60000;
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
#define IBRRT_HOLD(field)                                        \
  do {                                                           \
    INFO(#field << " at iteration " << i);                       \
    REQUIRE(c.field <= bound.field);                             \
    worst.field = c.field > worst.field ? c.field : worst.field; \
  } while (0)
    IBRRT_HOLD(samples);
    IBRRT_HOLD(state_checks);
    IBRRT_HOLD(motion_checks);
    IBRRT_HOLD(narrowphase);
    IBRRT_HOLD(hash_cells);
    IBRRT_HOLD(hash_nodes);
    IBRRT_HOLD(near_entries);
    IBRRT_HOLD(inserted);
    IBRRT_HOLD(rewired);
    IBRRT_HOLD(propagation_steps);
    IBRRT_HOLD(child_list_steps);
    IBRRT_HOLD(connections);
    IBRRT_HOLD(hash_rebuild_nodes);
    IBRRT_HOLD(rewires_deferred);
#undef IBRRT_HOLD
  }
  MESSAGE(std::string(P<Dim>::kName)
          << " " << Dim << "D worst: cells " << worst.hash_cells << "/" << bound.hash_cells
          << ", visits " << worst.hash_nodes << "/" << bound.hash_nodes << ", motions "
          << worst.motion_checks << "/" << bound.motion_checks << ", propagation "
          << worst.propagation_steps << "/" << bound.propagation_steps);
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
}

}  // namespace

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
}

TEST_CASE("bounded-mode caps are validated") {
  Params p = bounded_params(Params{});
  CHECK(validate(p) == Status::ok);
  p.max_near_cells = 26;
  CHECK(validate(p) == Status::invalid_argument);
  p = bounded_params(Params{});
  p.propagation_budget = -1;
  CHECK(validate(p) == Status::invalid_argument);
}
