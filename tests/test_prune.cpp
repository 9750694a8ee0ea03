// Pruning, node recycling and path bias (Params::prune, BudgetPolicy::recycle,
// Params::path_bias): the trees stay valid after
// every iteration, the budget holds, the best path is never broken and its cost never rises,
// nothing allocates, and the same seed gives the same tree. BiRRT runs the same machinery, but
// as a non-optimal planner it rarely has anything to prune (its paths are not improved by
// rewiring, only replaced by cheaper connections): for it the tests check safety, not gain.
#include <doctest/doctest.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <vector>

#include "ibrrt/ibrrt.hpp"
#include "support/scenes.hpp"

// The counting allocator (this file is its own executable).
#include "support/counting_allocator.hpp"

using namespace ibrrt;
using namespace ibrrt::test;

namespace {

// Exposes the best path's node ids (the ends and the parent links) to the tests.
template <template <int> class P, int Dim>
struct Probe : P<Dim> {
  // The ids of the best path, start tree then goal tree (empty without a solution).
  std::vector<NodeIndex> path_ids() const {
    std::vector<NodeIndex> ids;
    for (NodeIndex n = this->solution_a_; n != kNoNode; n = this->pool_.parents[n]) {
      ids.push_back(n);
    }
    for (NodeIndex n = this->solution_b_; n != kNoNode; n = this->pool_.parents[n]) {
      ids.push_back(n);
    }
    return ids;
  }
  using P<Dim>::sample_free;  // (for the path-bias tests)
  using P<Dim>::sample_near_path;
};

Params removal_params(std::int32_t max_nodes, std::uint64_t seed, bool prune, bool recycle) {
  Params p;
  p.max_nodes = max_nodes;
  p.seed = seed;
  p.sampling = Sampling::informed;
  p.prune = prune;
  p.budget_policy = recycle ? BudgetPolicy::recycle : BudgetPolicy::stop;
  return p;
}

struct Outcome {
  bool solved = false;
  double cost = 0;
  std::uint64_t removed = 0;
  std::int64_t iterations = 0;
};

// Runs `iterations` steps with the invariants (every edge collision-checked) after every one:
// the budget holds, the best cost never rises, every node of the previous iteration's best path
// is still alive where it was, and the final path is checked independently of lib/.
template <template <int> class P, int Dim>
Outcome run_checked(const World<Dim>& world, const Vec<Dim>& start, const Vec<Dim>& goal,
                    const Params& params, std::int64_t iterations, int validate_every,
                    double lower_bound) {
  Storage storage;
  Probe<P, Dim> planner;
  const std::size_t bytes = P<Dim>::bytes_required(params);
  REQUIRE(planner.init(params, world, start, goal, storage.aligned(bytes), bytes) == Status::ok);
  Outcome out;
  Scalar previous = planner.best_cost();
  std::vector<NodeIndex> path = planner.path_ids();
  std::vector<Vec<Dim>> where;
  const TreeView<Dim> view = planner.tree_view();
  for (std::int64_t i = 0; i < iterations; ++i) {
    where.clear();
    for (NodeIndex n : path) where.push_back(view.position(n));
    const Status s = planner.step();
    if (s == Status::node_budget_reached) break;
    REQUIRE(s == Status::ok);
    out.removed += planner.last_iteration().removed;
    REQUIRE(planner.node_count() <= params.max_nodes);
    REQUIRE(view.live() == planner.node_count());
    const Scalar now = planner.best_cost();
    REQUIRE(now <= previous);
    previous = now;
    for (std::size_t k = 0; k < path.size(); ++k) {
      INFO("best-path node " << path[k] << " at iteration " << i);
      REQUIRE(view.alive(path[k]));
      REQUIRE(view.position(path[k]) == where[k]);
    }
    path = planner.path_ids();
    if (validate_every > 0 && (i % validate_every == 0 || i + 1 == iterations)) {
      const InvariantReport rep = planner.check_invariants(true);
      INFO("invariant: " << rep.what << " at node " << rep.node << ", iteration " << i);
      REQUIRE(rep.status == Status::ok);
    }
  }
  out.iterations = planner.iterations();
  if (!planner.has_solution()) return out;
  std::vector<Vec<Dim>> points(static_cast<std::size_t>(planner.best_path_size()));
  std::int32_t n = 0;
  REQUIRE(planner.best_path(points.data(), static_cast<std::int32_t>(points.size()), &n) ==
          Status::ok);
  REQUIRE(n >= 2);
  CHECK(points.front() == start);
  CHECK(points.back() == goal);
  double len = 0;
  for (std::size_t k = 1; k < points.size(); ++k) {
    REQUIRE(segment_free_independent<Dim>(world, points[k - 1], points[k]));
    len += (points[k].template cast<double>() - points[k - 1].template cast<double>()).norm();
  }
  CHECK(std::abs(len - double(planner.best_cost())) <= 1e-4 * len);
  CHECK(len >= lower_bound - 1e-3);
  out.solved = true;
  out.cost = len;
  return out;
}

// Every planner, 2D and 3D, with pruning and recycling on (and each alone), at a budget small
// enough that recycling runs for most of the test.
template <template <int> class P>
void invariants_every_iteration() {
  Query2 q2;
  const auto& w2 = cluttered_a(q2);
  Query3 q3;
  const auto& w3 = walls_3d(q3);
  const double straight3 = double((q3.goal - q3.start).norm());
  for (const bool prune : {true, false}) {
    for (const bool recycle : {true, false}) {
      if (!prune && !recycle) continue;
      CAPTURE(prune);
      CAPTURE(recycle);
      // (Seeds with which the optimal planners find a path early at these budgets, so that
      // pruning has something to do; BiRRT rarely solves (A) and is checked for safety only.)
      const Outcome a =
          run_checked<P, 2>(w2, q2.start, q2.goal, removal_params(1500, 5, prune, recycle), 5000, 1,
                            kClutteredAOptimum);
      const Outcome b = run_checked<P, 3>(
          w3, q3.start, q3.goal, removal_params(1200, 4, prune, recycle), 2500, 1, straight3);
      MESSAGE(std::string(P<2>::kName)
              << " prune " << prune << " recycle " << recycle << ": 2D " << (a.solved ? a.cost : -1)
              << " (" << a.removed << " removed), 3D " << (b.solved ? b.cost : -1) << " ("
              << b.removed << " removed)");
      if (recycle && P<2>::kKind != PlannerKind::birrt) {  // (stop may fill the budget first)
        CHECK(a.solved);
        CHECK(b.solved);
        CHECK(a.removed > 0);
        CHECK(b.removed > 0);
      }
      if (recycle) {
        CHECK(a.iterations == 5000);  // a full budget does not end a recycling run
        CHECK(b.iterations == 2500);
      }
    }
  }
}

}  // namespace

