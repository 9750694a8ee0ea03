// Path optimisation (Params::path_opt): after every step the path best_path() returns is a real
// path, checked here independently of lib/ (Liang-Barsky against the boxes, in double): it
// starts at the start, ends at the goal, every segment is free, its cost is its length, that
// cost never rises, and the per-step caps hold. On 2D-Cluttered (A) it is compact once within
// 1 % of c*. Params{} is unchanged by it, and nothing allocates.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "ibrrt/ibrrt.hpp"
#include "support/scenes.hpp"

// The counting allocator (this file is its own executable).
#include "support/counting_allocator.hpp"

using namespace ibrrt;
using namespace ibrrt::test;

namespace {

template <int Dim>
double length_of(const std::vector<Vec<Dim>>& path) {
  double s = 0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    double d2 = 0;
    for (int k = 0; k < Dim; ++k) {
      const double d = double(path[i + 1][k]) - double(path[i][k]);
      d2 += d * d;
    }
    s += std::sqrt(d2);
  }
  return s;
}

// The independent segment test (scenes.hpp's Liang-Barsky in double) against the boxes shrunk by
// kGraze on every side. lib/'s slab test runs in float, and the optimiser pulls paths tight
// against corners: there the two disagree by float rounding (a segment that enters a box by
// 1e-7 passes lib/'s test; found by this test on (A), see the report). Grazes deeper than kGraze
// fail; `grazes` counts the ones the exact twin rejects.
constexpr double kGraze = 1e-4;

template <int Dim>
bool segment_free_within_graze(const World<Dim>& w, const Vec<Dim>& a, const Vec<Dim>& b,
                               std::int64_t& grazes) {
  bool exact = true;
  for (std::int32_t i = 0; i < w.obstacle_count(); ++i) {
    const Obstacle<Dim>& o = w.obstacle(i);
    REQUIRE(o.kind == ShapeKind::box);
    const Vec<Dim> lo = o.center - o.half_extents, hi = o.center + o.half_extents;
    if (segment_hits_box<Dim>(a, b, lo, hi)) exact = false;
    Vec<Dim> slo = lo, shi = hi;
    for (int k = 0; k < Dim; ++k) {
      slo[k] = static_cast<Scalar>(double(lo[k]) + kGraze);
      shi[k] = static_cast<Scalar>(double(hi[k]) - kGraze);
    }
    if (segment_hits_box<Dim>(a, b, slo, shi)) return false;
  }
  if (!exact) ++grazes;
  for (int k = 0; k < Dim; ++k) {
    if (a[k] < w.bounds().lo[k] || a[k] > w.bounds().hi[k]) return false;
    if (b[k] < w.bounds().lo[k] || b[k] > w.bounds().hi[k]) return false;
  }
  return true;
}

template <class P, int Dim>
std::vector<Vec<Dim>> best_path_of(const P& planner) {
  std::vector<Vec<Dim>> path(static_cast<std::size_t>(planner.best_path_size()));
  std::int32_t count = 0;
  REQUIRE(planner.best_path(path.data(), static_cast<std::int32_t>(path.size()), &count) ==
          Status::ok);
  REQUIRE(count == static_cast<std::int32_t>(path.size()));
  return path;
}

Params opt_params(std::int32_t max_nodes, std::uint64_t seed) {
  Params p = tuned_params(Params{});  // (path_opt on)
  p.max_nodes = max_nodes;
  p.seed = seed;
  return p;
}

