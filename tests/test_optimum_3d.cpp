// The exact 3D optimum (ports/host optimum_3d): the convex portal problem on hand cases with
// known answers and against a brute-force twin (a dense grid of crossing points, solved by
// dynamic programming: an upper bound, and with the grid's resolution a lower bound), the
// wall-and-hole decomposition against an independent method (3D extrusions of 2D mazes, whose
// optimum the 2D visibility graph gives, with a point and with a box robot), and its refusals.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "optimum/optimum_3d.hpp"
#include "optimum/visibility_graph.hpp"
#include "scene/scene.hpp"
#include "scene/world_builder.hpp"

using ibrrt::host::Box3;
using ibrrt::host::exact_optimum;
using ibrrt::host::ExactOptimum;
using ibrrt::host::optimal_path_3d;
using ibrrt::host::optimum_bracket;
using ibrrt::host::OptimumBracket;
using ibrrt::host::Point3;
using ibrrt::host::PortalPath;
using ibrrt::host::SceneDesc;
using ibrrt::host::SceneError;
using ibrrt::host::SceneLines;
using ibrrt::host::ShapeDesc;
using ibrrt::host::shortest_portal_path;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double dist(const Point3& a, const Point3& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

// A face across x at x = at: y in [y0, y1], z in [z0, z1].
Box3 face_x(double at, double y0, double y1, double z0, double z1) {
  return Box3{{at, y0, z0}, {at, y1, z1}};
}

void check_certified(const PortalPath& r) {
  CHECK(r.lower <= r.cost);
  CHECK(r.cost - r.lower <= 1e-9 * r.cost);
  CHECK_FALSE(r.cut_off);
}

// The polyline's own length (r.cost must be exactly that) and that every point is in its portal.
void check_feasible(const PortalPath& r, const Point3& s, const Point3& g,
                    const std::vector<Box3>& portals) {
  REQUIRE(r.points.size() == portals.size() + 2);
  CHECK(r.points.front() == s);
  CHECK(r.points.back() == g);
  double len = 0;
  for (std::size_t i = 0; i + 1 < r.points.size(); ++i) len += dist(r.points[i], r.points[i + 1]);
  CHECK(std::abs(len - r.cost) <= 1e-12 * len);
  for (std::size_t i = 0; i < portals.size(); ++i) {
    for (std::size_t c = 0; c < 3; ++c) {
      CHECK(r.points[i + 1][c] >= portals[i].lo[c]);
      CHECK(r.points[i + 1][c] <= portals[i].hi[c]);
    }
  }
}

SceneDesc box_world_3d(const double lo[3], const double hi[3], const Point3& s, const Point3& g) {
  SceneDesc d;
  d.dim = 3;
  d.name = "test";
  for (int i = 0; i < 3; ++i) {
    d.lo[i] = lo[i];
    d.hi[i] = hi[i];
    d.start[i] = s[static_cast<std::size_t>(i)];
    d.goal[i] = g[static_cast<std::size_t>(i)];
  }
  return d;
}

void add_box(SceneDesc& d, const double lo[3], const double hi[3], int line) {
  ShapeDesc b;
  b.kind = ShapeDesc::Kind::box;
  b.line = line;
  for (int i = 0; i < 3; ++i) {
    b.center[i] = (lo[i] + hi[i]) / 2;
    b.size[i] = hi[i] - lo[i];
  }
  d.obstacles.push_back(b);
}

// A wall across x at [x0, x1] filling y, z in [0, w] except the given holes (y0, y1, z0, z1),
// as boxes on the grid of the hole edges.
void add_wall_x(SceneDesc& d, double x0, double x1, double w,
                const std::vector<std::array<double, 4>>& holes, int& line) {
  std::vector<double> ys = {0, w}, zs = {0, w};
  for (const auto& h : holes) {
    ys.insert(ys.end(), {h[0], h[1]});
    zs.insert(zs.end(), {h[2], h[3]});
  }
  std::sort(ys.begin(), ys.end());
  std::sort(zs.begin(), zs.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  zs.erase(std::unique(zs.begin(), zs.end()), zs.end());
  for (std::size_t i = 0; i + 1 < ys.size(); ++i) {
    for (std::size_t j = 0; j + 1 < zs.size(); ++j) {
      const double cy = (ys[i] + ys[i + 1]) / 2, cz = (zs[j] + zs[j + 1]) / 2;
      bool in_hole = false;
      for (const auto& h : holes)
        in_hole = in_hole || (h[0] < cy && cy < h[1] && h[2] < cz && cz < h[3]);
      if (in_hole) continue;
      const double lo[3] = {x0, ys[i], zs[j]}, hi[3] = {x1, ys[i + 1], zs[j + 1]};
      add_box(d, lo, hi, ++line);
    }
  }
}

}  // namespace

TEST_CASE("portal path: hand cases with known answers") {
  const Point3 s = {0, 0, 0}, g = {10, 0, 0};
  SUBCASE("no portal: the straight segment") {
    const PortalPath r = shortest_portal_path(s, g, {});
    CHECK(r.cost == doctest::Approx(10).epsilon(1e-15));
    CHECK(r.points.size() == 2);
  }
  SUBCASE("one thin hole off the axis: two segments through its nearest corner") {
    const std::vector<Box3> p = {face_x(5, 3, 4, -1, 1)};
    const PortalPath r = shortest_portal_path(s, g, p);
    check_certified(r);
    check_feasible(r, s, g, p);
    CHECK(r.cost == doctest::Approx(2 * std::sqrt(25.0 + 9.0)).epsilon(1e-12));
    CHECK(r.points[1][1] == doctest::Approx(3).epsilon(1e-9));
    CHECK(std::abs(r.points[1][2]) <= 1e-9);
  }
  SUBCASE("a thick wall with an off-axis tunnel: in, straight through, out") {
    const std::vector<Box3> p = {face_x(4, 3, 4, -1, 1), face_x(6, 3, 4, -1, 1)};
    const PortalPath r = shortest_portal_path(s, g, p);
    check_certified(r);
    check_feasible(r, s, g, p);
    CHECK(r.cost == doctest::Approx(2 * 5.0 + 2).epsilon(1e-12));
  }
  SUBCASE("two walls with aligned holes: the straight line") {
    const std::vector<Box3> p = {face_x(3, -1, 1, -1, 1), face_x(7, -0.5, 2, -3, 0.5)};
    const PortalPath r = shortest_portal_path(s, g, p);
    check_certified(r);
    CHECK(r.cost == doctest::Approx(10).epsilon(1e-12));
  }
  SUBCASE("holes diagonally off: the unfolded straight line") {
    // Hole corners at (y, z) = (2, 2) and (4, 4) on planes x = 2.5 and x = 5 of a path to
    // (10, 8, 8): the straight line from the start to the goal already passes (2, 2) and (4, 4).
    const Point3 goal = {10, 8, 8};
    const std::vector<Box3> p = {face_x(2.5, 2, 9, 2, 9), face_x(5, 4, 9, 4, 9)};
    const PortalPath r = shortest_portal_path(s, goal, p);
    check_certified(r);
    CHECK(r.cost == doctest::Approx(dist(s, goal)).epsilon(1e-12));
  }
  SUBCASE("touching portals: the path turns a corner through their common edge") {
    // Out of the face x = 5 (y <= 5) into the face y = 5 (x >= 5): they share the edge
    // x = y = 5; from (0, 2) to (8, 10) the shortest way passes the corner (5, 5), where the
    // segment between the two portal points has zero length.
    const Point3 a = {0, 2, 5}, b = {8, 10, 5};
    const std::vector<Box3> p = {Box3{{5, 0, 0}, {5, 5, 10}}, Box3{{5, 5, 0}, {10, 5, 10}}};
    const PortalPath r = shortest_portal_path(a, b, p);
    check_certified(r);
    check_feasible(r, a, b, p);
    CHECK(r.cost == doctest::Approx(2 * std::sqrt(34.0)).epsilon(1e-12));
  }
  SUBCASE("a cutoff below the answer stops early") {
    const std::vector<Box3> p = {face_x(5, 3, 4, -1, 1)};
    const PortalPath r = shortest_portal_path(s, g, p, 1e-12, 10.5);
    CHECK(r.cut_off);
    CHECK(r.lower > 10.5);
    CHECK(r.lower <= 2 * std::sqrt(34.0) + 1e-9);
  }
}

namespace {

// Brute force over walls across x: each hole face sampled on an n x n grid; dynamic
// programming over the walls gives the shortest sampled polyline (an upper bound of the
// optimum), and each sample is within half a grid diagonal r of any point of its face, so the
// optimum is at least that minus 2 r per crossing (each point is in two 1-Lipschitz segments).
struct WallSpec {
  double x;
  std::vector<std::array<double, 4>> holes;  // y0, y1, z0, z1
};

struct Brute {
  double upper, lower;
};

Brute brute_force(const Point3& s, const Point3& g, const std::vector<WallSpec>& walls, int n) {
  std::vector<Point3> prev = {s};
  std::vector<double> cost = {0};
  double slack = 0;
  for (const WallSpec& w : walls) {
    std::vector<Point3> next;
    double r = 0;
    for (const auto& h : w.holes) {
      const double dy = (h[1] - h[0]) / (n - 1), dz = (h[3] - h[2]) / (n - 1);
      r = std::max(r, 0.5 * std::hypot(dy, dz));
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) next.push_back({w.x, h[0] + i * dy, h[2] + j * dz});
      }
    }
    slack += 2 * r;
    std::vector<double> c(next.size(), kInf);
    for (std::size_t a = 0; a < next.size(); ++a) {
      for (std::size_t b = 0; b < prev.size(); ++b) {
        c[a] = std::min(c[a], cost[b] + dist(prev[b], next[a]));
      }
    }
    prev = std::move(next);
    cost = std::move(c);
  }
  double best = kInf;
  for (std::size_t b = 0; b < prev.size(); ++b) best = std::min(best, cost[b] + dist(prev[b], g));
  return {best, best - slack};
}