TEST_CASE("prune + recycle: invariants after every iteration, RRT*") {
  invariants_every_iteration<RrtStar>();
}
TEST_CASE("prune + recycle: invariants after every iteration, B-RRT*") {
  invariants_every_iteration<BRrtStar>();
}
TEST_CASE("prune + recycle: invariants after every iteration, IB-RRT*") {
  invariants_every_iteration<IbRrtStar>();
}
TEST_CASE("prune + recycle: invariants after every iteration, BiRRT") {
  invariants_every_iteration<BiRrt>();
}

TEST_CASE("the bounded mode with pruning and recycling keeps every invariant") {
  Query2 q;
  const auto& w = cluttered_a(q);
  Params p = bounded_params(removal_params(2000, 9, true, true));
  p.max_unlink_steps = 2;  // short walks: some removals give up, which must change nothing
  p.max_query_visits = 24;
  (void)run_checked<IbRrtStar, 2>(w, q.start, q.goal, p, 4000, 1, kClutteredAOptimum);
  (void)run_checked<RrtStar, 2>(w, q.start, q.goal, p, 4000, 1, kClutteredAOptimum);
}

TEST_CASE("recycling: the best cost never rises, and it keeps falling, at 4096 and 300 nodes") {
  Query2 q;
  const auto& w = cluttered_a(q);
  for (const std::int32_t budget : {4096, 300}) {
    for (std::uint64_t seed : {1u, 2u}) {
      CAPTURE(budget);
      CAPTURE(seed);
      // Invariants every 997 iterations here (every iteration is covered above); monotone cost
      // and the intact best path after every one.
      const Outcome ib =
          run_checked<IbRrtStar, 2>(w, q.start, q.goal, removal_params(budget, seed, true, true),
                                    40000, 997, kClutteredAOptimum);
      const Outcome rrt =
          run_checked<RrtStar, 2>(w, q.start, q.goal, removal_params(budget, seed, true, true),
                                  40000, 997, kClutteredAOptimum);
      REQUIRE(ib.solved);
      REQUIRE(rrt.solved);
      MESSAGE("budget " << budget << " seed " << seed << ": IB-RRT* " << ib.cost << ", RRT* "
                        << rrt.cost);
      // Far below the first solutions (about 110-120 here): recycling keeps converging.
      CHECK(ib.cost <= 1.06 * kClutteredAOptimum);
      CHECK(rrt.cost <= 1.06 * kClutteredAOptimum);
    }
  }
}

