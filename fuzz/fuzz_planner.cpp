// ibrrt fuzz — the planners on fuzzed worlds, parameters, seeds and budgets.
//
// The input picks the dimension, the planner (RRT*, B-RRT*, IB-RRT*, BiRRT), the bounds (2^-12 to
// 2^12 units), a robot, up to 8 obstacles of every kind, start and goal, every Params field
// (bounded mode too), and an iteration count. Budgets are small (<= 96 nodes, <= 160 iterations)
// so one input runs in milliseconds. "Hostile" inputs pass raw bit patterns to the World and the
// Params, which must answer with a status.
//
// After every iteration: step() returns ok or node_budget_reached; check_invariants(true) (every
// edge collision-checked); the node count within the budget; the best cost never rises and never
// beats the straight line; and, once solved, the best path starts at the start, ends at the goal,
// its length is its cost, and every segment is in bounds and free by the independent twin
// (tests/support/twin.hpp: a double-precision clearance marched along the segment, none of lib/'s
// collision code), not only by World::motion_free, the code under test.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#include "fuzz_input.hpp"
#include "fuzz_world_input.hpp"
#include "ibrrt/ibrrt.hpp"
#include "support/twin.hpp"

namespace {

using namespace ibrrt;
using fuzz::Input;
using fuzz::print_vec;

constexpr std::int32_t kMaxNodes = 96;
constexpr std::int32_t kMaxNeighbours = 32;
constexpr int kMaxIterations = 160;
constexpr int kMaxObstacles = 8;

// One buffer big enough for any accepted Params here, plus room to test misalignment.
alignas(kStorageAlignment) std::byte g_storage[64 * 1024];

Params fuzz_params(Input& in, Scalar scale, bool hostile) {
  Params p;
  p.max_nodes = hostile ? in.range(-2, kMaxNodes) : in.range(kMinNodes, kMaxNodes);
  p.max_neighbours = hostile ? in.range(-1, kMaxNeighbours) : in.range(1, kMaxNeighbours);
  switch (in.byte() % 4) {
    case 0:
      p.gamma = 0;
      break;  // the default
    case 1:
      p.gamma = in.uniform(0, 4) * scale;
      break;
    case 2:
      p.gamma = in.power_of_two(-20, 20);
      break;
    default:
      p.gamma = hostile ? in.raw_float() : 0;
      break;
  }
  switch (in.byte() % 4) {
    case 0:
      p.max_edge_length = kInfinity;
      break;
    case 1:
      p.max_edge_length = in.uniform(0.001f, 1) * scale;
      break;
    case 2:
      p.max_edge_length = in.power_of_two(-24, 24);
      break;
    default:
      p.max_edge_length = hostile ? in.raw_float() : kInfinity;
      break;
  }
  switch (in.byte() % 3) {
    case 0:
      p.extend_step = 0;
      break;
    case 1:
      p.extend_step = in.uniform(0.001f, 1) * scale;
      break;
    default:
      p.extend_step = hostile ? in.raw_float() : 0;
      break;
  }
  const std::uint64_t seed_hi = in.u32();
  p.seed = (seed_hi << 32) | in.u32();
  p.sample_attempts = hostile ? in.range(-1, 9) : in.range(1, 8);
  if (in.flag()) {  // bounded mode: the defaults, or each cap fuzzed
    if (in.flag()) {
      p = bounded_params(p);
    } else {
      p.max_near_cells = in.flag() ? 0 : in.range(hostile ? 0 : 27, 300);
      p.max_query_visits = in.range(hostile ? -1 : 0, 200);
      p.max_nearest_cells = in.range(hostile ? -1 : 0, 300);
      p.propagation_budget = in.range(hostile ? -1 : 0, 300);
      p.max_unlink_steps = in.range(hostile ? -1 : 0, 80);
    }
  }
  // Added with pruning, recycling and path bias: from the input's last bytes (Input::tail), so
  // the older corpus inputs plan as they did, with these off unless their tail says otherwise.
  const std::uint8_t e0 = in.tail(0), e1 = in.tail(1), e2 = in.tail(2), e3 = in.tail(3);
  // Added with the motion-check cap, from a fourth tail byte: mostly off, else 1..16.
  if ((e3 & 0x80) != 0) p.max_motion_checks = 1 + (e3 & 15);
  p.prune = (e0 & 1) != 0;
  p.budget_policy = (e0 & 2) != 0 ? BudgetPolicy::recycle : BudgetPolicy::stop;
  p.sampling = (e0 & 4) != 0 ? Sampling::informed : Sampling::uniform;
  constexpr float kBias[4] = {0.0f, 0.25f, 0.5f, 1.0f};
  p.path_bias = kBias[(e0 >> 3) & 3];
  p.path_bias_radius = 0.125f * static_cast<float>(1 + (e0 >> 5));  // 0.125 .. 1
  p.prune_budget = 1 + e1 % 64;
  p.recycle_candidates = 1 + e2 % 16;
  // Added with path optimisation (on in tuned_params), from a fifth tail byte: on in half the
  // inputs, with a small work cap and a path scratch as short as 2 points (a tree path longer
  // than it is not taken over) or the default.
  const std::uint8_t e4 = in.tail(4);
  p.path_opt = (e4 & 1) != 0;
  p.path_opt_checks = 1 + ((e4 >> 1) & 7);
  p.path_opt_vertices = 1 + ((e4 >> 4) & 3);
  p.max_path_points = (e4 & 0x40) != 0 ? 2 + (e4 >> 7) * 6 : 1024;
  if (hostile && (e1 & 0x80) != 0) {  // out-of-range values that validate() must reject
    switch (e2 % 4) {
      case 0:
        p.prune_budget = 0;
        break;
      case 1:
        p.recycle_candidates = 0;
        break;
      case 2:
        p.path_bias = 1.5f;
        break;
      default:
        p.path_bias_radius = 0;
        break;
    }
  }
  return p;
}

// The twin of a polytope given as any Dim+1..8 points, which may be degenerate (coincident,
// collinear, coplanar): the twin's polytope clearance from brute force over the points.
//  - faces: every pair of points (2D) / every pair and every non-degenerate triple (3D). The
//    hull's boundary is a union of such segments (triangles), so from outside the least distance
//    to them is the distance to the hull; in 3D a pair is the triangle (i, j, j).
//  - normals/offsets: half-spaces n.x <= max_k n.v_k, which hold the hull whatever n is; the n
//    tried are every pair's perpendicular (2D), every triple's normal (3D: the facets), every
//    pair's direction crossed with an axis (3D: planes through a collinear hull), and the axes,
//    each both ways. They include the facets, so their intersection is the hull (a flat hull:
//    its plane or line), and max_i (n_i.p - offset_i) is minus the depth inside it.
//  - edges (3D, for the box robot's separating axes): every pair's direction.
template <int Dim>
test::Twin<Dim> polytope_twin(const Vec<Dim>* points, std::int32_t count) {
  test::Twin<Dim> t;
  t.kind = ShapeKind::polytope;
  for (std::int32_t i = 0; i < count; ++i) t.verts.push_back(test::to_d<Dim>(points[i]));
  const std::size_t n = t.verts.size();
  double size = 0;
  for (const auto& v : t.verts) size = std::max(size, (v - t.verts[0]).cwiseAbs().maxCoeff());
  const double tiny = 1e-12 * std::max(size, 1e-300);
  auto try_normal = [&t](test::Vd<Dim> dir) {
    const double len = dir.norm();
    if (!(len > 0) || !std::isfinite(len)) return;
    dir /= len;
    for (const double sign : {1.0, -1.0}) {
      const test::Vd<Dim> m = sign * dir;
      double off = -std::numeric_limits<double>::infinity();
      for (const auto& v : t.verts) off = std::max(off, m.dot(v));
      t.normals.push_back(m);
      t.offsets.push_back(off);
    }
  };
  for (int k = 0; k < Dim; ++k) try_normal(test::Vd<Dim>::Unit(k));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const test::Vd<Dim> d = t.verts[j] - t.verts[i];
      if constexpr (Dim == 2) {
        t.faces.push_back({static_cast<int>(i), static_cast<int>(j)});
        try_normal(test::Vd<2>(-d[1], d[0]));
      } else {
        t.faces.push_back({static_cast<int>(i), static_cast<int>(j), static_cast<int>(j)});
        if (d.norm() > tiny) {
          t.edges.push_back(d.normalized());
          for (int k = 0; k < 3; ++k) try_normal(d.cross(test::Vd<3>::Unit(k)));
        }
        for (std::size_t l = j + 1; l < n; ++l) {
          const test::Vd<3> normal = d.cross(t.verts[l] - t.verts[i]);
          if (normal.norm() > tiny * tiny) {
            t.faces.push_back({static_cast<int>(i), static_cast<int>(j), static_cast<int>(l)});
            try_normal(normal);
          }
        }
      }
    }
  }
  return t;
}

