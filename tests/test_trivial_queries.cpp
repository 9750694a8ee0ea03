// Trivial queries are answered at once (issue 17): every planner, in every parameter set, tries
// the straight start-goal motion in init(), answers start == goal with cost 0, and tries a new
// vertex within reach of the other tree's root (RRT*: the goal) against it. And the failure a
// user saw: a controller that re-plans from scratch every tick must reach the goal.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "ibrrt/ibrrt.hpp"
#include "support/counters.hpp"
#include "support/scenes.hpp"

using namespace ibrrt;
using namespace ibrrt::test;

namespace {

enum class Mode { paper, tuned, bounded };
std::string mode_name(Mode m) {
  return m == Mode::paper ? "Params{}" : m == Mode::tuned ? "tuned_params" : "bounded_params";
}

Params make_params(Mode m, std::int32_t max_nodes, std::uint64_t seed = 1) {
  Params p;
  if (m == Mode::tuned) p = tuned_params(p);
  if (m == Mode::bounded) p = bounded_params(p);
  p.max_nodes = max_nodes;
  p.seed = seed;
  return p;
}

enum class RobotShape { point, sphere, box };
std::string robot_name(RobotShape r) {
  return r == RobotShape::point ? "point" : r == RobotShape::sphere ? "sphere" : "box";
}

// Bounds [0, 100]^Dim with one small box at the centre, 6 wide and 12 across the other axes,
// and another off to the side (so the broadphase has more than one leaf). The queries below
// keep the robot (radius 1, or a box of side 2) clear of both except where a line is blocked.
template <int Dim>
struct Scene {
  StaticWorld<Dim, 8> world;
  explicit Scene(RobotShape shape) {
    Robot<Dim> robot = Robot<Dim>::point();
    if (shape == RobotShape::sphere) robot = Robot<Dim>::sphere(1);
    if (shape == RobotShape::box) robot = Robot<Dim>::box(Vec<Dim>::Constant(2));
    REQUIRE(world.init(Aabb<Dim>{Vec<Dim>::Zero(), Vec<Dim>::Constant(100)}, robot) == Status::ok);
    REQUIRE(world.add_box(v<Dim>(50, 50, 50), v<Dim>(6, 12, 12)) == Status::ok);
    REQUIRE(world.add_box(v<Dim>(80, 20, 50), v<Dim>(8, 8, 8)) == Status::ok);
    REQUIRE(world.finalize() == Status::ok);
  }
};

template <int Dim>
std::vector<Vec<Dim>> path_of(const PlannerBase<Dim>& planner) {
  std::vector<Vec<Dim>> path(static_cast<std::size_t>(planner.best_path_size()));
  std::int32_t n = -1;
  REQUIRE(planner.best_path(path.data(), static_cast<std::int32_t>(path.size()), &n) == Status::ok);
  REQUIRE(n == static_cast<std::int32_t>(path.size()));
  return path;
}

template <int Dim>
double length_of(const std::vector<Vec<Dim>>& path) {
  double len = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    len += (path[i].template cast<double>() - path[i - 1].template cast<double>()).norm();
  }
  return len;
}

template <int Dim>
void require_bound(const IterationCounters& c, const IterationCounters& b) {
  for_each_counter([&](const char* name, auto field) {
    INFO(name);
    CHECK(c.*field <= b.*field);
  });
}

