// Misuse of the API is a status, never silence (docs/robustness.md, "Bad input"): a world that
// changes under a planner, a failed re-init, sizes a 32-bit target cannot hold, solve() counts
// at the ends of their range, libccd's cap, and the compile-time rules (misuse_static_checks.hpp:
// planners and worlds are not copied or moved; the scalar is in the ABI).
#include <doctest/doctest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <vector>

#include "ibrrt/ibrrt.hpp"
#include "misuse_static_checks.hpp"
#include "support/scenes.hpp"

using namespace ibrrt;
using namespace ibrrt::test;

namespace {

// [0, 10]^2, start (1, 5), goal (9, 5); with `wall`, a box across the straight line between them.
void build_world(StaticWorld<2, 8>& w, bool wall) {
  REQUIRE(w.init(Aabb<2>{v<2>(0, 0), v<2>(10, 10)}, Robot<2>::point()) == Status::ok);
  if (wall) REQUIRE(w.add_box(v<2>(5, 5), v<2>(1, 6)) == Status::ok);
  REQUIRE(w.finalize() == Status::ok);
}
const Vec<2> kStart = v<2>(1, 5);
const Vec<2> kGoal = v<2>(9, 5);

Params small_params() {
  Params p;
  p.max_nodes = 2000;
  p.seed = 11;
  return p;
}

template <class P>
void solve_until_solved(P& planner) {
  REQUIRE(solve_until(planner, [](const P& p) {
            return p.has_solution() || p.iterations() >= 20'000;
          }) == Status::solved);
}

template <class P>
std::vector<Vec<2>> path_of(const P& planner) {
  std::vector<Vec<2>> path(static_cast<std::size_t>(planner.best_path_size()));
  std::int32_t n = 0;
  REQUIRE(planner.best_path(path.data(), static_cast<std::int32_t>(path.size()), &n) == Status::ok);
  REQUIRE(n == static_cast<std::int32_t>(path.size()));
  return path;
}

// Every query agrees that the planner's world is gone: nothing is planned on it, and the tree
// planned on the old one is not reported as a path.
template <class P>
void check_stale(P& planner) {
  const std::int64_t iterations = planner.iterations();
  CHECK_FALSE(planner.world_current());
  CHECK(planner.initialized());
  CHECK(planner.step() == Status::world_changed);
  CHECK(solve(planner, 10) == Status::world_changed);
  CHECK(solve(planner, 0) == Status::world_changed);  // even when no step would run
  CHECK(solve_until(planner, [](const P&) { return false; }) == Status::world_changed);
  CHECK(planner.iterations() == iterations);
  CHECK_FALSE(planner.has_solution());
  CHECK(planner.best_cost() == kInfinity);
  CHECK(planner.best_path_size() == 0);
  Vec<2> out[64];
  std::int32_t n = 7;
  CHECK(planner.best_path(out, 64, &n) == Status::world_changed);
  CHECK(n == 0);
  CHECK(planner.check_invariants(false).status == Status::world_changed);
}

// The case: a World re-initialised under a live planner, a box put on the old path.
template <template <int> class P>
void world_reinitialised_under_planner() {
  StaticWorld<2, 8> world;
  build_world(world, false);
  const Params params = small_params();
  const std::size_t need = P<2>::bytes_required(params);
  Storage storage;
  void* buffer = storage.aligned(need);
  P<2> planner;
  REQUIRE(planner.init(params, world, kStart, kGoal, buffer, need) == Status::ok);
  CHECK(planner.world_current());
  solve_until_solved(planner);
  const std::vector<Vec<2>> path = path_of(planner);

  build_world(world, true);
  // The old path crosses the wall: answering ok with it would be wrong, not just stale.
  bool crosses = false;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    crosses = crosses || !world.motion_free(path[i], path[i + 1]);
  }
  REQUIRE(crosses);
  check_stale(planner);

