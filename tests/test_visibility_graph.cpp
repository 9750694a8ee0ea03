// The exact 2D optimum (ports/host visibility_graph): known answers, the closed-union rules (a
// seam between two boxes is a wall, a diagonal touch shuts the gap), and a brute-force twin on
// random worlds: a dense roadmap whose edges keep strictly clear of every closed obstacle, so
// its shortest path is an upper bound that must be at least the exact value and close to it.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <queue>
#include <random>
#include <stdexcept>
#include <vector>

#include "optimum/visibility_graph.hpp"
#include "scene/scene.hpp"

using ibrrt::host::optimal_cost_2d;
using ibrrt::host::optimal_path_2d;
using ibrrt::host::Point2;
using ibrrt::host::SceneDesc;
using ibrrt::host::ShapeDesc;
using ibrrt::host::VisibilityGraph2d;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

SceneDesc world(double x0, double y0, double x1, double y1, Point2 start, Point2 goal) {
  SceneDesc s;
  s.dim = 2;
  s.lo[0] = x0;
  s.lo[1] = y0;
  s.hi[0] = x1;
  s.hi[1] = y1;
  s.start[0] = start.x;
  s.start[1] = start.y;
  s.goal[0] = goal.x;
  s.goal[1] = goal.y;
  return s;
}

void add_box(SceneDesc& s, double cx, double cy, double sx, double sy) {
  ShapeDesc b;
  b.kind = ShapeDesc::Kind::box;
  b.center[0] = cx;
  b.center[1] = cy;
  b.size[0] = sx;
  b.size[1] = sy;
  s.obstacles.push_back(b);
}

// Axis-aligned box from its corners.
void add_rect(SceneDesc& s, double x0, double y0, double x1, double y1) {
  add_box(s, (x0 + x1) / 2, (y0 + y1) / 2, x1 - x0, y1 - y0);
}

void add_obox(SceneDesc& s, double cx, double cy, double sx, double sy, double angle) {
  ShapeDesc b;
  b.kind = ShapeDesc::Kind::oriented_box;
  b.center[0] = cx;
  b.center[1] = cy;
  b.size[0] = sx;
  b.size[1] = sy;
  const double c = std::cos(angle), n = std::sin(angle);
  const double r[9] = {c, -n, 0, n, c, 0, 0, 0, 1};
  std::copy(r, r + 9, b.rotation);
  s.obstacles.push_back(b);
}

SceneDesc cluttered_a() {
  SceneDesc s = world(-100, -100, 100, 100, {-15, -60}, {25, -75});
  const double boxes[11][4] = {{31, -67.5, 2, 27}, {10, -80, 43, 2}, {10, -55, 43, 2},
                               {20, -65, 3, 10},   {20, -75, 3, 10}, {10, -60, 3, 10},
                               {10, -70, 3, 10},   {0, -65, 3, 10},  {0, -75, 3, 10},
                               {-10, -60, 3, 10},  {-10, -70, 3, 10}};
  for (const auto& b : boxes) add_box(s, b[0], b[1], b[2], b[3]);
  return s;
}

// ---- The brute-force twin: its own geometry, nothing shared with visibility_graph.cpp. ----

struct Convex {
  std::vector<Point2> p;  // counter-clockwise
};

std::vector<Convex> polygons_of(const SceneDesc& s) {
  std::vector<Convex> out;
  for (const ShapeDesc& o : s.obstacles) {
    const double hx = o.size[0] / 2, hy = o.size[1] / 2;
    const double ax = o.rotation[0], ay = o.rotation[3], bx = o.rotation[1], by = o.rotation[4];
    Convex c;
    for (const auto& [u, v] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
      c.p.push_back(
          {o.center[0] + u * hx * ax + v * hy * bx, o.center[1] + u * hx * ay + v * hy * by});
    }
    out.push_back(c);
  }
  return out;
}

