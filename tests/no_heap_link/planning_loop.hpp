// ibrrt no-heap proofs — the planning loop they share: worlds with every obstacle kind for every
// robot, and every planner (RRT*, B-RRT*, IB-RRT*, BiRRT) run over static storage (StaticWorld,
// StaticPlanner), 2D and 3D. Uses lib/ only: no ports, no standard library containers, no I/O.
// The caller's `arm` runs after init and `disarm` after the loop, so a check can cover exactly
// the iterations (tests/no_heap_link/main.cpp, tests/test_eigen_no_malloc.cpp).
#pragma once

#include <cstdint>

#include "ibrrt/ibrrt.hpp"

namespace ibrrt::no_heap {

inline constexpr std::int32_t kMaxNodes = 3000;
inline constexpr std::int64_t kIterations = 4000;

template <int Dim>
using MixedWorld = StaticWorld<Dim, 8, 16>;

// One obstacle of every kind (box, oriented box, sphere, capsule, polytope) between start
// (all 5) and goal (all 95) in [0, 100]^Dim, for the given robot.
template <int Dim>
bool build_mixed_world(MixedWorld<Dim>& w, const Robot<Dim>& robot) {
  if (w.init(Aabb<Dim>{Vec<Dim>::Zero(), Vec<Dim>::Constant(100)}, robot) != Status::ok) {
    return false;
  }
  Vec<Dim> c = Vec<Dim>::Constant(30);
  const Vec<Dim> s = Vec<Dim>::Constant(8);
  bool ok = w.add_box(c, s) == Status::ok;
  c[0] = 60;
  ok = ok && w.add_sphere(c, 5) == Status::ok;
  c[1] = 60;
  Mat<Dim> rot = Mat<Dim>::Identity();
  rot(0, 0) = rot(1, 1) = Scalar(0.8);
  rot(0, 1) = Scalar(-0.6);
  rot(1, 0) = Scalar(0.6);
  ok = ok && w.add_oriented_box(c, s, rot) == Status::ok;
  Vec<Dim> a = Vec<Dim>::Constant(20), b = Vec<Dim>::Constant(20);
  a[1] = 60;
  b[1] = 75;
  ok = ok && w.add_capsule(a, b, 3) == Status::ok;
  Vec<Dim> verts[Dim + 1];
  for (int i = 0; i <= Dim; ++i) {
    verts[i] = Vec<Dim>::Constant(75);
    if (i > 0) verts[i][i - 1] += 10;
  }
  ok = ok && w.add_polytope(verts, Dim + 1) == Status::ok;
  return ok && w.finalize() == Status::ok;
}

struct Outcome {
  Status init = Status::not_initialized;
  Status solve = Status::not_initialized;
  std::int32_t nodes = 0;
  std::uint32_t narrowphase = 0;      // robot-vs-obstacle tests in the loop (the loop did work)
  std::uint32_t probe_ccd_calls = 0;  // libccd calls of the obstacle probes (box robot: > 0)
};

// Init (storage: the StaticPlanner's inline bytes, static), arm(), kIterations iterations,
// disarm().
template <template <int> class P, int Dim, class Arm, class Disarm>
Outcome plan(const World<Dim>& world, Arm&& arm, Disarm&& disarm) {
  static StaticPlanner<P, Dim, kMaxNodes> planner;
  Params params;
  params.max_nodes = kMaxNodes;
  params.seed = 7;
  Outcome out;
  out.init = planner.init(params, world, Vec<Dim>::Constant(5), Vec<Dim>::Constant(95));
  if (out.init != Status::ok) return out;
  arm();
  std::uint32_t narrowphase = 0;
  out.solve = solve_until(planner, [&](const auto& p) {
    narrowphase += p.last_iteration().narrowphase;
    return p.iterations() >= kIterations;
  });
  // Still armed: a motion into every obstacle, so that each obstacle kind's narrowphase (the
  // libccd ones included) runs inside the checked region even if the planner never needed it.
  CollisionStats stats;
  for (std::int32_t i = 0; i < world.obstacle_count(); ++i) {
    (void)world.motion_free(Vec<Dim>::Constant(5), world.obstacle(i).center, &stats);
  }
  disarm();
  out.probe_ccd_calls = stats.ccd_calls;
  out.nodes = planner.node_count();
  out.narrowphase = narrowphase;
  return out;
}

// Every planner on world; false at the first run that fails or does no work. report(name,
// outcome) is called for each run.
template <int Dim, class Arm, class Disarm, class Report>
bool every_planner(const World<Dim>& world, Arm&& arm, Disarm&& disarm, Report&& report) {
  const Outcome runs[4] = {
      plan<RrtStar, Dim>(world, arm, disarm), plan<BRrtStar, Dim>(world, arm, disarm),
      plan<IbRrtStar, Dim>(world, arm, disarm), plan<BiRrt, Dim>(world, arm, disarm)};
  const char* names[4] = {RrtStar<Dim>::kName, BRrtStar<Dim>::kName, IbRrtStar<Dim>::kName,
                          BiRrt<Dim>::kName};
  bool ok = true;
  for (int i = 0; i < 4; ++i) {
    report(names[i], runs[i]);
    const bool solved_or_not = runs[i].solve == Status::solved ||
                               runs[i].solve == Status::no_solution_yet ||
                               runs[i].solve == Status::node_budget_reached;
    ok = ok && runs[i].init == Status::ok && solved_or_not && runs[i].narrowphase > 0;
    // A box robot has no analytic path against oriented boxes, capsules and polytopes.
    if (world.robot().kind == RobotKind::box) ok = ok && runs[i].probe_ccd_calls > 0;
  }
  return ok;
}

// Every robot kind among every obstacle kind, every planner, 2D and 3D.
template <class Arm, class Disarm, class Report>
bool every_robot_every_planner(Arm&& arm, Disarm&& disarm, Report&& report) {
  bool ok = true;
  static MixedWorld<2> w2;
  static MixedWorld<3> w3;
  const Robot<2> robots2[3] = {Robot<2>::point(), Robot<2>::sphere(1), Robot<2>::box(Vec<2>(2, 1))};
  const Robot<3> robots3[3] = {Robot<3>::point(), Robot<3>::sphere(1),
                               Robot<3>::box(Vec<3>(2, 1, Scalar(1.5)))};
  for (const Robot<2>& r : robots2) {
    ok = ok && build_mixed_world<2>(w2, r) && every_planner<2>(w2, arm, disarm, report);
  }
  for (const Robot<3>& r : robots3) {
    ok = ok && build_mixed_world<3>(w3, r) && every_planner<3>(w3, arm, disarm, report);
  }
  return ok;
}

}  // namespace ibrrt::no_heap