// The solver over every combination of one hole per wall.
double solver_min(const Point3& s, const Point3& g, const std::vector<WallSpec>& walls) {
  std::vector<std::size_t> pick(walls.size(), 0);
  double best = kInf;
  while (true) {
    std::vector<Box3> portals;
    for (std::size_t i = 0; i < walls.size(); ++i) {
      const auto& h = walls[i].holes[pick[i]];
      portals.push_back(face_x(walls[i].x, h[0], h[1], h[2], h[3]));
    }
    const PortalPath r = shortest_portal_path(s, g, portals);
    check_certified(r);
    check_feasible(r, s, g, portals);
    best = std::min(best, r.cost);
    std::size_t i = 0;
    while (i < walls.size() && ++pick[i] == walls[i].holes.size()) pick[i++] = 0;
    if (i == walls.size()) break;
  }
  return best;
}

}  // namespace

TEST_CASE("portal path: random thin walls against a brute-force grid") {
  std::mt19937 rng(20240605);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 40; ++trial) {
    const int nwalls = 1 + trial % 3;
    std::vector<WallSpec> walls;
    for (int w = 0; w < nwalls; ++w) {
      WallSpec spec;
      spec.x = 10.0 * (w + 1) / (nwalls + 1) + (u(rng) - 0.5);
      const int nholes = 1 + static_cast<int>(u(rng) * 2);
      for (int h = 0; h < nholes; ++h) {
        const double y0 = 10 * u(rng) - 5, z0 = 10 * u(rng) - 5;
        spec.holes.push_back({y0, y0 + 0.2 + 3 * u(rng), z0, z0 + 0.2 + 3 * u(rng)});
      }
      walls.push_back(spec);
    }
    const Point3 s = {0, 6 * u(rng) - 3, 6 * u(rng) - 3};
    const Point3 g = {10, 6 * u(rng) - 3, 6 * u(rng) - 3};
    CAPTURE(trial);
    const double exact = solver_min(s, g, walls);
    const Brute b = brute_force(s, g, walls, nwalls == 3 ? 12 : 24);
    CHECK(exact >= dist(s, g) - 1e-12);  // the straight line is a lower bound
    CHECK(exact <= b.upper + 1e-9);      // no sampled polyline is shorter
    CHECK(exact >= b.lower - 1e-9);
    CHECK(exact >= b.upper - 0.2 * (b.upper - b.lower) - 1e-9);  // and the grid comes close
  }
}