// Separating axis test: the segment keeps a positive gap from the closed polygon.
bool strictly_clear(const Convex& c, Point2 a, Point2 b) {
  auto gap_along = [&](double nx, double ny) {
    double smin = kInf, smax = -kInf, pmin = kInf, pmax = -kInf;
    for (const Point2& q : {a, b}) {
      smin = std::min(smin, nx * q.x + ny * q.y);
      smax = std::max(smax, nx * q.x + ny * q.y);
    }
    for (const Point2& q : c.p) {
      pmin = std::min(pmin, nx * q.x + ny * q.y);
      pmax = std::max(pmax, nx * q.x + ny * q.y);
    }
    return std::max(pmin - smax, smin - pmax);
  };
  const double dx = b.x - a.x, dy = b.y - a.y;
  if (std::hypot(dx, dy) > 0 && gap_along(-dy, dx) / std::hypot(dx, dy) > 1e-12) return true;
  for (std::size_t i = 0; i < c.p.size(); ++i) {
    const Point2& p = c.p[i];
    const Point2& q = c.p[(i + 1) % c.p.size()];
    const double ex = q.x - p.x, ey = q.y - p.y, len = std::hypot(ex, ey);
    if (gap_along(ey / len, -ex / len) > 1e-12) return true;
  }
  return false;
}

bool free_point(const std::vector<Convex>& polys, const SceneDesc& s, Point2 p) {
  if (p.x < s.lo[0] || p.x > s.hi[0] || p.y < s.lo[1] || p.y > s.hi[1]) return false;
  for (const Convex& c : polys) {
    if (!strictly_clear(c, p, p)) return false;
  }
  return true;
}

// Shortest path over start, goal and points just off every obstacle corner (offsets in `dirs`
// directions), with edges that keep strictly clear of all obstacles: an upper bound on the
// infimum, within a few offsets of it when every corridor is wider than the offset.
double roadmap_cost(const SceneDesc& s, double offset, int dirs) {
  const std::vector<Convex> polys = polygons_of(s);
  std::vector<Point2> pts = {{s.start[0], s.start[1]}, {s.goal[0], s.goal[1]}};
  for (const Convex& c : polys) {
    for (const Point2& v : c.p) {
      for (int k = 0; k < dirs; ++k) {
        const double a = (k + 0.5) * 2 * std::numbers::pi / dirs;
        const Point2 q{v.x + offset * std::cos(a), v.y + offset * std::sin(a)};
        if (free_point(polys, s, q)) pts.push_back(q);
      }
    }
  }
  const std::size_t n = pts.size();
  std::vector<double> d(n, kInf);
  std::vector<bool> done(n, false);
  d[0] = 0;
  for (std::size_t it = 0; it < n; ++it) {
    std::size_t u = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (!done[i] && d[i] < kInf && (u == n || d[i] < d[u])) u = i;
    }
    if (u == n) break;
    done[u] = true;
    if (u == 1) break;
    for (std::size_t v = 0; v < n; ++v) {
      if (done[v]) continue;
      const double w = std::hypot(pts[v].x - pts[u].x, pts[v].y - pts[u].y);
      if (d[u] + w >= d[v]) continue;
      bool clear = true;
      for (const Convex& c : polys) {
        if (!strictly_clear(c, pts[u], pts[v])) {
          clear = false;
          break;
        }
      }
      if (clear) d[v] = d[u] + w;
    }
  }
  return d[1];
}

}  // namespace

TEST_CASE("2D-Cluttered (A): the exact optimum is 92.4647") {
  const auto r = optimal_path_2d(cluttered_a());
  std::printf("2D-Cluttered (A): optimum %.6f, %zu bends, %zu expanded, %zu edge tests\n", r.cost,
              r.path.size() - 2, r.expanded, r.edge_tests);
  CHECK(std::abs(r.cost - 92.4647) < 1e-4);
  // The open-box leak through the seams of the channel walls gives 50.01.
  CHECK(r.cost > 90);
  REQUIRE(r.path.size() >= 2);
  double len = 0;
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    len += std::hypot(r.path[i].x - r.path[i - 1].x, r.path[i].y - r.path[i - 1].y);
  }
  CHECK(std::abs(len - r.cost) < 1e-9);
}