// The twins of the World's obstacles, built from the values the World holds: centre, half
// extents, rotation, radius, end points and a polytope's points are copies of what add_*() was
// given (a box's size halved, which is exact in binary). The collision decisions are the twin's.
template <int Dim>
std::vector<test::Twin<Dim>> twins_of(const World<Dim>& w) {
  std::vector<test::Twin<Dim>> out;
  for (std::int32_t i = 0; i < w.obstacle_count(); ++i) {
    const Obstacle<Dim>& o = w.obstacle(i);
    test::Twin<Dim> t;
    t.kind = o.kind;
    t.c = test::to_d<Dim>(o.center);
    switch (o.kind) {
      case ShapeKind::box:
      case ShapeKind::oriented_box:
        t.h = test::to_d<Dim>(o.half_extents);
        if (o.kind == ShapeKind::oriented_box) t.rot = o.rotation.template cast<double>();
        test::finish_box_twin<Dim>(t);
        break;
      case ShapeKind::sphere:
        t.r = static_cast<double>(o.radius);
        break;
      case ShapeKind::capsule:
        t.a = test::to_d<Dim>(o.a);
        t.b = test::to_d<Dim>(o.b);
        t.r = static_cast<double>(o.radius);
        break;
      case ShapeKind::polytope:
        t = polytope_twin<Dim>(w.vertex_pool() + o.first_vertex, o.vertex_count);
        break;
      case ShapeKind::cylinder:
        if constexpr (Dim == 3) {
          t = test::make_cylinder_twin(
              test::to_d<3>(o.center), o.rotation.col(2).template cast<double>(),
              2 * static_cast<double>(o.half_extents[2]), static_cast<double>(o.radius));
          break;
        }
        [[fallthrough]];
      default:
        // A shape kind added to the World needs its twin here (and in twin.hpp's clearance),
        // or its paths would go unchecked.
        FUZZ_CHECK(false, "obstacle %d: kind %d has no twin in fuzz_planner.cpp", i,
                   static_cast<int>(o.kind));
    }
    out.push_back(t);
  }
  return out;
}