// start == goal, a clear line (long, and 0.5 as the user had it), a blocked line.
template <template <int> class P, int Dim>
void trivial_queries(Mode mode, RobotShape shape) {
  INFO(std::string(P<Dim>::kName) << " " << Dim << "D " << mode_name(mode) << " "
                                  << robot_name(shape));
  Scene<Dim> scene(shape);
  const World<Dim>& w = scene.world;
  const Params params = make_params(mode, 4000);
  const std::size_t bytes = P<Dim>::bytes_required(params);
  const IterationCounters bound = work_bound<Dim>(P<Dim>::kKind, params, w);
  Storage storage;

  {  // start == goal: cost 0 before any iteration, the path [start, goal] of two equal points.
    const Vec<Dim> p = v<Dim>(20, 30, 40);
    P<Dim> planner;
    REQUIRE(planner.init(params, w, p, p, storage.aligned(bytes), bytes) == Status::ok);
    REQUIRE(planner.has_solution());
    CHECK(planner.best_cost() == 0);
    CHECK(planner.first_solution_iteration() == 0);
    CHECK(planner.first_solution_cost() == 0);
    CHECK(planner.last_iteration().motion_checks == 0);  // the state is checked already
    const std::vector<Vec<Dim>> path = path_of(planner);
    REQUIRE(path.size() == 2);
    CHECK(path[0] == p);
    CHECK(path[1] == p);
    // The anytime loop goes on from there and keeps it (and its invariants).
    REQUIRE(solve(planner, 300) == Status::solved);
    CHECK(planner.best_cost() == 0);
    CHECK(path_of(planner).size() == 2);
    const InvariantReport rep = planner.check_invariants(true);
    INFO(rep.what);
    CHECK(rep.status == Status::ok);
  }

  const Vec<Dim> clear_starts[2] = {v<Dim>(20, 30, 40), v<Dim>(70, 70, 70)};
  const Vec<Dim> clear_goals[2] = {v<Dim>(35, 80, 60), v<Dim>(70.5, 70, 70)};
  for (int q = 0; q < 2; ++q) {  // a clear straight line: its length, exactly, at init
    const Vec<Dim> s = clear_starts[q], g = clear_goals[q];
    REQUIRE(w.motion_free(s, g));  // (the world's test; test_world holds it to brute force)
    P<Dim> planner;
    REQUIRE(planner.init(params, w, s, g, storage.aligned(bytes), bytes) == Status::ok);
    REQUIRE(planner.has_solution());
    CHECK(planner.best_cost() == (g - s).norm());  // the float the planner computes, exactly
    const double exact = (g.template cast<double>() - s.template cast<double>()).norm();
    CHECK(std::abs(static_cast<double>(planner.best_cost()) - exact) <= 1e-6 * exact);
    CHECK(planner.first_solution_iteration() == 0);
    CHECK(planner.last_iteration().motion_checks == 1);
    require_bound<Dim>(planner.last_iteration(), bound);  // init's work is one iteration's
    const std::vector<Vec<Dim>> path = path_of(planner);
    REQUIRE(path.size() == 2);
    CHECK(path[0] == s);
    CHECK(path[1] == g);
    // An optimum: no later iteration changes it.
    REQUIRE(solve(planner, 300) == Status::solved);
    CHECK(planner.best_cost() == (g - s).norm());
    CHECK(planner.check_invariants(true).status == Status::ok);
  }

  {  // the line through the box: init finds nothing, the run finds a path as before
    const Vec<Dim> s = v<Dim>(30, 50, 50), g = v<Dim>(70, 50, 50);
    REQUIRE(!w.motion_free(s, g));
    P<Dim> planner;
    REQUIRE(planner.init(params, w, s, g, storage.aligned(bytes), bytes) == Status::ok);
    CHECK(!planner.has_solution());
    CHECK(planner.last_iteration().motion_checks == 1);
    require_bound<Dim>(planner.last_iteration(), bound);
    const Status st = solve_until(
        planner, [](const P<Dim>& p) { return p.has_solution() || p.iterations() >= 20000; });
    REQUIRE(st == Status::solved);
    CHECK(planner.first_solution_iteration() >= 1);
    const std::vector<Vec<Dim>> path = path_of(planner);
    CHECK(path.size() >= 3);
    for (std::size_t i = 1; i < path.size(); ++i) REQUIRE(w.motion_free(path[i - 1], path[i]));
    CHECK(length_of<Dim>(path) > 40.0);
  }
}

template <template <int> class P>
void all_cases() {
  for (Mode m : {Mode::paper, Mode::tuned, Mode::bounded}) {
    for (RobotShape r : {RobotShape::point, RobotShape::sphere, RobotShape::box}) {
      trivial_queries<P, 2>(m, r);
      trivial_queries<P, 3>(m, r);
    }
  }
}

// BiRRT's reach: its step, as birrt.cpp computes it.
template <int Dim>
Scalar birrt_step(const Params& p, const World<Dim>& w) {
  const Aabb<Dim>& b = w.bounds();
  Scalar step = p.extend_step > 0 ? p.extend_step : Scalar(0.2) * (b.hi - b.lo).norm();
  return step < p.max_edge_length ? step : p.max_edge_length;
}