TEST_CASE("wall-and-hole scenes: walls of boxes give what the portal solver gives") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  const double lo[3] = {0, 0, 0}, hi[3] = {40, 20, 20};
  for (int trial = 0; trial < 15; ++trial) {
    CAPTURE(trial);
    const Point3 s = {2, 2 + 16 * u(rng), 2 + 16 * u(rng)},
                 g = {38, 2 + 16 * u(rng), 2 + 16 * u(rng)};
    SceneDesc d = box_world_3d(lo, hi, s, g);
    std::vector<WallSpec> walls;
    int line = 0;
    for (int w = 0; w < 3; ++w) {
      WallSpec spec;
      spec.x = 10.0 * (w + 1);
      // Two holes in the left and right halves of the wall, so they never meet.
      for (int h = 0; h < 2; ++h) {
        const double y0 = 1 + 10 * h + 5 * u(rng), z0 = 1 + 14 * u(rng);
        spec.holes.push_back({y0, y0 + 1 + 3 * u(rng), z0, z0 + 1 + 4 * u(rng)});
      }
      add_wall_x(d, spec.x - 1, spec.x + 1, 20, spec.holes, line);
      walls.push_back(spec);
    }
    ExactOptimum opt;
    SceneError err;
    REQUIRE_MESSAGE(optimal_path_3d(d, SceneLines{}, opt, err), err.to_string());
    CHECK(opt.walls == 3);
    CHECK(opt.holes == 6);
    CHECK(opt.channels == 8);
    // The same walls as pairs of faces (thick walls: in at x - 1, out at x + 1).
    double best = kInf;
    for (int pick = 0; pick < 8; ++pick) {
      std::vector<Box3> portals;
      for (int w = 0; w < 3; ++w) {
        const auto& h =
            walls[static_cast<std::size_t>(w)].holes[static_cast<std::size_t>((pick >> w) & 1)];
        portals.push_back(face_x(walls[static_cast<std::size_t>(w)].x - 1, h[0], h[1], h[2], h[3]));
        portals.push_back(face_x(walls[static_cast<std::size_t>(w)].x + 1, h[0], h[1], h[2], h[3]));
      }
      best = std::min(best, shortest_portal_path(s, g, portals).cost);
    }
    CHECK(opt.cost == doctest::Approx(best).epsilon(1e-12));
    CHECK(opt.cost - opt.lower <= 1e-9 * opt.cost);
  }
}