  // init() on the new world makes it usable again, and it plans around the wall.
  REQUIRE(planner.init(params, world, kStart, kGoal, buffer, need) == Status::ok);
  CHECK(planner.world_current());
  solve_until_solved(planner);
  const InvariantReport report = planner.check_invariants(true);  // every edge free
  CHECK_MESSAGE(report.status == Status::ok, report.what);
  const std::vector<Vec<2>> around = path_of(planner);
  for (std::size_t i = 0; i + 1 < around.size(); ++i) {
    CHECK(world.motion_free(around[i], around[i + 1]));
  }
}

}  // namespace

TEST_CASE("a World re-initialised under a planner: every query says world_changed") {
  SUBCASE("RRT*") { world_reinitialised_under_planner<RrtStar>(); }
  SUBCASE("B-RRT*") { world_reinitialised_under_planner<BRrtStar>(); }
  SUBCASE("IB-RRT*") { world_reinitialised_under_planner<IbRrtStar>(); }
  SUBCASE("BiRRT") { world_reinitialised_under_planner<BiRrt>(); }
}

TEST_CASE("each kind of World change is noticed; a failed World::init is not a change") {
  StaticWorld<2, 8> world;
  build_world(world, false);
  const Params params = small_params();
  StaticPlanner<IbRrtStar, 2, 2000> planner;
  auto reinit = [&] { REQUIRE(planner.init(params, world, kStart, kGoal) == Status::ok); };

  SUBCASE("World::init() alone (the world left open, not finalized)") {
    reinit();
    REQUIRE(world.init(Aabb<2>{v<2>(0, 0), v<2>(10, 10)}, Robot<2>::point()) == Status::ok);
    check_stale(planner);
  }
  SUBCASE("re-built identically: init(), finalize()") {
    reinit();
    solve_until_solved(planner);
    build_world(world, false);
    check_stale(planner);
  }
  SUBCASE("an obstacle added after a re-init") {
    reinit();
    REQUIRE(world.init(Aabb<2>{v<2>(0, 0), v<2>(10, 10)}, Robot<2>::point()) == Status::ok);
    const std::uint64_t before = world.generation();
    REQUIRE(world.add_sphere(v<2>(5, 8), 1) == Status::ok);
    CHECK(world.generation() != before);
    check_stale(planner);
  }
  SUBCASE("set_force_ccd() on the finalized world") {
    reinit();
    world.set_force_ccd(false);  // no change: still current
    CHECK(planner.world_current());
    world.set_force_ccd(true);
    check_stale(planner);
  }
  SUBCASE("a failed World::init() and a refused add leave the world, and the planner, alone") {
    reinit();
    solve_until_solved(planner);
    const Scalar cost = planner.best_cost();
    const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
    REQUIRE(world.init(Aabb<2>{v<2>(0, 0), v<2>(nan, 10)}, Robot<2>::point()) ==
            Status::invalid_argument);
    REQUIRE(world.add_box(v<2>(5, 5), v<2>(1, 1)) == Status::world_not_finalized);
    REQUIRE(world.set_ccd_max_iterations(50) == Status::world_not_finalized);
    CHECK(planner.world_current());
    CHECK(planner.best_cost() == cost);
    CHECK(planner.step() == Status::ok);
  }
}

TEST_CASE("a World destroyed under a planner is noticed while its memory is not reused") {
  // Best effort (planner.hpp, world_current()): the destructor bumps the generation, so a
  // planner that outlives its world sees the change until the memory is reused. The world here
  // lives in a buffer that outlives it, so reading it after the destructor reads what it left.
  alignas(StaticWorld<2, 8>) static std::byte place[sizeof(StaticWorld<2, 8>)];
  auto* world = new (place) StaticWorld<2, 8>;
  build_world(*world, false);
  StaticPlanner<BiRrt, 2, 2000> planner;
  REQUIRE(planner.init(small_params(), *world, kStart, kGoal) == Status::ok);
  CHECK(planner.step() == Status::ok);
  world->~StaticWorld();
  check_stale(planner);
}