TEST_CASE("the stop policy with pruning ends the run once nothing more can be pruned") {
  Query2 q;
  const auto& w = cluttered_a(q);
  Params p = removal_params(3000, 5, true, false);
  Storage storage;
  IbRrtStar<2> planner;
  const std::size_t bytes = IbRrtStar<2>::bytes_required(p);
  REQUIRE(planner.init(p, w, q.start, q.goal, storage.aligned(bytes), bytes) == Status::ok);
  const Status s = solve(planner, 200000);
  CHECK(s == Status::solved);
  CHECK(planner.iterations() < 200000);  // ended by the budget, after pruning had made room
  CHECK(planner.budget_full());
  CHECK(planner.step() == Status::node_budget_reached);
  CHECK(planner.check_invariants(true).status == Status::ok);
}

TEST_CASE("pruning removes what cannot improve the path, and the sweep keeps up") {
  // After a pruned run almost no live node fails the bound (the sweep's backlog is at most a
  // pass), and the tree holds fewer nodes than the same run without pruning.
  Query2 q;
  const auto& w = cluttered_a(q);
  std::int32_t live[2] = {0, 0};
  for (const bool prune : {false, true}) {
    Params p = removal_params(60000, 2, prune, false);
    Storage storage;
    IbRrtStar<2> planner;
    const std::size_t bytes = IbRrtStar<2>::bytes_required(p);
    REQUIRE(planner.init(p, w, q.start, q.goal, storage.aligned(bytes), bytes) == Status::ok);
    REQUIRE(solve(planner, 30000) == Status::solved);
    const TreeView<2> view = planner.tree_view();
    const Scalar c = planner.best_cost();
    std::int32_t failing = 0;
    for (NodeIndex n = 0; n < view.size(); ++n) {
      if (!view.alive(n) || view.parent(n) == kNoNode) continue;
      const Vec<2> t = view.tree(n) == kGoalTree ? q.start : q.goal;
      if (view.cost(n) + (view.position(n) - t).norm() > c * (1 + kPruneSlack)) ++failing;
    }
    MESSAGE("prune " << prune << ": live " << planner.node_count() << " of " << view.size()
                     << " ids, " << failing << " fail the bound, cost " << c);
    live[prune ? 1 : 0] = planner.node_count();
    if (prune) {
      CHECK(failing < planner.node_count() / 100);
    } else {
      CHECK(failing > planner.node_count() / 20);  // so the check above means something
    }
    CHECK(planner.check_invariants(true).status == Status::ok);
  }
  CHECK(live[1] < live[0]);
}