namespace {

// A 2D maze by recursive division: cells of side c, walls t thick on the grid lines with one
// door (a whole cell, less the walls) per wall and sometimes a second one (loops). Boxes as
// (x0, y0, x1, y1).
void divide(int x0, int y0, int x1, int y1, int n, double c, double t, std::mt19937& rng,
            std::vector<std::array<double, 4>>& boxes) {
  const int w = x1 - x0, h = y1 - y0;
  if (w < 2 && h < 2) return;
  const bool across_y = h > w || (h == w && rng() % 2 == 0);  // a wall at y = const
  auto edge_lo = [&](int k) { return k * c + (k > 0 ? t / 2 : 0); };
  auto edge_hi = [&](int k) { return k * c - (k < n ? t / 2 : 0); };
  const int lo = across_y ? y0 : x0, hi = across_y ? y1 : x1;
  const int along_lo = across_y ? x0 : y0, along_hi = across_y ? x1 : y1;
  const int m = lo + 1 + static_cast<int>(rng() % static_cast<unsigned>(hi - lo - 1));
  std::vector<int> doors = {along_lo +
                            static_cast<int>(rng() % static_cast<unsigned>(along_hi - along_lo))};
  if (rng() % 3 == 0)
    doors.push_back(along_lo +
                    static_cast<int>(rng() % static_cast<unsigned>(along_hi - along_lo)));
  std::sort(doors.begin(), doors.end());
  doors.erase(std::unique(doors.begin(), doors.end()), doors.end());
  double from = edge_lo(along_lo);
  for (const int d : doors) {
    const double to = edge_lo(d);
    if (to > from) {
      if (across_y)
        boxes.push_back({from, m * c - t / 2, to, m * c + t / 2});
      else
        boxes.push_back({m * c - t / 2, from, m * c + t / 2, to});
    }
    from = edge_hi(d + 1);
  }
  const double end = edge_hi(along_hi);
  if (end > from) {
    if (across_y)
      boxes.push_back({from, m * c - t / 2, end, m * c + t / 2});
    else
      boxes.push_back({m * c - t / 2, from, m * c + t / 2, end});
  }
  if (across_y) {
    divide(x0, y0, x1, m, n, c, t, rng, boxes);
    divide(x0, m, x1, y1, n, c, t, rng, boxes);
  } else {
    divide(x0, y0, m, y1, n, c, t, rng, boxes);
    divide(m, y0, x1, y1, n, c, t, rng, boxes);
  }
}

}  // namespace