namespace {

// Two planners with one seed; `a` is also given every kind of failing init(). Both then go on:
// `a` must be exactly `b`, node for node, so the failures changed nothing.
template <template <int> class P>
void failed_reinit_changes_nothing() {
  Query2 q;
  const auto& world = cluttered_a(q);
  Params params = small_params();
  params.max_nodes = 20'000;
  const std::size_t need = P<2>::bytes_required(params);
  Storage sa, sb, other;
  void* buffer_a = sa.aligned(need);
  void* buffer_b = sb.aligned(need);
  auto* spare = static_cast<std::byte*>(other.aligned(need + 16));
  P<2> a, b;
  REQUIRE(a.init(params, world, q.start, q.goal, buffer_a, need) == Status::ok);
  REQUIRE(b.init(params, world, q.start, q.goal, buffer_b, need) == Status::ok);
  solve_until_solved(a);  // so that "has_solution() stays true" can fail
  solve_until_solved(b);

  const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
  Params broken = params;
  broken.max_neighbours = 0;
  StaticWorld<2, 4> open_world;
  REQUIRE(open_world.init(Aabb<2>{v<2>(0, 0), v<2>(10, 10)}, Robot<2>::point()) == Status::ok);
  const struct {
    Status got;
    Status want;
  } failures[] = {
      {a.init(params, world, v<2>(nan, 0), q.goal, spare, need), Status::invalid_start},
      {a.init(params, world, q.start, v<2>(0, -65), spare, need), Status::invalid_goal},
      {a.init(broken, world, q.start, q.goal, spare, need), Status::invalid_argument},
      {a.init(params, world, q.start, q.goal, spare, need - 1), Status::storage_too_small},
      {a.init(params, world, q.start, q.goal, nullptr, need), Status::storage_too_small},
      {a.init(params, world, q.start, q.goal, spare + 4, need), Status::storage_misaligned},
      {a.init(params, open_world, q.start, q.goal, spare, need), Status::world_not_finalized},
      // Its own storage, with a NaN start: the check comes before anything is written.
      {a.init(params, world, v<2>(0, nan), q.goal, buffer_a, need), Status::invalid_start},
  };
  for (const auto& f : failures) CHECK(f.got == f.want);

  CHECK(a.initialized());
  CHECK(a.world_current());
  CHECK(a.has_solution());
  CHECK(a.best_cost() == b.best_cost());
  CHECK(a.iterations() == b.iterations());
  CHECK(a.node_count() == b.node_count());
  CHECK(path_of(a) == path_of(b));
  // And it goes on as if nothing had happened.
  for (int i = 0; i < 500; ++i) {
    const Status sa_step = a.step();
    REQUIRE(sa_step == b.step());
    if (sa_step != Status::ok) break;
  }
  const TreeView<2> ta = a.tree_view(), tb = b.tree_view();
  REQUIRE(ta.size() == tb.size());
  for (NodeIndex n = 0; n < ta.size(); ++n) {
    REQUIRE(ta.position(n) == tb.position(n));
    REQUIRE(ta.parent(n) == tb.parent(n));
    REQUIRE(ta.cost(n) == tb.cost(n));
  }
  CHECK(a.best_cost() == b.best_cost());
  const InvariantReport report = a.check_invariants(true);
  CHECK_MESSAGE(report.status == Status::ok, report.what);
}

}  // namespace

TEST_CASE("a failed re-init() leaves the planner exactly as it was") {
  SUBCASE("RRT*") { failed_reinit_changes_nothing<RrtStar>(); }
  SUBCASE("B-RRT*") { failed_reinit_changes_nothing<BRrtStar>(); }
  SUBCASE("IB-RRT*") { failed_reinit_changes_nothing<IbRrtStar>(); }
  SUBCASE("BiRRT") { failed_reinit_changes_nothing<BiRrt>(); }
}