TEST_CASE("no heap after init with pruning, recycling and path bias") {
  Query2 q2;
  const auto& w2 = cluttered_a(q2);
  Query3 q3;
  const auto& w3 = walls_3d(q3);
  auto count = [](auto& planner, const auto& world, const auto& start, const auto& goal,
                  void* storage, std::size_t bytes, const Params& p) {
    REQUIRE(planner.init(p, world, start, goal, storage, bytes) == Status::ok);
    g_allocations = 0;
    g_counting = true;
    const Status s = solve(planner, 6000);
    g_counting = false;
    CHECK(
        (s == Status::solved || s == Status::no_solution_yet || s == Status::node_budget_reached));
    return g_allocations.load();
  };
  alignas(16) static std::byte storage[1 << 20];
  const Params p = tuned_params(removal_params(1000, 6, true, true));  // path bias too
  REQUIRE(IbRrtStar<3>::bytes_required(p) <= sizeof(storage));
  static RrtStar<2> a;
  static BRrtStar<2> b;
  static IbRrtStar<2> c;
  static BiRrt<2> d;
  static IbRrtStar<3> e;
  static RrtStar<3> f;
  CHECK(count(a, w2, q2.start, q2.goal, storage, sizeof(storage), p) == 0);
  CHECK(count(b, w2, q2.start, q2.goal, storage, sizeof(storage), p) == 0);
  CHECK(count(c, w2, q2.start, q2.goal, storage, sizeof(storage), p) == 0);
  CHECK(count(d, w2, q2.start, q2.goal, storage, sizeof(storage), p) == 0);
  CHECK(count(e, w3, q3.start, q3.goal, storage, sizeof(storage), p) == 0);
  CHECK(count(f, w3, q3.start, q3.goal, storage, sizeof(storage), p) == 0);
}

namespace {

// FNV-1a over every live node's bits, the free slots, and the path.
template <template <int> class P, int Dim>
std::uint64_t run_and_hash(const World<Dim>& world, const Vec<Dim>& start, const Vec<Dim>& goal,
                           const Params& params, std::int64_t iterations) {
  Storage storage;
  P<Dim> planner;
  const std::size_t bytes = P<Dim>::bytes_required(params);
  REQUIRE(planner.init(params, world, start, goal, storage.aligned(bytes), bytes) == Status::ok);
  (void)solve(planner, iterations);
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&h](const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ULL;
  };
  const TreeView<Dim> view = planner.tree_view();
  for (NodeIndex i = 0; i < view.size(); ++i) {
    const bool alive = view.alive(i);
    mix(&alive, sizeof(alive));
    if (!alive) continue;
    const Vec<Dim> x = view.position(i);
    const NodeIndex parent = view.parent(i);
    const Scalar cost = view.cost(i);
    mix(x.data(), sizeof(Scalar) * Dim);
    mix(&parent, sizeof(parent));
    mix(&cost, sizeof(cost));
  }
  const Scalar best = planner.best_cost();
  mix(&best, sizeof(best));
  return h;
}

}  // namespace

TEST_CASE("determinism with pruning and recycling: same seed, same tree") {
  Query2 q2;
  const auto& w2 = cluttered_a(q2);
  Query3 q3;
  const auto& w3 = walls_3d(q3);
  const Params p = removal_params(900, 11, true, true);
  Params other = p;
  other.seed = 12;
  CHECK(run_and_hash<IbRrtStar, 2>(w2, q2.start, q2.goal, p, 6000) ==
        run_and_hash<IbRrtStar, 2>(w2, q2.start, q2.goal, p, 6000));
  CHECK(run_and_hash<IbRrtStar, 2>(w2, q2.start, q2.goal, p, 6000) !=
        run_and_hash<IbRrtStar, 2>(w2, q2.start, q2.goal, other, 6000));
  CHECK(run_and_hash<RrtStar, 2>(w2, q2.start, q2.goal, p, 6000) ==
        run_and_hash<RrtStar, 2>(w2, q2.start, q2.goal, p, 6000));
  CHECK(run_and_hash<BRrtStar, 3>(w3, q3.start, q3.goal, p, 4000) ==
        run_and_hash<BRrtStar, 3>(w3, q3.start, q3.goal, p, 4000));
}

TEST_CASE("recycling leaves the sample stream alone: without a full budget nothing changes") {
  // Recycling draws from its own stream and pruning is off: below the budget the tree is the
  // paper's, bit for bit.
  Query2 q;
  const auto& w = cluttered_a(q);
  Params paper = removal_params(20000, 4, false, false);
  Params recycle = paper;
  recycle.budget_policy = BudgetPolicy::recycle;
  CHECK(run_and_hash<IbRrtStar, 2>(w, q.start, q.goal, paper, 5000) ==
        run_and_hash<IbRrtStar, 2>(w, q.start, q.goal, recycle, 5000));
}