TEST_CASE("wall-and-hole scenes: 3D extrusions of 2D mazes agree with the visibility graph") {
  // Walls of a 2D maze extruded along z, start and goal at mid height: the 3D optimum stays in
  // that plane, so it is the 2D one, which the visibility graph computes by another method.
  // Doors span whole cells, so consecutive doors touch at corners (zero-length segments).
  for (int seed = 1; seed <= 8; ++seed) {
    CAPTURE(seed);
    std::mt19937 rng(static_cast<unsigned>(seed));
    const int n = 6;
    const double c = 5, t = 0.8, z = 6;
    std::vector<std::array<double, 4>> boxes;
    divide(0, 0, n, n, n, c, t, rng, boxes);
    const bool box_robot = seed % 2 == 0;
    SceneDesc d2, d3;
    d2.dim = 2;
    d2.name = d3.name = "maze";
    d2.hi[0] = d2.hi[1] = n * c;
    d2.start[0] = d2.start[1] = c / 2;
    d2.goal[0] = d2.goal[1] = n * c - c / 2;
    const double lo3[3] = {0, 0, 0}, hi3[3] = {n * c, n * c, z};
    d3 = box_world_3d(lo3, hi3, {c / 2, c / 2, z / 2}, {n * c - c / 2, n * c - c / 2, z / 2});
    if (box_robot) {
      d2.robot = d3.robot = SceneDesc::RobotKind::box;
      d2.robot_size[0] = d3.robot_size[0] = 0.5 + 0.2 * seed;
      d2.robot_size[1] = d3.robot_size[1] = 0.4 + 0.1 * seed;
      d3.robot_size[2] = 1;
    }
    int line = 0;
    for (const auto& b : boxes) {
      ShapeDesc s;
      s.kind = ShapeDesc::Kind::box;
      s.line = ++line;
      s.center[0] = (b[0] + b[2]) / 2;
      s.center[1] = (b[1] + b[3]) / 2;
      s.size[0] = b[2] - b[0];
      s.size[1] = b[3] - b[1];
      d2.obstacles.push_back(s);
      s.center[2] = z / 2;
      s.size[2] = z;
      d3.obstacles.push_back(s);
    }
    ExactOptimum o2, o3;
    SceneError err;
    REQUIRE_MESSAGE(exact_optimum(d2, SceneLines{}, o2, err), err.to_string());
    REQUIRE_MESSAGE(exact_optimum(d3, SceneLines{}, o3, err), err.to_string());
    REQUIRE(std::isfinite(o2.cost));
    CHECK(o3.cost == doctest::Approx(o2.cost).epsilon(1e-9));
    for (const Point3& p : o3.path) CHECK(p[2] == doctest::Approx(z / 2).epsilon(1e-9));
  }
}