// Runs `iterations` steps of P with path optimisation and checks the path after each one.
template <template <int> class P, int Dim>
void check_every_step(const World<Dim>& world, const Vec<Dim>& start, const Vec<Dim>& goal,
                      const Params& params, std::int64_t iterations) {
  Storage storage;
  P<Dim> planner;
  const std::size_t bytes = P<Dim>::bytes_required(params);
  REQUIRE(planner.init(params, world, start, goal, storage.aligned(bytes), bytes) == Status::ok);
  const IterationCounters bound = work_bound<Dim>(P<Dim>::kKind, params, world);
  Scalar previous = kInfinity;
  std::int64_t optimised = 0, solved_steps = 0;
  std::uint64_t checks = 0;
  std::int64_t grazes = 0;  // segment-steps the exact twin rejects (within kGraze)
  for (std::int64_t i = 0; i < iterations; ++i) {
    const Status s = planner.step();
    if (s == Status::node_budget_reached) break;
    REQUIRE(s == Status::ok);
    INFO(std::string(P<Dim>::kName) << " " << Dim << "D, iteration " << i);
    const IterationCounters& c = planner.last_iteration();
    REQUIRE(c.path_opt_checks <= std::uint32_t(params.path_opt_checks));
    REQUIRE(c.path_opt_vertices <= std::uint32_t(params.path_opt_vertices));
    REQUIRE(c.path_opt_walk <= bound.path_opt_walk);
    REQUIRE(c.motion_checks <= bound.motion_checks);  // (unbounded mode: the planner's K's)
    checks += c.path_opt_checks;
    if (!planner.has_solution()) {
      REQUIRE(c.path_opt_checks == 0);
      REQUIRE(planner.best_cost() == kInfinity);
      continue;
    }
    ++solved_steps;
    const std::vector<Vec<Dim>> path = best_path_of<P<Dim>, Dim>(planner);
    REQUIRE(path.size() >= 2);
    REQUIRE(path.front() == start);
    REQUIRE(path.back() == goal);
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      INFO("segment " << k << " of " << path.size() << ": (" << std::setprecision(10)
                      << path[k].transpose() << ") -> (" << path[k + 1].transpose()
                      << "), lib says " << world.motion_free(path[k], path[k + 1]));
      REQUIRE(world.motion_free(path[k], path[k + 1]));
      REQUIRE(segment_free_within_graze<Dim>(world, path[k], path[k + 1], grazes));
    }
    const double length = length_of<Dim>(path);
    const Scalar cost = planner.best_cost();
    REQUIRE(std::abs(double(cost) - length) <= 1e-6 * length);
    REQUIRE(cost <= previous);  // never rises
    previous = cost;
    // Never dearer than the trees' own path by more than the reload margin.
    REQUIRE(double(cost) <= double(planner.tree_cost()) * (1 + 1e-4) + 1e-6);
    if (planner.best_path_size() < planner.tree_path_size()) ++optimised;
    if (i % 997 == 0) REQUIRE(planner.check_invariants(true).status == Status::ok);
  }
  MESSAGE(std::string(P<Dim>::kName)
          << " " << Dim << "D: " << solved_steps << " steps with a path, " << optimised
          << " with fewer points than the tree's, " << checks << " path checks; final "
          << planner.best_cost() << " (" << planner.best_path_size()
          << " points) against the tree's " << planner.tree_cost() << " ("
          << planner.tree_path_size() << "); float grazes " << grazes);
  REQUIRE(planner.has_solution());
  CHECK(checks > 0);
  CHECK(optimised > 0);
  CHECK(planner.best_cost() < planner.tree_cost());  // the optimiser did better than the tree
  CHECK(planner.check_invariants(true).status == Status::ok);
}

template <template <int> class P>
void check_both_dims() {
  Query2 q2;
  const auto& w2 = cluttered_a(q2);
  check_every_step<P, 2>(w2, q2.start, q2.goal, opt_params(40000, 3), 20000);
  Query3 q3;
  const auto& w3 = walls_3d(q3);
  check_every_step<P, 3>(w3, q3.start, q3.goal, opt_params(20000, 4), 4000);
  // At a small budget, so that recycling runs beside the optimiser.
  check_every_step<P, 2>(w2, q2.start, q2.goal, opt_params(3000, 5), 20000);
}

}  // namespace

TEST_CASE("path optimisation: RRT*'s best path is a real path after every step") {
  check_both_dims<RrtStar>();
}
TEST_CASE("path optimisation: B-RRT*'s best path is a real path after every step") {
  check_both_dims<BRrtStar>();
}
TEST_CASE("path optimisation: IB-RRT*'s best path is a real path after every step") {
  check_both_dims<IbRrtStar>();
}
TEST_CASE("path optimisation: BiRRT's best path is a real path after every step") {
  check_both_dims<BiRrt>();
}