// Touching within the band is not compared. It covers the float rounding of everything the
// World computes with: the bounds, the robot and every obstacle coordinate (hostile inputs put
// obstacles far beyond the bounds), as fuzz_motion's band covers its scale and offset.
template <int Dim>
double twin_band(const World<Dim>& w) {
  double extent = 0, magnitude = 0;
  auto see = [&magnitude](const Vec<Dim>& v) {
    magnitude = std::max(magnitude, test::to_d<Dim>(v).cwiseAbs().maxCoeff());
  };
  see(w.bounds().lo);
  see(w.bounds().hi);
  extent = test::to_d<Dim>(w.bounds().hi - w.bounds().lo).maxCoeff();
  see(w.robot().half_extents);
  magnitude = std::max(magnitude, static_cast<double>(w.robot().radius));
  for (std::int32_t i = 0; i < w.obstacle_count(); ++i) {
    const Obstacle<Dim>& o = w.obstacle(i);
    see(o.aabb.lo);
    see(o.aabb.hi);
  }
  return 1e-3 * extent + 1e-5 * magnitude;
}

template <int Dim>
double path_length(const Vec<Dim>* path, std::int32_t n) {
  double len = 0;
  for (std::int32_t i = 1; i < n; ++i) {
    len += (path[i].template cast<double>() - path[i - 1].template cast<double>()).norm();
  }
  return len;
}