TEST_CASE("a seam between two closed boxes is a wall (no open-box leak)") {
  // Two unit boxes sharing the edge x = 1, y in [0, 1], and a wall pair sharing y = 0.
  SceneDesc s = world(-5, -5, 5, 5, {1, -3}, {1, 3});
  add_rect(s, 0, 0, 1, 1);
  add_rect(s, 1, 0, 2, 1);
  VisibilityGraph2d vg(s);
  CHECK_FALSE(vg.segment_valid({1, -3}, {1, 3}));  // along the seam, through the union
  CHECK_FALSE(vg.in_union_interior({1, -3}));
  CHECK(vg.in_union_interior({1, 0.5}));               // on the seam: covered on both sides
  CHECK_FALSE(vg.in_union_interior({1, 1}));           // on the outer edge
  CHECK(vg.segment_valid({-3, 1}, {5, 1}));            // sliding along the top is allowed
  CHECK(vg.segment_valid({-1, -1}, {3, 3}) == false);  // through the inside
  CHECK(vg.segment_valid({-1, -1}, {0, 0}));           // to a corner
  // Around the 2 x 1 wall: via (0, 0) and (0, 1), or the mirror image.
  const double below = std::hypot(1.0, 3.0);
  CHECK(std::abs(vg.shortest_path({1, -3}, {1, 4}).cost - (below + 1 + std::hypot(1.0, 3.0))) <
        1e-9);
  CHECK(std::abs(optimal_cost_2d(s) - (below + 1 + std::hypot(1.0, 2.0))) < 1e-9);
}

TEST_CASE("diagonally touching boxes shut the gap") {
  // The corridor x in [0, 2] is closed by two boxes touching at (1, 0); the only way from
  // bottom to top would be through that corner point.
  SceneDesc s = world(0, -5, 2, 5, {0.5, -2}, {1.5, 2});
  add_rect(s, 0, -1, 1, 0);  // below-left of (1, 0)
  add_rect(s, 1, 0, 2, 1);   // above-right of (1, 0)
  CHECK(optimal_cost_2d(s) == kInf);
  VisibilityGraph2d vg(s);
  CHECK_FALSE(vg.segment_valid({0.5, 0.5}, {1.5, -0.5}));  // across the touching corner
  CHECK(vg.segment_valid({0.5, -0.5 + 1e-9}, {0.5, 0.5}) == false);
  CHECK(vg.segment_valid({0.5, 0.5}, {1, 0}));       // to the corner, from one side
  CHECK(vg.segment_valid({0, 0}, {2, 0}) == false);  // along y = 0: through (1, 0)
  // With a hairline opening the corridor is open again.
  SceneDesc t = world(0, -5, 2, 5, {0.5, -2}, {1.5, 2});
  add_rect(t, 0, -1, 1, 0);
  add_rect(t, 1 + 1e-6, 0, 2, 1);
  CHECK(optimal_cost_2d(t) < 10);
}