TEST_CASE("the node pool's free list and the grid's removal") {
  constexpr std::int32_t kCap = 64;
  std::vector<Scalar> positions(kCap * 2), costs(kCap);
  std::vector<NodeIndex> parents(kCap), first_child(kCap), next_sibling(kCap), hash_next(kCap),
      heads(64);
  std::vector<std::uint8_t> tree(kCap);
  detail::NodePool<2> pool{positions.data(),
                           costs.data(),
                           parents.data(),
                           first_child.data(),
                           next_sibling.data(),
                           hash_next.data(),
                           tree.data(),
                           kCap,
                           0};
  detail::SpatialHash<2> hash;
  hash.init(Aabb<2>{Vec<2>(0, 0), Vec<2>(8, 8)}, 1, heads.data(), 64);
  detail::Pcg32 rng(3, 5);
  for (int i = 0; i < kCap; ++i) {
    const NodeIndex n = pool.allocate(Vec<2>(rng.uniform(0, 8), rng.uniform(0, 8)), 0, 0);
    hash.insert(pool, n);
  }
  CHECK(pool.full());
  // Remove every third node; each leaves its chain and joins the free list.
  std::uint32_t steps = 0;
  std::int32_t removed = 0;
  for (NodeIndex n = 0; n < kCap; n += 3) {
    REQUIRE(hash.remove(pool, n, 0, steps));
    pool.release(n);
    ++removed;
  }
  CHECK(pool.live == kCap - removed);
  CHECK(pool.size == kCap);
  CHECK(!pool.full());
  std::int32_t chained = 0;
  for (std::int32_t c = 0; c < hash.cell_count(); ++c) {
    for (NodeIndex n = hash.head(c); n != kNoNode; n = pool.hash_next[n]) {
      CHECK(pool.alive(n));
      CHECK(n % 3 != 0);
      ++chained;
    }
  }
  CHECK(chained == kCap - removed);
  // The free list gives the slots back, most recent first, and the pool fills again.
  const NodeIndex again = pool.allocate(Vec<2>(1, 1), 0, 1);
  CHECK(again == 63);
  CHECK(pool.alive(again));
  for (std::int32_t k = 1; k < removed; ++k) (void)pool.allocate(Vec<2>(2, 2), 0, 0);
  CHECK(pool.full());
  CHECK(pool.size == kCap);
  CHECK(pool.free_head == kNoNode);
  // A bounded removal that gives up changes nothing.
  detail::SpatialHash<2> coarse;
  std::vector<NodeIndex> heads1(1);
  coarse.init(Aabb<2>{Vec<2>(0, 0), Vec<2>(8, 8)}, 100, heads1.data(), 1);
  for (NodeIndex n = 0; n < kCap; ++n) coarse.insert(pool, n);  // one cell: chain 63 .. 0
  CHECK_FALSE(coarse.remove(pool, 0, 10, steps));
  std::int32_t still = 0;
  for (NodeIndex n = coarse.head(0); n != kNoNode; n = pool.hash_next[n]) ++still;
  CHECK(still == kCap);
  CHECK(coarse.remove(pool, 0, 0, steps));
}

// Path bias (Params::path_bias; docs/design.md): with tuned_params() every planner keeps every
// invariant, the best path intact and the cost monotone after every iteration, 2D and 3D.
template <template <int> class P>
void tuned_invariants() {
  Query2 q2;
  const auto& w2 = cluttered_a(q2);
  Query3 q3;
  const auto& w3 = walls_3d(q3);
  const Outcome a =
      run_checked<P, 2>(w2, q2.start, q2.goal, tuned_params(removal_params(1500, 5, true, true)),
                        4000, 1, kClutteredAOptimum);
  const Outcome b =
      run_checked<P, 3>(w3, q3.start, q3.goal, tuned_params(removal_params(1200, 4, true, true)),
                        2000, 1, double((q3.goal - q3.start).norm()));
  if (P<2>::kKind != PlannerKind::birrt) {
    CHECK(a.solved);
    CHECK(b.solved);
  }
}
TEST_CASE("tuned_params: invariants after every iteration, RRT*") { tuned_invariants<RrtStar>(); }
TEST_CASE("tuned_params: invariants after every iteration, B-RRT*") {
  tuned_invariants<BRrtStar>();
}
TEST_CASE("tuned_params: invariants after every iteration, IB-RRT*") {
  tuned_invariants<IbRrtStar>();
}
TEST_CASE("tuned_params: invariants after every iteration, BiRRT") { tuned_invariants<BiRrt>(); }