TEST_CASE("on 2D-Cluttered (A), tuned: within 1 % of c* the path has at most 30 points") {
  Query2 q;
  const World<2>& w = cluttered_a(q);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Params p = opt_params(200000, seed);
    Storage storage;
    IbRrtStar<2> planner;
    const std::size_t bytes = IbRrtStar<2>::bytes_required(p);
    REQUIRE(planner.init(p, w, q.start, q.goal, storage.aligned(bytes), bytes) == Status::ok);
    const Scalar target = static_cast<Scalar>(kClutteredAOptimum * 1.01);
    const Status s = solve_until(planner, [&](const IbRrtStar<2>& pl) {
      return pl.best_cost() <= target || pl.iterations() >= 150000;
    });
    REQUIRE(s == Status::solved);
    INFO("seed " << seed << ": " << planner.iterations() << " iterations, cost "
                 << planner.best_cost() << ", tree " << planner.tree_cost() << " ("
                 << planner.tree_path_size() << " points)");
    REQUIRE(planner.best_cost() <= target);
    CHECK(planner.best_path_size() <= 30);
    CHECK(planner.best_path_size() >= 10);  // the optimum's polyline has 10 vertices
    MESSAGE("seed " << seed << ": within 1 % at iteration " << planner.iterations() << " with "
                    << planner.best_path_size() << " points (tree path " << planner.tree_path_size()
                    << ")");
  }
}

// The optimiser starts with the first solution and touches nothing before it (issue 15: "first
// solution no later than today"): on and off, every planner's first solution comes at the same
// iteration with the same cost, and the trees have the same nodes then.
template <template <int> class P, int Dim>
void check_same_first_solution(const World<Dim>& world, const Vec<Dim>& start, const Vec<Dim>& goal,
                               std::uint64_t seed) {
  std::int64_t first[2] = {-1, -1};
  Scalar cost[2] = {0, 0};
  std::int32_t nodes[2] = {0, 0};
  for (int on = 0; on < 2; ++on) {
    Params p = opt_params(40000, seed);
    p.path_opt = on != 0;
    Storage storage;
    P<Dim> planner;
    const std::size_t bytes = P<Dim>::bytes_required(p);
    REQUIRE(planner.init(p, world, start, goal, storage.aligned(bytes), bytes) == Status::ok);
    while (!planner.has_solution() && planner.iterations() < 40000) {
      REQUIRE(planner.step() == Status::ok);
    }
    REQUIRE(planner.has_solution());
    first[on] = planner.first_solution_iteration();
    cost[on] = planner.first_solution_cost();
    nodes[on] = planner.node_count();
  }
  INFO(P<Dim>::kName << " " << Dim << "D seed " << seed << ": first solution at " << first[0]
                     << " (off) and " << first[1] << " (on)");
  CHECK(first[0] == first[1]);
  CHECK(cost[0] == cost[1]);
  CHECK(nodes[0] == nodes[1]);
}

TEST_CASE("path optimisation does not change the first solution") {
  Query2 q2;
  const auto& w2 = cluttered_a(q2);
  Query3 q3;
  const auto& w3 = walls_3d(q3);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    check_same_first_solution<RrtStar, 2>(w2, q2.start, q2.goal, seed);
    check_same_first_solution<BRrtStar, 2>(w2, q2.start, q2.goal, seed);
    check_same_first_solution<IbRrtStar, 2>(w2, q2.start, q2.goal, seed);
    check_same_first_solution<BiRrt, 2>(w2, q2.start, q2.goal, seed);
    check_same_first_solution<RrtStar, 3>(w3, q3.start, q3.goal, seed);
    check_same_first_solution<IbRrtStar, 3>(w3, q3.start, q3.goal, seed);
  }
}