// Every vertex a step inserts (BiRRT: its extension of the active tree, not the greedy
// connect's) that lies within reach of the other tree's root R (RRT*: the goal) and sees it
// (checked independently) leaves a best path no dearer than start .. x -- R: the planner tried
// x -- R. Reach is the near radius after the step (the planners use the one before it, which is
// no smaller: fewer nodes, and the best cost, which informed sampling scales it by, only falls),
// BiRRT's step for BiRRT. In the bounded mode a step whose motion-check cap ran out, or whose
// rewires waited for the propagation budget, may leave the try for later; those steps are not
// held to it. Returns how many vertices were held to it.
template <template <int> class P, int Dim>
std::int64_t sees_root_connects(Params params, const World<Dim>& w, const Vec<Dim>& s,
                                const Vec<Dim>& g, std::int64_t iterations) {
  const std::size_t bytes = P<Dim>::bytes_required(params);
  Storage storage;
  P<Dim> planner;
  REQUIRE(planner.init(params, w, s, g, storage.aligned(bytes), bytes) == Status::ok);
  const bool rrt = P<Dim>::kKind == PlannerKind::rrt_star;
  std::vector<Vec<Dim>> before;
  std::vector<bool> alive_before;
  std::int64_t held = 0;
  for (std::int64_t i = 0; i < iterations; ++i) {
    const TreeView<Dim> view = planner.tree_view();
    before.resize(static_cast<std::size_t>(view.size()));
    alive_before.resize(before.size());
    for (NodeIndex n = 0; n < view.size(); ++n) {
      alive_before[static_cast<std::size_t>(n)] = view.alive(n);
      before[static_cast<std::size_t>(n)] = view.position(n);
    }
    // BiRRT's active tree alternates from the start tree.
    const std::uint8_t active = planner.iterations() % 2 == 0 ? kStartTree : kGoalTree;
    const Status st = planner.step();
    if (st == Status::node_budget_reached) break;
    REQUIRE(st == Status::ok);
    const IterationCounters& c = planner.last_iteration();
    if (params.max_motion_checks > 0 &&
        (c.motion_checks >= static_cast<std::uint32_t>(params.max_motion_checks) ||
         c.rewires_deferred > 0)) {
      continue;
    }
    const Scalar reach =
        P<Dim>::kKind == PlannerKind::birrt ? birrt_step<Dim>(params, w) : planner.near_radius();
    const TreeView<Dim> now = planner.tree_view();
    for (NodeIndex n = 0; n < now.size(); ++n) {
      const auto k = static_cast<std::size_t>(n);
      const bool fresh =
          now.alive(n) && (k >= before.size() || !alive_before[k] || before[k] != now.position(n));
      if (!fresh) continue;
      if (P<Dim>::kKind == PlannerKind::birrt && now.tree(n) != active) continue;
      const Vec<Dim> x = now.position(n);
      const Vec<Dim> root = rrt || now.tree(n) == kStartTree ? g : s;
      if (x == root || !((x - root).norm() <= reach)) continue;
      if (!segment_free_independent<Dim>(w, x, root)) continue;
      ++held;
      const Scalar through = now.cost(n) + (x - root).norm();
      INFO(std::string(P<Dim>::kName)
           << " " << Dim << "D, iteration " << planner.iterations() << ", node " << n << ": best "
           << planner.best_cost() << ", through it " << through);
      REQUIRE(planner.has_solution());
      REQUIRE(planner.best_cost() <= through * (1 + Scalar(1e-5)));
    }
  }
  CHECK(planner.check_invariants(true).status == Status::ok);
  return held;
}

template <template <int> class P, int Dim>
void sees_root_all_modes() {
  Scene<Dim> scene(RobotShape::point);
  // The line is blocked by the small box: the optimum goes round one of its edges.
  const Vec<Dim> s = v<Dim>(30, 50, 50), g = v<Dim>(70, 50, 50);
  Params few = make_params(Mode::paper, 20000);
  few.max_neighbours = 4;  // the K nearest crowd the roots out at once
  // The bounded caps without the motion-check cap, and with it: (8 per step) most steps then
  // spend all their checks and are not held to the property.
  Params uncapped = make_params(Mode::bounded, 20000);
  uncapped.max_motion_checks = 0;
  // The tuned set without path optimisation: the property is the trees'. (With it, IB-RRT*'s
  // informed set shrinks to the optimised path's thin ellipse at once, a sample near a root
  // joins that root's own tree, and no fresh vertex saw the other root: 0 in 2D and 3D.)
  Params tuned = make_params(Mode::tuned, 20000);
  tuned.path_opt = false;
  const Params sets[5] = {make_params(Mode::paper, 20000), tuned, uncapped, few,
                          make_params(Mode::bounded, 20000)};
  for (int k = 0; k < 5; ++k) {
    std::int64_t held = 0;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      Params p = sets[k];
      p.seed = seed;
      held += sees_root_connects<P, Dim>(p, scene.world, s, g, 1500);
    }
    MESSAGE(std::string(P<Dim>::kName) << " " << Dim << "D, params set " << k << ": " << held
                                       << " vertices saw the other root");
    // The property was exercised. (Not always in the bounded sets: their near radius is capped,
    // and IB-RRT* puts a sample near a root into that root's tree.)
    if (k == 0 || k == 1 || k == 3) CHECK(held > 0);
  }
}