// IBRRT_FUZZ_VERBOSE=1: the decoded case, for turning a finding into a reproducer.
template <int Dim>
void describe(const char* planner, const World<Dim>& w, const Vec<Dim>& start, const Vec<Dim>& goal,
              const Params& p) {
  std::fprintf(stderr, "%dD %s, robot kind %d radius %.9g\n", Dim, planner,
               static_cast<int>(w.robot().kind), static_cast<double>(w.robot().radius));
  print_vec<Dim>("robot half extents", w.robot().half_extents);
  print_vec<Dim>("bounds lo", w.bounds().lo);
  print_vec<Dim>("bounds hi", w.bounds().hi);
  for (std::int32_t i = 0; i < w.obstacle_count(); ++i) {
    const Obstacle<Dim>& o = w.obstacle(i);
    std::fprintf(stderr, "obstacle %d kind %d radius %.9g\n", i, static_cast<int>(o.kind),
                 static_cast<double>(o.radius));
    print_vec<Dim>("  center", o.center);
    print_vec<Dim>("  half extents", o.half_extents);
    print_vec<Dim>("  a", o.a);
    print_vec<Dim>("  b", o.b);
    for (std::int32_t v = 0; v < o.vertex_count; ++v)
      print_vec<Dim>("  vertex", w.vertex_pool()[o.first_vertex + v]);
  }
  print_vec<Dim>("start", start);
  print_vec<Dim>("goal", goal);
  std::fprintf(stderr,
               "params: max_nodes %d gamma %.9g max_neighbours %d max_edge_length %.9g "
               "extend_step %.9g seed %llu sample_attempts %d max_near_cells %d "
               "max_query_visits %d max_nearest_cells %d propagation_budget %d "
               "max_unlink_steps %d max_motion_checks %d\n",
               p.max_nodes, static_cast<double>(p.gamma), p.max_neighbours,
               static_cast<double>(p.max_edge_length), static_cast<double>(p.extend_step),
               static_cast<unsigned long long>(p.seed), p.sample_attempts, p.max_near_cells,
               p.max_query_visits, p.max_nearest_cells, p.propagation_budget, p.max_unlink_steps,
               p.max_motion_checks);
}