TEST_CASE("path optimisation off (Params{}): best_path is the tree path, no extra storage") {
  Query2 q;
  const World<2>& w = cluttered_a(q);
  Params off;
  off.max_nodes = 5000;
  Params on = off;
  on.path_opt = true;
  // The scratch: max_path_points points of Dim scalars and two bytes each, rounded up to 16.
  const std::size_t scratch = detail::align_up(std::size_t(on.max_path_points) * (2 * 4 + 2));
  CHECK(IbRrtStar<2>::bytes_required(on) == IbRrtStar<2>::bytes_required(off) + scratch);
  CHECK(detail::Layout<2>::make(off).path == 0);
  Storage storage;
  IbRrtStar<2> planner;
  const std::size_t bytes = IbRrtStar<2>::bytes_required(off);
  REQUIRE(planner.init(off, w, q.start, q.goal, storage.aligned(bytes), bytes) == Status::ok);
  for (int i = 0; i < 4000; ++i) {
    REQUIRE(planner.step() == Status::ok);
    REQUIRE(planner.last_iteration().path_opt_checks == 0);
    REQUIRE(planner.last_iteration().path_opt_walk == 0);
  }
  REQUIRE(planner.has_solution());
  CHECK(planner.best_cost() == planner.tree_cost());
  CHECK(planner.best_path_size() == planner.tree_path_size());
  std::vector<Vec<2>> a(std::size_t(planner.best_path_size())), b = a;
  std::int32_t na = 0, nb = 0;
  REQUIRE(planner.best_path(a.data(), std::int32_t(a.size()), &na) == Status::ok);
  REQUIRE(planner.tree_path(b.data(), std::int32_t(b.size()), &nb) == Status::ok);
  CHECK(na == nb);
  CHECK(a == b);
  const IterationCounters bound = work_bound<2>(PlannerKind::ib_rrt_star, off, w);
  CHECK(bound.path_opt_checks == 0);
  CHECK(bound.path_opt_walk == 0);
}

TEST_CASE("a tree path longer than max_path_points is not taken over") {
  Query2 q;
  const World<2>& w = cluttered_a(q);
  Params p = opt_params(5000, 2);
  p.max_path_points = 3;  // (A)'s paths need 10 or more points
  Storage storage;
  IbRrtStar<2> planner;
  const std::size_t bytes = IbRrtStar<2>::bytes_required(p);
  REQUIRE(planner.init(p, w, q.start, q.goal, storage.aligned(bytes), bytes) == Status::ok);
  REQUIRE(solve(planner, 4000) == Status::solved);
  CHECK(planner.best_cost() == planner.tree_cost());
  CHECK(planner.best_path_size() == planner.tree_path_size());
  CHECK(planner.last_iteration().path_opt_checks == 0);
  CHECK(planner.last_iteration().path_opt_walk <= std::uint32_t(p.max_path_points + 1));
}

TEST_CASE("path optimisation parameters are validated") {
  Params p = opt_params(1000, 1);
  CHECK(validate(p) == Status::ok);
  p.path_opt_checks = 0;
  CHECK(validate(p) == Status::invalid_argument);
  p = opt_params(1000, 1);
  p.path_opt_vertices = kMaxPathOptWork + 1;
  CHECK(validate(p) == Status::invalid_argument);
  p = opt_params(1000, 1);
  p.max_path_points = kMinPathPoints - 1;
  CHECK(validate(p) == Status::invalid_argument);
  p.max_path_points = kMaxPathPoints + 1;
  CHECK(validate(p) == Status::invalid_argument);
  CHECK(tuned_params(Params{}).path_opt);
  CHECK_FALSE(Params{}.path_opt);
}