TEST_CASE("path-biased draws: within F r(n) of a best-path vertex, every vertex drawn") {
  Query2 q;
  const auto& w = cluttered_a(q);
  for (const float f : {0.5f, 2.0f}) {
    CAPTURE(f);
    Params p = tuned_params(removal_params(20000, 3, true, true));
    p.path_bias = 1;
    p.path_bias_radius = f;
    Storage storage;
    Probe<IbRrtStar, 2> planner;
    const std::size_t bytes = IbRrtStar<2>::bytes_required(p);
    REQUIRE(planner.init(p, w, q.start, q.goal, storage.aligned(bytes), bytes) == Status::ok);
    while (!planner.has_solution() && planner.iterations() < 20000) (void)planner.step();
    REQUIRE(planner.has_solution());
    for (int i = 0; i < 3000; ++i) (void)planner.step();
    const std::vector<NodeIndex> path = planner.path_ids();
    const TreeView<2> view = planner.tree_view();
    const double radius = double(f) * double(planner.near_radius());
    // Each draw lies in the ball of the vertex nearest to it; count which vertex that is.
    std::vector<int> hits(path.size(), 0);
    constexpr int kDraws = 20000;
    for (int i = 0; i < kDraws; ++i) {
      const Vec<2> x = planner.sample_near_path();
      std::size_t best = 0;
      double best_d = 1e30;
      for (std::size_t k = 0; k < path.size(); ++k) {
        const double d = (x - view.position(path[k])).cast<double>().norm();
        if (d < best_d) best_d = d, best = k;
      }
      REQUIRE(best_d <= radius * (1 + 1e-5));
      ++hits[best];
    }
    // Vertices are drawn uniformly, so each is the nearest for a fair share of the draws
    // (less where balls overlap): none may be missed, given 20000 draws over a path of tens.
    for (std::size_t k = 0; k < path.size(); ++k) {
      INFO("path vertex " << k << " of " << path.size());
      CHECK(hits[k] > 0);
    }
    // sample_free with path_bias 1 accepts only free points inside the informed set.
    const double c = double(planner.best_cost());
    for (int i = 0; i < 2000; ++i) {
      Vec<2> x;
      if (!planner.sample_free(x)) continue;
      CHECK(w.state_free(x));
      CHECK((x - q.start).cast<double>().norm() + (x - q.goal).cast<double>().norm() < c + 1e-3);
    }
  }
}

TEST_CASE("path bias changes nothing before the first solution, and validate() checks it") {
  Params p;
  p.path_bias = 1.5f;
  CHECK(validate(p) == Status::invalid_argument);
  p.path_bias = -0.1f;
  CHECK(validate(p) == Status::invalid_argument);
  p.path_bias = 0.5f;
  p.path_bias_radius = 0;
  CHECK(validate(p) == Status::invalid_argument);
  p.path_bias_radius = kMaxPathBiasRadius * 2;
  CHECK(validate(p) == Status::invalid_argument);
  CHECK(validate(tuned_params(Params{})) == Status::ok);
  // Until a path exists no biased draw is made, so the tree is the informed planner's.
  Query2 q;
  const auto& w = cluttered_a(q);
  Params a = removal_params(5000, 7, true, true);
  Params b = a;
  b.path_bias = 0.5f;
  Storage sa, sb;
  IbRrtStar<2> pa, pb;
  const std::size_t bytes = IbRrtStar<2>::bytes_required(a);
  REQUIRE(pa.init(a, w, q.start, q.goal, sa.aligned(bytes), bytes) == Status::ok);
  REQUIRE(pb.init(b, w, q.start, q.goal, sb.aligned(bytes), bytes) == Status::ok);
  while (!pa.has_solution() && pa.iterations() < 5000) {
    REQUIRE(pa.step() == Status::ok);
    REQUIRE(pb.step() == Status::ok);
    REQUIRE(pa.node_count() == pb.node_count());
  }
  CHECK(pb.has_solution());
  CHECK(pa.best_cost() == pb.best_cost());
}