TEST_CASE("a planner whose init() never succeeded: every query agrees it has nothing") {
  Query2 q;
  const auto& world = cluttered_a(q);
  StaticPlanner<RrtStar, 2, 1000> planner;
  const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
  CHECK(planner.init(small_params(), world, v<2>(nan, nan), q.goal) == Status::invalid_start);
  CHECK_FALSE(planner.initialized());
  CHECK_FALSE(planner.world_current());
  CHECK(planner.step() == Status::not_initialized);
  CHECK(solve(planner, 5) == Status::not_initialized);
  CHECK_FALSE(planner.has_solution());
  CHECK(planner.best_cost() == kInfinity);
  CHECK(planner.best_path_size() == 0);
  Vec<2> out[4];
  std::int32_t n = 3;
  CHECK(planner.best_path(out, 4, &n) == Status::not_initialized);
  CHECK(n == 0);
  CHECK(planner.check_invariants(false).status == Status::not_initialized);
}

namespace {

// The layout's total written out apart from detail::Layout, in 64 bits.
std::uint64_t twin_total(int dim, std::uint64_t nodes, std::uint64_t k) {
  auto up = [](std::uint64_t b) { return (b + 15) / 16 * 16; };
  const std::uint64_t cells = nodes / 4 > 64 ? nodes / 4 : 64;
  return up(nodes * static_cast<std::uint64_t>(dim) * sizeof(Scalar)) + up(nodes * sizeof(Scalar)) +
         4 * up(nodes * sizeof(NodeIndex)) + up(nodes) + up(cells * sizeof(NodeIndex)) +
         up(3 * k * sizeof(detail::NearEntry));
}

template <int Dim>
void layout_32bit_boundary() {
  using L32 = detail::Layout<Dim, std::uint32_t>;
  using L64 = detail::Layout<Dim, std::uint64_t>;
  const auto k = static_cast<std::uint64_t>(Params{}.max_neighbours);
  for (std::int32_t n : {2, 1000, 100'000, 1 << 20, kMaxNodesLimit}) {
    CHECK(L64::make(misuse_checks::nodes(n)).total ==
          twin_total(Dim, static_cast<std::uint64_t>(n), k));
  }
  // The largest budget whose total fits 32 bits, by bisection on the 64-bit total.
  constexpr std::uint64_t kMax32 = std::numeric_limits<std::uint32_t>::max();
  std::int32_t lo = kMinNodes, hi = kMaxNodesLimit;  // fits at lo, not at hi
  REQUIRE(L64::make(misuse_checks::nodes(hi)).total > kMax32);
  while (hi - lo > 1) {
    const std::int32_t mid = lo + (hi - lo) / 2;
    (L64::make(misuse_checks::nodes(mid)).total <= kMax32 ? lo : hi) = mid;
  }
  INFO("largest 32-bit budget in ", Dim, "D: ", lo, " nodes");
  const L32 fits = L32::make(misuse_checks::nodes(lo));
  const L64 wide = L64::make(misuse_checks::nodes(lo));
  CHECK(fits.total == wide.total);
  CHECK(fits.positions == wide.positions);
  CHECK(fits.cells == wide.cells);
  CHECK(fits.near_lists == wide.near_lists);
  // One node more does not fit: refused (0), where a 32-bit size_t used to wrap to a small total.
  CHECK(L32::make(misuse_checks::nodes(lo + 1)).total == 0);
  CHECK(static_cast<std::uint32_t>(L64::make(misuse_checks::nodes(hi)).total) <
        L64::make(misuse_checks::nodes(hi)).total);
  // On this host (64-bit size_t) the largest budget is sized in full, so a buffer of its
  // wrapped 32-bit size is refused as too small.
  if constexpr (sizeof(std::size_t) == 8) {
    const std::size_t need = PlannerBase<Dim>::bytes_required(misuse_checks::nodes(kMaxNodesLimit));
    CHECK(need == twin_total(Dim, static_cast<std::uint64_t>(kMaxNodesLimit), k));
  }
}

}  // namespace

TEST_CASE("layout sizes are 64-bit and a total the size type cannot hold is refused") {
  layout_32bit_boundary<2>();
  layout_32bit_boundary<3>();
  // init() with the largest budget and a buffer of its size wrapped to 32 bits: too small.
  Query2 q;
  const auto& world = cluttered_a(q);
  const Params huge = misuse_checks::nodes(kMaxNodesLimit);
  const std::uint64_t full = detail::Layout<2, std::uint64_t>::make(huge).total;
  const auto wrapped = static_cast<std::size_t>(static_cast<std::uint32_t>(full));
  Storage storage;
  IbRrtStar<2> planner;
  const Status s = planner.init(huge, world, q.start, q.goal, storage.aligned(wrapped), wrapped);
  CHECK(s == (sizeof(std::size_t) == 4 ? Status::invalid_argument : Status::storage_too_small));
  CHECK_FALSE(planner.initialized());
}

TEST_CASE("solve(): a negative count is invalid_argument, INT64_MAX runs to the budget") {
  Query2 q;
  const auto& world = cluttered_a(q);
  Params params = small_params();
  params.max_nodes = 300;
  StaticPlanner<BRrtStar, 2, 300> planner;
  REQUIRE(planner.init(params, world, q.start, q.goal) == Status::ok);
  CHECK(solve(planner, -1) == Status::invalid_argument);
  CHECK(solve(planner, std::numeric_limits<std::int64_t>::min()) == Status::invalid_argument);
  CHECK(planner.iterations() == 0);
  CHECK(solve(planner, 0) == Status::no_solution_yet);
  CHECK(planner.iterations() == 0);
  REQUIRE(solve(planner, 3) == Status::no_solution_yet);
  CHECK(planner.iterations() == 3);
  // iterations() + INT64_MAX overflowed (undefined; in practice a negative end, so nothing ran).
  const Status s = solve(planner, std::numeric_limits<std::int64_t>::max());
  CHECK((s == Status::solved || s == Status::node_budget_reached));
  CHECK(planner.budget_full());
  CHECK(planner.iterations() > 3);
}

TEST_CASE("libccd's iteration cap: at least kMinCcdIterations, and only before finalize()") {
  StaticWorld<2, 4, 8> w;
  CHECK(w.ccd_max_iterations() == 100);
  REQUIRE(w.init(Aabb<2>{v<2>(-10, -10), v<2>(10, 10)}, Robot<2>::point()) == Status::ok);
  CHECK(w.set_ccd_max_iterations(0) == Status::invalid_argument);
  CHECK(w.ccd_max_iterations() == 100);
  CHECK(w.set_ccd_max_iterations(World<2>::kMinCcdIterations) == Status::ok);
  CHECK(w.ccd_max_iterations() == World<2>::kMinCcdIterations);
  CHECK(w.set_ccd_max_iterations(60) == Status::ok);
  const Vec<2> tri[3] = {v<2>(0, 0), v<2>(2, 0), v<2>(0, 2)};
  REQUIRE(w.add_polytope(tri, 3) == Status::ok);
  REQUIRE(w.finalize() == Status::ok);
  // A planner may be running on it now: the cap is fixed.
  CHECK(w.set_ccd_max_iterations(100) == Status::world_not_finalized);
  CHECK(w.set_ccd_max_iterations(0) == Status::world_not_finalized);
  CHECK(w.ccd_max_iterations() == 60);
  CHECK(w.state_free(v<2>(1.5, 1.5)));  // decided by libccd: in the box, outside the triangle
  CHECK_FALSE(w.state_free(v<2>(0.5, 0.5)));
}