namespace {

// Distance from the point p to the box [lo, hi] in double: Euclidean, or (inf) the largest
// per-axis gap, which is what a box robot grown by m along every axis keeps.
template <int Dim>
double box_distance(const Vec<Dim>& lo, const Vec<Dim>& hi, const double* p, bool inf) {
  double s = 0;
  for (int k = 0; k < Dim; ++k) {
    const double g = std::max({double(lo[k]) - p[k], 0.0, p[k] - double(hi[k])});
    s = inf ? std::max(s, g) : s + g * g;
  }
  return inf ? s : std::sqrt(s);
}

// The least such distance along a -> b: convex in the segment parameter, so a ternary search
// finds it (to far below the tolerances used here). Independent of lib/'s slab and rounded-box
// tests.
template <int Dim>
double segment_box_distance(const Vec<Dim>& a, const Vec<Dim>& b, const Vec<Dim>& lo,
                            const Vec<Dim>& hi, bool inf) {
  auto at = [&](double t) {
    double p[Dim];
    for (int k = 0; k < Dim; ++k) p[k] = double(a[k]) + t * (double(b[k]) - double(a[k]));
    return box_distance<Dim>(lo, hi, p, inf);
  };
  double l = 0, r = 1;
  for (int i = 0; i < 200; ++i) {
    const double m1 = l + (r - l) / 3, m2 = r - (r - l) / 3;
    if (at(m1) < at(m2)) {
      r = m2;
    } else {
      l = m1;
    }
  }
  return std::min({at(0), at(1), at((l + r) / 2)});
}

// World::motion_clear against that distance, for every robot kind, on random boxes, segments
// and margins: a motion whose robot keeps more than the margin (plus a float tolerance) from
// every box is clear, one that comes closer than the margin (minus it) is not.
template <int Dim>
void motion_clear_matches_distance(RobotKind kind) {
  detail::Pcg32 rng;
  rng.seed_with(17 + Dim, static_cast<std::uint64_t>(kind));
  std::int64_t clear = 0, blocked = 0;
  for (int scene = 0; scene < 40; ++scene) {
    const Scalar r = rng.uniform(Scalar(0.2), Scalar(2));
    Robot<Dim> robot = Robot<Dim>::point();
    if (kind == RobotKind::sphere) robot = Robot<Dim>::sphere(r);
    if (kind == RobotKind::box) robot = Robot<Dim>::box(Vec<Dim>::Constant(2 * r));
    static StaticWorld<Dim, 8> w;
    Aabb<Dim> bounds{Vec<Dim>::Zero(), Vec<Dim>::Constant(100)};
    REQUIRE(w.init(bounds, robot) == Status::ok);
    std::vector<std::pair<Vec<Dim>, Vec<Dim>>> boxes;
    for (int i = 0; i < 8; ++i) {
      Vec<Dim> c, size;
      for (int k = 0; k < Dim; ++k) {
        c[k] = rng.uniform(Scalar(10), Scalar(90));
        size[k] = rng.uniform(Scalar(2), Scalar(20));
      }
      REQUIRE(w.add_box(c, size) == Status::ok);
      // The box as the robot's reference point must avoid it: grown by the robot's half extents
      // (a box robot), else by nothing (the distance is then taken less the sphere's radius).
      const Vec<Dim> grow = kind == RobotKind::box ? Vec<Dim>::Constant(r) : Vec<Dim>::Zero();
      boxes.emplace_back(c - size / Scalar(2) - grow, c + size / Scalar(2) + grow);
    }
    REQUIRE(w.finalize() == Status::ok);
    for (int q = 0; q < 300; ++q) {
      Vec<Dim> a, b;
      for (int k = 0; k < Dim; ++k) {
        a[k] = rng.uniform(Scalar(0), Scalar(100));
        b[k] = rng.uniform(Scalar(0), Scalar(100));
      }
      const Scalar m = q % 5 == 0 ? Scalar(0) : rng.uniform(Scalar(0), Scalar(5));
      double d = 1e300;
      for (const auto& [lo, hi] : boxes) {
        d = std::min(d, segment_box_distance<Dim>(a, b, lo, hi, kind == RobotKind::box));
      }
      if (kind == RobotKind::sphere) d -= double(r);
      const double tol = 1e-4;
      const bool got = w.motion_clear(a, b, m);
      INFO(Dim << "D robot " << int(kind) << " scene " << scene << " query " << q << ": margin "
               << m << ", distance " << d << ", motion_clear " << got);
      if (d > double(m) + tol) {
        CHECK(got);
        ++clear;
      } else if (d < double(m) - tol) {
        CHECK_FALSE(got);
        ++blocked;
      }
      if (m == Scalar(0)) CHECK(got == w.motion_free(a, b));  // 0 is motion_free, to the bit
    }
  }
  MESSAGE(Dim << "D robot " << int(kind) << ": " << clear << " clear, " << blocked << " blocked");
  CHECK(clear > 1000);
  CHECK(blocked > 1000);
}

}  // namespace