// The user's controller: every tick it re-plans from scratch (fixed seed, a few hundred
// iterations) from where the robot is, then moves the robot `step` along the best path. It must
// arrive: once the goal is in sight the path is the straight line, so it cannot circle.
template <template <int> class P, int Dim>
void controller_reaches_goal(Mode mode) {
  INFO(std::string(P<Dim>::kName) << " " << Dim << "D " << mode_name(mode));
  Scene<Dim> scene(RobotShape::point);
  const World<Dim>& w = scene.world;
  const Vec<Dim> goal = v<Dim>(70, 50, 50);
  Vec<Dim> robot = v<Dim>(30, 50, 50);
  const Params params = make_params(mode, 2000, 7);
  const std::size_t bytes = P<Dim>::bytes_required(params);
  constexpr double kStep = 2;
  // The detour round the box is under 50; a controller that follows its plans arrives in about
  // 25 ticks. Twice that and some.
  constexpr int kMaxTicks = 60;
  Storage storage;
  int ticks = 0;
  while (robot != goal && ticks < kMaxTicks) {
    ++ticks;
    P<Dim> planner;
    REQUIRE(planner.init(params, w, robot, goal, storage.aligned(bytes), bytes) == Status::ok);
    (void)solve(planner, 400);
    if (!planner.has_solution()) continue;  // (the same seed would plan the same: stuck)
    const std::vector<Vec<Dim>> path = path_of(planner);
    double left = kStep;
    std::size_t i = 1;
    for (; i < path.size(); ++i) {
      const double seg = (path[i].template cast<double>() - robot.template cast<double>()).norm();
      if (seg > left) break;
      left -= seg;
      robot = path[i];
    }
    if (i < path.size()) {
      const Vec<Dim> d = path[i] - robot;
      robot = robot + d * static_cast<Scalar>(left / static_cast<double>(d.norm()));
    }
  }
  INFO("robot stopped at " << robot.transpose() << " after " << ticks << " ticks");
  CHECK(robot == goal);
  MESSAGE(std::string(P<Dim>::kName)
          << " " << Dim << "D " << mode_name(mode) << ": " << ticks << " ticks");
}

template <template <int> class P>
void controller_all() {
  for (Mode m : {Mode::paper, Mode::tuned, Mode::bounded}) {
    controller_reaches_goal<P, 2>(m);
    controller_reaches_goal<P, 3>(m);
  }
}

}  // namespace

TEST_CASE("trivial queries: RRT*") { all_cases<RrtStar>(); }
TEST_CASE("trivial queries: B-RRT*") { all_cases<BRrtStar>(); }
TEST_CASE("trivial queries: IB-RRT*") { all_cases<IbRrtStar>(); }
TEST_CASE("trivial queries: BiRRT") { all_cases<BiRrt>(); }

TEST_CASE("a vertex that sees the other root is connected to it: RRT*") {
  sees_root_all_modes<RrtStar, 2>();
  sees_root_all_modes<RrtStar, 3>();
}
TEST_CASE("a vertex that sees the other root is connected to it: B-RRT*") {
  sees_root_all_modes<BRrtStar, 2>();
  sees_root_all_modes<BRrtStar, 3>();
}
TEST_CASE("a vertex that sees the other root is connected to it: IB-RRT*") {
  sees_root_all_modes<IbRrtStar, 2>();
  sees_root_all_modes<IbRrtStar, 3>();
}
TEST_CASE("a vertex that sees the other root is connected to it: BiRRT") {
  sees_root_all_modes<BiRrt, 2>();
  sees_root_all_modes<BiRrt, 3>();
}

TEST_CASE("a controller re-planning every tick reaches the goal: RRT*") {
  controller_all<RrtStar>();
}
TEST_CASE("a controller re-planning every tick reaches the goal: B-RRT*") {
  controller_all<BRrtStar>();
}
TEST_CASE("a controller re-planning every tick reaches the goal: IB-RRT*") {
  controller_all<IbRrtStar>();
}
TEST_CASE("a controller re-planning every tick reaches the goal: BiRRT") {
  controller_all<BiRrt>();
}