template <template <int> class P, int Dim>
void run(Input& in, const World<Dim>& world, const Vec<Dim>& start, const Vec<Dim>& goal,
         const Params& params) {
  P<Dim> planner;  // fresh each input (its storage is g_storage)
  const std::size_t need = P<Dim>::bytes_required(params);
  // Mostly the exact size; sometimes one byte short or a misaligned buffer.
  const int storage_mode = in.byte() % 16;
  std::byte* buffer = g_storage;
  std::size_t bytes = need;
  if (storage_mode == 1 && need > 0) bytes = need - 1;
  if (storage_mode == 2) buffer = g_storage + 8;
  const bool fits = need <= sizeof(g_storage) - 16;
  if (!fits) bytes = 0;

  if (std::getenv("IBRRT_FUZZ_VERBOSE") != nullptr)
    describe<Dim>(P<Dim>::kName, world, start, goal, params);
  const Status s = planner.init(params, world, start, goal, buffer, bytes);
  const bool params_ok = validate(params) == Status::ok;
  if (s != Status::ok) {
    FUZZ_CHECK(!planner.initialized(), "init failed (%s) but initialized()", to_string(s));
    FUZZ_CHECK(planner.step() == Status::not_initialized, "step after a failed init");
    FUZZ_CHECK(solve(planner, 3) == Status::not_initialized, "solve after a failed init");
    FUZZ_CHECK(s != Status::invalid_argument || !params_ok, "invalid_argument for valid params");
    FUZZ_CHECK(s != Status::invalid_start || !world.state_free(start), "invalid_start but free");
    FUZZ_CHECK(s != Status::invalid_goal || !world.state_free(goal), "invalid_goal but free");
    FUZZ_CHECK(s == Status::invalid_argument || s == Status::invalid_start ||
                   s == Status::invalid_goal || s == Status::storage_too_small ||
                   s == Status::storage_misaligned,
               "init returned %s", to_string(s));
    return;
  }
  FUZZ_CHECK(params_ok, "init accepted params that validate() rejects");
  FUZZ_CHECK(world.state_free(start) && world.state_free(goal), "init accepted a blocked query");
  FUZZ_CHECK(storage_mode != 1 && storage_mode != 2, "init accepted bad storage (mode %d)",
             storage_mode);

  const int iterations = in.range(1, kMaxIterations);
  const double straight = (goal.template cast<double>() - start.template cast<double>()).norm();
  const std::vector<test::Twin<Dim>> twins = twins_of<Dim>(world);
  const double band = twin_band<Dim>(world);
  // Segments the twin has passed (a best path changes rarely; each segment is marched once).
  std::vector<std::array<Vec<Dim>, 2>> twin_checked;
  Scalar previous = planner.best_cost();
  // (An optimised path may have more points than the trees have nodes: up to max_path_points.)
  constexpr std::int32_t kPathRoom = kMaxNodes + 2 + kMaxPathPoints;
  static Vec<Dim> path[kPathRoom];
  for (int it = 0; it < iterations; ++it) {
    const std::int32_t before = planner.node_count();
    const Status st = planner.step();
    FUZZ_CHECK(st == Status::ok || st == Status::node_budget_reached, "iteration %d: step %s", it,
               to_string(st));
    if (st == Status::node_budget_reached) {
      FUZZ_CHECK(planner.budget_full(), "node_budget_reached with room left");
      FUZZ_CHECK(planner.node_count() == before, "a full planner inserted");
    }
    const InvariantReport rep = planner.check_invariants(true);
    FUZZ_CHECK(rep.status == Status::ok, "iteration %d: invariant '%s' at node %d", it, rep.what,
               rep.node);
    FUZZ_CHECK(planner.node_count() <= params.max_nodes, "node count %d > budget %d",
               planner.node_count(), params.max_nodes);
    const Scalar cost = planner.best_cost();
    FUZZ_CHECK(cost <= previous, "iteration %d: best cost rose from %.9g to %.9g", it,
               static_cast<double>(previous), static_cast<double>(cost));
    previous = cost;
    if (!planner.has_solution()) {
      FUZZ_CHECK(cost == kInfinity, "a cost without a solution");
      std::int32_t n = -1;
      FUZZ_CHECK(planner.best_path(path, kPathRoom, &n) == Status::no_solution_yet && n == 0,
                 "best_path without a solution");
      continue;
    }
    FUZZ_CHECK(
        planner.first_solution_cost() >= cost,
        "iteration %d: first solution cost %.9g below the best %.9g (first at iteration %lld)", it,
        static_cast<double>(planner.first_solution_cost()), static_cast<double>(cost),
        static_cast<long long>(planner.first_solution_iteration()));
    const std::int32_t size = planner.best_path_size();
    const std::int32_t most = params.path_opt && params.max_path_points > planner.node_count()
                                  ? params.max_path_points
                                  : planner.node_count();
    FUZZ_CHECK(size >= 2 && size <= most, "path size %d", size);
    std::int32_t n = -1;
    FUZZ_CHECK(planner.best_path(path, size - 1, &n) == Status::buffer_too_small,
               "best_path into a short buffer");
    FUZZ_CHECK(planner.best_path(path, kPathRoom, &n) == Status::ok && n == size,
               "best_path: %d of %d", n, size);
    FUZZ_CHECK(path[0] == start, "the path does not start at the start");
    FUZZ_CHECK(path[n - 1] == goal, "the path does not end at the goal");
    for (std::int32_t i = 1; i < n; ++i) {
      FUZZ_CHECK(world.motion_free(path[i - 1], path[i]), "path segment %d in collision", i);
      const std::array<Vec<Dim>, 2> seg = {path[i - 1], path[i]};
      if (std::find(twin_checked.begin(), twin_checked.end(), seg) != twin_checked.end()) continue;
      for (int k = 0; k < Dim; ++k) {
        FUZZ_CHECK(seg[0][k] >= world.bounds().lo[k] && seg[0][k] <= world.bounds().hi[k] &&
                       seg[1][k] >= world.bounds().lo[k] && seg[1][k] <= world.bounds().hi[k],
                   "iteration %d: path segment %d leaves the bounds on axis %d", it, i, k);
      }
      // Free or unsure (within the band of touching, or a march that ran out) passes; a segment
      // the twin finds overlapping an obstacle by more than the band is a finding.
      const test::Verdict v =
          test::classify_motion<Dim>(world.robot(), twins, seg[0], seg[1], band, 20000);
      FUZZ_CHECK(v != test::Verdict::hit,
                 "iteration %d: path segment %d in collision by the twin (band %.9g)", it, i, band);
      twin_checked.push_back(seg);
    }
    const double len = path_length<Dim>(path, n);
    const double c = static_cast<double>(cost);
    FUZZ_CHECK(std::abs(len - c) <= 1e-4 * (len + 1e-30) + 1e-30, "cost %.9g, length %.9g", c, len);
    FUZZ_CHECK(c >= straight * (1 - 1e-5), "cost %.9g below the straight line %.9g", c, straight);
  }
}