TEST_CASE("known answers: one box, a wall with a gap, no way through") {
  SUBCASE("straight line") {
    SceneDesc s = world(0, 0, 10, 10, {1, 1}, {9, 4});
    CHECK(std::abs(optimal_cost_2d(s) - std::hypot(8.0, 3.0)) < 1e-12);
    add_rect(s, 4, 6, 6, 8);
    CHECK(std::abs(optimal_cost_2d(s) - std::hypot(8.0, 3.0)) < 1e-12);
  }
  SUBCASE("one box between start and goal") {
    SceneDesc s = world(-10, -10, 10, 10, {-3, 0}, {3, 0});
    add_box(s, 0, 0, 2, 2);
    const auto r = optimal_path_2d(s);
    CHECK(std::abs(r.cost - (2 * std::sqrt(5.0) + 2)) < 1e-12);
    CHECK(r.path.size() == 4);
  }
  SUBCASE("start and goal on the line of a box edge: sliding along it") {
    SceneDesc s = world(-10, -10, 10, 10, {-3, 1}, {3, 1});
    add_box(s, 0, 0, 2, 2);
    CHECK(std::abs(optimal_cost_2d(s) - 6) < 1e-12);
  }
  SUBCASE("a wall with a gap") {
    SceneDesc s = world(-10, -10, 10, 10, {-5, 5}, {5, 5});
    add_rect(s, -0.5, -10, 0.5, -1);
    add_rect(s, -0.5, 1, 0.5, 10);
    CHECK(std::abs(optimal_cost_2d(s) - (2 * std::hypot(4.5, 4.0) + 1)) < 1e-12);
    // The gap closed by a third box touching both: no path.
    add_rect(s, -0.5, -1, 0.5, 1);
    CHECK(optimal_cost_2d(s) == kInf);
  }
  SUBCASE("the bounds are walls") {
    // A box touching the lower bound: the way round is over the top.
    SceneDesc s = world(0, 0, 10, 4, {1, 1}, {9, 1});
    add_rect(s, 4, 0, 6, 3);
    CHECK(std::abs(optimal_cost_2d(s) - (2 * std::hypot(3.0, 2.0) + 2)) < 1e-12);
    add_rect(s, 4, 3, 6, 4);  // now the box reaches the upper bound too
    CHECK(optimal_cost_2d(s) == kInf);
  }
  SUBCASE("an oriented box and a polygon") {
    SceneDesc s = world(-10, -10, 10, 10, {-4, 0}, {4, 0});
    add_obox(s, 0, 0, std::sqrt(2.0), std::sqrt(2.0), std::numbers::pi / 4);  // diamond, |x|+|y|<=1
    CHECK(std::abs(optimal_cost_2d(s) - 2 * std::hypot(4.0, 1.0)) < 1e-9);
    SceneDesc t = world(-10, -10, 10, 10, {-4, 0}, {4, 0});
    ShapeDesc tri;
    tri.kind = ShapeDesc::Kind::polytope;
    tri.vertices = {0, -1, 0, 2, -1, 0, -0.2, 0.1};  // the hull of 4 points: one is inside
    t.obstacles.push_back(tri);
    CHECK(std::abs(optimal_cost_2d(t) - 2 * std::hypot(4.0, 1.0)) < 1e-9);
  }
  SUBCASE("start or goal inside an obstacle") {
    SceneDesc s = world(-10, -10, 10, 10, {0, 0}, {5, 5});
    add_box(s, 0, 0, 2, 2);
    CHECK(optimal_cost_2d(s) == kInf);
  }
  SUBCASE("discs are refused") {
    SceneDesc s = world(-10, -10, 10, 10, {-5, 0}, {5, 0});
    ShapeDesc d;
    d.kind = ShapeDesc::Kind::sphere;
    d.radius = 1;
    d.line = 7;
    s.obstacles.push_back(d);
    CHECK_THROWS_AS(optimal_cost_2d(s), std::invalid_argument);
  }
}