TEST_CASE("wall-and-hole scenes: refusals name the line at fault") {
  const double lo[3] = {0, 0, 0}, hi[3] = {20, 10, 10};
  SceneDesc d = box_world_3d(lo, hi, {2, 5, 5}, {18, 5, 5});
  int line = 10;
  add_wall_x(d, 9, 11, 10, {{{1, 3, 1, 3}}}, line);  // lines 11..
  SceneLines lines;
  lines.robot = 4;
  lines.start = 5;
  ExactOptimum opt;
  SceneError err;
  REQUIRE(optimal_path_3d(d, lines, opt, err));
  // In at the hole's corner (9, 3, 3), out at (11, 3, 3).
  CHECK(opt.cost == doctest::Approx(2 * std::sqrt(57.0) + 2).epsilon(1e-12));

  SUBCASE("a sphere robot") {
    d.robot = SceneDesc::RobotKind::sphere;
    d.robot_radius = 0.5;
    CHECK_FALSE(optimal_path_3d(d, lines, opt, err));
    CHECK(err.line == 4);
    // ... which the bracket still encloses: inscribed and circumscribed cubes.
    OptimumBracket b;
    REQUIRE(optimum_bracket(d, lines, 16, b, err));
    CHECK(b.lower < b.upper);
  }
  SUBCASE("a sphere obstacle") {
    ShapeDesc s;
    s.kind = ShapeDesc::Kind::sphere;
    s.radius = 1;
    s.center[0] = 15;
    s.line = 30;
    d.obstacles.push_back(s);
    CHECK_FALSE(optimal_path_3d(d, lines, opt, err));
    CHECK(err.line == 30);
  }
  SUBCASE("a loose box across the path") {
    const double blo[3] = {4, 2, 2}, bhi[3] = {6, 4.5, 4.5};
    add_box(d, blo, bhi, 40);
    CHECK_FALSE(optimal_path_3d(d, lines, opt, err));
    CHECK(err.line == 40);
  }
  SUBCASE("a loose box off the path changes nothing") {
    const double blo[3] = {4, 6, 6}, bhi[3] = {6, 9, 9};
    add_box(d, blo, bhi, 40);
    ExactOptimum again;
    REQUIRE(optimal_path_3d(d, lines, again, err));
    CHECK(again.cost == doctest::Approx(opt.cost).epsilon(1e-12));
  }
  SUBCASE("the start inside a wall's hole") {
    d.start[0] = 10;
    d.start[1] = d.start[2] = 2;
    CHECK_FALSE(optimal_path_3d(d, lines, opt, err));
    CHECK(err.line == 5);
  }
  SUBCASE("a wall that closes the way: no path") {
    SceneDesc closed = box_world_3d(lo, hi, {2, 5, 5}, {18, 5, 5});
    const double wlo[3] = {9, 0, 0}, whi[3] = {11, 10, 10};
    add_box(closed, wlo, whi, 50);
    REQUIRE(optimal_path_3d(closed, lines, opt, err));
    CHECK(opt.cost == kInf);
  }
}