template <int Dim>
void fuzz_world_and_plan(Input& in) {
  const bool hostile = in.byte() % 8 == 0;
  const float scale = in.power_of_two(-12, 12);
  Aabb<Dim> bounds;
  bounds.lo = fuzz::uniform_vec<Dim>(in, -4, 4) * scale;
  bounds.hi = bounds.lo + fuzz::uniform_vec<Dim>(in, 0.001f, 2) * scale;
  if (hostile && in.flag()) bounds.hi = fuzz::raw_vec<Dim>(in);
  const Robot<Dim> robot = fuzz::robot<Dim>(in, scale, hostile);
  constexpr std::int32_t kMaxVertices = kMaxObstacles * 8;
  alignas(kStorageAlignment) static std::byte
      storage[World<Dim>::bytes_required(kMaxObstacles, kMaxVertices)];
  World<Dim> world;  // fresh each input, over static storage
  const Status ws =
      world.init(bounds, robot, storage, sizeof(storage), kMaxObstacles, kMaxVertices);
  if (ws != Status::ok) {
    FUZZ_CHECK(ws == Status::invalid_argument, "World::init returned %s", to_string(ws));
    return;
  }
  const int obstacles = in.range(0, kMaxObstacles + (hostile ? 1 : 0));
  for (int i = 0; i < obstacles; ++i) {
    const Status s = fuzz::add_obstacle<Dim>(in, world, bounds, scale, hostile);
    FUZZ_CHECK(s == Status::ok || s == Status::invalid_argument ||
                   (s == Status::capacity_exceeded && i >= kMaxObstacles),
               "add obstacle %d: %s", i, to_string(s));
  }
  FUZZ_CHECK(world.finalize() == Status::ok, "finalize failed");
  const Vec<Dim> start = fuzz::point_in<Dim>(in, bounds);
  const Vec<Dim> goal = in.byte() % 16 == 0 ? start : fuzz::point_in<Dim>(in, bounds);
  const Params params = fuzz_params(in, (bounds.hi - bounds.lo).maxCoeff(), hostile);
  switch (in.byte() % 4) {
    case 0:
      run<RrtStar, Dim>(in, world, start, goal, params);
      break;
    case 1:
      run<BRrtStar, Dim>(in, world, start, goal, params);
      break;
    case 2:
      run<IbRrtStar, Dim>(in, world, start, goal, params);
      break;
    default:
      run<BiRrt, Dim>(in, world, start, goal, params);
      break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  if (in.flag()) {
    fuzz_world_and_plan<3>(in);
  } else {
    fuzz_world_and_plan<2>(in);
  }
  return 0;
}