TEST_CASE("World::motion_clear keeps the margin: against an independent distance") {
  for (RobotKind kind : {RobotKind::point, RobotKind::sphere, RobotKind::box}) {
    motion_clear_matches_distance<2>(kind);
    motion_clear_matches_distance<3>(kind);
  }
}

TEST_CASE("the optimised path keeps the rounding guard from every obstacle") {
  Query2 q;
  const World<2>& w = cluttered_a(q);
  // 16 float epsilons of the bounds' scale (200 for (A)): detail/path_optimizer.hpp.
  const double guard = double(detail::path_rounding_guard<2>(w.bounds()));
  CHECK(guard == doctest::Approx(16 * double(std::numeric_limits<Scalar>::epsilon()) * 200));
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Params p = opt_params(40000, seed);
    Storage storage;
    IbRrtStar<2> planner;
    const std::size_t bytes = IbRrtStar<2>::bytes_required(p);
    REQUIRE(planner.init(p, w, q.start, q.goal, storage.aligned(bytes), bytes) == Status::ok);
    REQUIRE(solve(planner, 20000) == Status::solved);
    const std::vector<Vec<2>> path = best_path_of<IbRrtStar<2>, 2>(planner);
    double least = 1e300;  // every segment's least distance to a box, independently
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      for (std::int32_t i = 0; i < w.obstacle_count(); ++i) {
        const Obstacle<2>& o = w.obstacle(i);
        least =
            std::min(least, segment_box_distance<2>(path[k], path[k + 1], o.center - o.half_extents,
                                                    o.center + o.half_extents, false));
      }
    }
    MESSAGE("seed " << seed << ": cost " << planner.best_cost() << " (" << path.size()
                    << " points), least distance to a box " << least << ", guard " << guard);
    CHECK(double(planner.best_cost()) <= kClutteredAOptimum * 1.001);
    CHECK(least >= guard * 0.99);
    CHECK(least <= guard * 10);  // taut: resting on the guard, not far off the corners
  }
}

TEST_CASE("no heap after init with path optimisation") {
  Query2 q2;
  const auto& w2 = cluttered_a(q2);
  Query3 q3;
  const auto& w3 = walls_3d(q3);
  alignas(16) static std::byte storage[1 << 20];
  const Params p = opt_params(20000, 9);
  REQUIRE(IbRrtStar<3>::bytes_required(p) <= sizeof(storage));
  auto count = [&](auto& planner, const auto& world, const auto& start, const auto& goal) {
    REQUIRE(planner.init(p, world, start, goal, storage, sizeof(storage)) == Status::ok);
    g_allocations = 0;
    g_counting = true;
    const Status s = solve(planner, 20000);
    g_counting = false;
    CHECK((s == Status::solved || s == Status::no_solution_yet));
    return g_allocations.load();
  };
  static RrtStar<2> a;
  static BRrtStar<2> b;
  static IbRrtStar<2> c;
  static BiRrt<2> d;
  static IbRrtStar<3> e;
  static RrtStar<3> f;
  CHECK(count(a, w2, q2.start, q2.goal) == 0);
  CHECK(count(b, w2, q2.start, q2.goal) == 0);
  CHECK(count(c, w2, q2.start, q2.goal) == 0);
  CHECK(count(d, w2, q2.start, q2.goal) == 0);
  CHECK(count(e, w3, q3.start, q3.goal) == 0);
  CHECK(count(f, w3, q3.start, q3.goal) == 0);
}