TEST_CASE("random lattice worlds: exact <= brute-force roadmap <= exact + slack") {
  // Integer boxes touch a lot: shared edges (walls), shared corners (shut diagonal gaps),
  // T-junctions. Offsets of 1e-4 off each corner let the roadmap hug the optimal path.
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> pos(0, 17), len(1, 4);
  std::uniform_real_distribution<double> coord(0.0, 20.0);
  int compared = 0, blocked = 0;
  double worst = 0;
  for (int w = 0; w < 60; ++w) {
    SceneDesc s = world(0, 0, 20, 20, {0, 0}, {0, 0});
    for (int k = 0; k < 14; ++k) {
      const int x = pos(rng), y = pos(rng);
      add_rect(s, x, y, x + len(rng), y + len(rng));
    }
    const std::vector<Convex> polys = polygons_of(s);
    Point2 a, b;
    do a = {coord(rng), coord(rng)};
    while (!free_point(polys, s, a));
    do b = {coord(rng), coord(rng)};
    while (!free_point(polys, s, b));
    s.start[0] = a.x;
    s.start[1] = a.y;
    s.goal[0] = b.x;
    s.goal[1] = b.y;
    const double exact = optimal_cost_2d(s);
    const double upper = roadmap_cost(s, 1e-4, 4);
    INFO("world " << w << " exact " << exact << " roadmap " << upper);
    CHECK(exact >= std::hypot(a.x - b.x, a.y - b.y) - 1e-12);
    CHECK(upper >= exact - 1e-9);
    if (exact < kInf) {
      CHECK(upper <= exact + 2e-3);
      worst = std::max(worst, upper - exact);
      ++compared;
    } else {
      CHECK(upper == kInf);
      ++blocked;
    }
  }
  std::printf("lattice worlds: %d compared (roadmap - exact <= %.2e), %d with no path\n", compared,
              worst, blocked);
  CHECK(compared > 30);
}

TEST_CASE("random oriented-box worlds: exact <= brute-force roadmap <= exact + slack") {
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> coord(0.0, 20.0), side(0.5, 5.0),
      angle(0.0, std::numbers::pi);
  for (int w = 0; w < 40; ++w) {
    SceneDesc s = world(0, 0, 20, 20, {0, 0}, {0, 0});
    for (int k = 0; k < 9; ++k)
      add_obox(s, coord(rng), coord(rng), side(rng), side(rng), angle(rng));
    const std::vector<Convex> polys = polygons_of(s);
    Point2 a, b;
    do a = {coord(rng), coord(rng)};
    while (!free_point(polys, s, a));
    do b = {coord(rng), coord(rng)};
    while (!free_point(polys, s, b));
    s.start[0] = a.x;
    s.start[1] = a.y;
    s.goal[0] = b.x;
    s.goal[1] = b.y;
    const double exact = optimal_cost_2d(s);
    const double upper = roadmap_cost(s, 1e-4, 8);
    INFO("world " << w << " exact " << exact << " roadmap " << upper);
    CHECK(upper >= exact - 1e-9);
    if (exact < kInf) CHECK(upper <= exact + 2e-3);
  }
}

TEST_CASE("segment_valid accepts every segment that keeps clear of the obstacles") {
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> pos(0, 17), len(1, 4);
  std::uniform_real_distribution<double> coord(0.0, 20.0);
  int clear = 0;
  for (int w = 0; w < 20; ++w) {
    SceneDesc s = world(0, 0, 20, 20, {1, 1}, {2, 2});
    for (int k = 0; k < 10; ++k) {
      const int x = pos(rng), y = pos(rng);
      add_rect(s, x, y, x + len(rng), y + len(rng));
    }
    const std::vector<Convex> polys = polygons_of(s);
    VisibilityGraph2d vg(s);
    for (int q = 0; q < 200; ++q) {
      const Point2 a{coord(rng), coord(rng)}, b{coord(rng), coord(rng)};
      bool strictly = true;
      for (const Convex& c : polys) strictly = strictly && strictly_clear(c, a, b);
      if (strictly) {
        ++clear;
        CHECK(vg.segment_valid(a, b));
      }
      // A segment through the inside of one box is never valid.
      for (const Convex& c : polys) {
        const Point2 m{(c.p[0].x + c.p[2].x) / 2, (c.p[0].y + c.p[2].y) / 2};
        if (q == 0) CHECK_FALSE(vg.segment_valid(a, m));
      }
    }
  }
  CHECK(clear > 100);
}
