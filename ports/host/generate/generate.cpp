// ibrrt host port — scene families made from a seed (generate.hpp says what and why).
#include "generate/generate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "ibrrt/detail/rng.hpp"
#include "optimum/optimum_3d.hpp"
#include "scene/world_builder.hpp"

namespace ibrrt::host {
namespace {

constexpr double kExtent = 100;  // every family lives in [0, 100]^dim
constexpr int kTriesPerObstacle = 40;

using P3 = std::array<double, 3>;

// An obstacle while the family is being built: an axis-aligned box, a sphere, or a capsule.
struct Shape {
  ShapeDesc::Kind kind = ShapeDesc::Kind::box;
  P3 lo{}, hi{};  // box
  P3 c{};         // sphere centre
  P3 a{}, b{};    // capsule ends
  double r = 0;   // sphere / capsule radius
};

class Builder {
 public:
  Builder(const GenerateOptions& o, double robot_radius)
      : o_(o), dim_(o.dim), robot_(robot_radius), rng_(o.seed, 0x9e3779b97f4a7c15ULL ^ o.seed) {}

  double uniform(double lo, double hi) { return lo + (hi - lo) * rng_.next_unit_double(); }
  int below(int n) { return static_cast<int>(rng_.next_u32() % static_cast<std::uint32_t>(n)); }

  void set_query(const P3& start, const P3& goal) {
    start_ = start;
    goal_ = goal;
  }

  // Structural obstacles (walls, rooms): added as they are; the family makes their gaps.
  void wall(const P3& lo, const P3& hi) {
    Shape s;
    s.lo = lo;
    s.hi = hi;
    for (int i = dim_; i < 3; ++i) s.lo[i] = s.hi[i] = 0;
    shapes_.push_back(s);
  }

  // Random obstacles obey the gap rule: each candidate is snapped to a bound it nearly touches
  // and kept only if it leaves every gap closed or >= g, keeps clear of the start and goal, and
  // stays out of `keep_out` (a region the family reserves, e.g. a pocket's room).
  bool offer(Shape s, const Shape* keep_out = nullptr) {
    if (s.kind == ShapeDesc::Kind::box) snap_to_bounds(s);
    for (const P3& q : {start_, goal_}) {
      if (distance_to_point(s, q) < robot_ + std::max(o_.min_gap, 1e-3)) return false;
    }
    if (keep_out != nullptr && gap(s, *keep_out) < o_.min_gap) return false;
    if (s.kind != ShapeDesc::Kind::box && !clear_of_bounds(s)) return false;
    for (const Shape& t : shapes_) {
      const double free_gap = gap(s, t) - 2 * robot_;
      if (free_gap > 0 && free_gap < o_.min_gap) return false;
    }
    shapes_.push_back(s);
    return true;
  }

  Shape random_box(double side_lo, double side_hi) {
    Shape s;
    for (int i = 0; i < dim_; ++i) {
      const double side = uniform(side_lo, side_hi);
      const double c = uniform(0, kExtent);
      s.lo[static_cast<std::size_t>(i)] = std::max(0.0, c - side / 2);
      s.hi[static_cast<std::size_t>(i)] = std::min(kExtent, c + side / 2);
    }
    return s;
  }

  void clutter(int count, double side_lo, double side_hi, const Shape* keep_out = nullptr) {
    int placed = 0;
    for (int tries = 0; placed < count && tries < count * kTriesPerObstacle; ++tries) {
      if (offer(random_box(side_lo, side_hi), keep_out)) ++placed;
    }
  }

  void forest(int count, double r_lo, double r_hi, bool capsules) {
    int placed = 0;
    for (int tries = 0; placed < count && tries < count * kTriesPerObstacle; ++tries) {
      Shape s;
      s.r = uniform(r_lo, r_hi);
      P3 c{};
      for (int i = 0; i < dim_; ++i) c[static_cast<std::size_t>(i)] = uniform(0, kExtent);
      // Every third obstacle of a forest with capsules is a capsule of random direction.
      if (capsules && placed % 3 == 2) {
        s.kind = ShapeDesc::Kind::capsule;
        P3 dir{};
        double n = 0;
        for (int i = 0; i < dim_; ++i) {
          dir[static_cast<std::size_t>(i)] = uniform(-1, 1);
          n += dir[static_cast<std::size_t>(i)] * dir[static_cast<std::size_t>(i)];
        }
        n = std::sqrt(n);
        if (n < 1e-3) continue;
        const double half = uniform(3, 8);
        for (std::size_t i = 0; i < 3; ++i) {
          s.a[i] = c[i] - dir[i] / n * half;
          s.b[i] = c[i] + dir[i] / n * half;
        }
      } else {
        s.kind = ShapeDesc::Kind::sphere;
        s.c = c;
      }
      if (offer(s)) ++placed;
    }
  }

  void write(SceneDesc& out) const {
    out = SceneDesc{};
    out.dim = dim_;
    for (int i = 0; i < dim_; ++i) out.hi[i] = kExtent;
    if (robot_ > 0) {
      out.robot = SceneDesc::RobotKind::sphere;
      out.robot_radius = robot_;
    }
    for (int i = 0; i < 3; ++i) {
      out.start[i] = start_[static_cast<std::size_t>(i)];
      out.goal[i] = goal_[static_cast<std::size_t>(i)];
    }
    for (const Shape& s : shapes_) {
      ShapeDesc d;
      d.kind = s.kind;
      for (std::size_t i = 0; i < 3; ++i) {
        if (s.kind == ShapeDesc::Kind::box) {
          d.center[i] = (s.lo[i] + s.hi[i]) / 2;
          d.size[i] = s.hi[i] - s.lo[i];
        } else if (s.kind == ShapeDesc::Kind::sphere) {
          d.center[i] = s.c[i];
        } else {
          d.a[i] = s.a[i];
          d.b[i] = s.b[i];
          d.center[i] = (s.a[i] + s.b[i]) / 2;
        }
      }
      d.radius = s.r;
      out.obstacles.push_back(d);
    }
  }

  int dim() const { return dim_; }
  double robot() const { return robot_; }

 private:
  // A box that ends less than the robot's diameter + g short of a bound grows onto it: a gap
  // to the wall is closed or wide.
  void snap_to_bounds(Shape& s) const {
    for (std::size_t i = 0; i < static_cast<std::size_t>(dim_); ++i) {
      const double near = 2 * robot_ + o_.min_gap;
      if (s.lo[i] > 0 && s.lo[i] < near) s.lo[i] = 0;
      if (s.hi[i] < kExtent && kExtent - s.hi[i] < near) s.hi[i] = kExtent;
    }
  }
  bool clear_of_bounds(const Shape& s) const {
    for (std::size_t i = 0; i < static_cast<std::size_t>(dim_); ++i) {
      double lo = 0, hi = 0;
      if (s.kind == ShapeDesc::Kind::sphere) {
        lo = s.c[i] - s.r;
        hi = s.c[i] + s.r;
      } else {
        lo = std::min(s.a[i], s.b[i]) - s.r;
        hi = std::max(s.a[i], s.b[i]) + s.r;
      }
      for (const double free_gap : {lo - 2 * robot_, kExtent - hi - 2 * robot_}) {
        if (free_gap > 0 && free_gap < o_.min_gap) return false;
      }
    }
    return true;
  }

  // Closest points of two segments [p0, p1], [q0, q1]: their distance.
  static double segment_distance(const P3& p0, const P3& p1, const P3& q0, const P3& q1) {
    P3 d1{}, d2{}, r{};
    for (std::size_t i = 0; i < 3; ++i) {
      d1[i] = p1[i] - p0[i];
      d2[i] = q1[i] - q0[i];
      r[i] = p0[i] - q0[i];
    }
    auto dot = [](const P3& x, const P3& y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
    const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
    double s = 0, t = 0;
    if (a <= 1e-18 && e <= 1e-18) {
      s = t = 0;
    } else if (a <= 1e-18) {
      t = std::clamp(f / e, 0.0, 1.0);
    } else {
      const double c = dot(d1, r);
      if (e <= 1e-18) {
        s = std::clamp(-c / a, 0.0, 1.0);
      } else {
        const double b = dot(d1, d2), denom = a * e - b * b;
        s = denom > 1e-18 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
        t = (b * s + f) / e;
        if (t < 0) {
          t = 0;
          s = std::clamp(-c / a, 0.0, 1.0);
        } else if (t > 1) {
          t = 1;
          s = std::clamp((b - c) / a, 0.0, 1.0);
        }
      }
    }
    double d2sum = 0;
    for (std::size_t i = 0; i < 3; ++i) {
      const double d = (p0[i] + d1[i] * s) - (q0[i] + d2[i] * t);
      d2sum += d * d;
    }
    return std::sqrt(d2sum);
  }

  // Distance from a point to a box (0 inside).
  static double box_point(const Shape& s, const P3& q) {
    double d2 = 0;
    for (std::size_t i = 0; i < 3; ++i) {
      const double d = std::max({s.lo[i] - q[i], 0.0, q[i] - s.hi[i]});
      d2 += d * d;
    }
    return std::sqrt(d2);
  }
  // Distance from a segment to a box: the box's distance function is convex along the
  // segment, so a ternary search finds its minimum (to far below the gaps that matter).
  static double box_segment(const Shape& box, const P3& a, const P3& b) {
    double lo = 0, hi = 1;
    auto at = [&](double t) {
      P3 q{};
      for (std::size_t i = 0; i < 3; ++i) q[i] = a[i] + (b[i] - a[i]) * t;
      return box_point(box, q);
    };
    for (int k = 0; k < 100; ++k) {
      const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
      if (at(m1) < at(m2)) {
        hi = m2;
      } else {
        lo = m1;
      }
    }
    return at((lo + hi) / 2);
  }

  // The core of a shape (a box, a point, a segment) and the radius around it.
  static double gap(const Shape& s, const Shape& t) {
    if (s.kind == ShapeDesc::Kind::box && t.kind == ShapeDesc::Kind::box) {
      double d2 = 0;
      for (std::size_t i = 0; i < 3; ++i) {
        const double d = std::max({s.lo[i] - t.hi[i], 0.0, t.lo[i] - s.hi[i]});
        d2 += d * d;
      }
      return std::sqrt(d2);
    }
    if (s.kind == ShapeDesc::Kind::box) return gap(t, s);
    const P3 sa = s.kind == ShapeDesc::Kind::sphere ? s.c : s.a;
    const P3 sb = s.kind == ShapeDesc::Kind::sphere ? s.c : s.b;
    if (t.kind == ShapeDesc::Kind::box) return std::max(0.0, box_segment(t, sa, sb) - s.r);
    const P3 ta = t.kind == ShapeDesc::Kind::sphere ? t.c : t.a;
    const P3 tb = t.kind == ShapeDesc::Kind::sphere ? t.c : t.b;
    return std::max(0.0, segment_distance(sa, sb, ta, tb) - s.r - t.r);
  }
  static double distance_to_point(const Shape& s, const P3& q) {
    if (s.kind == ShapeDesc::Kind::box) return box_point(s, q);
    const P3 sa = s.kind == ShapeDesc::Kind::sphere ? s.c : s.a;
    const P3 sb = s.kind == ShapeDesc::Kind::sphere ? s.c : s.b;
    return std::max(0.0, segment_distance(sa, sb, q, q) - s.r);
  }

  const GenerateOptions& o_;
  int dim_;
  double robot_;
  detail::Pcg32 rng_;
  P3 start_{}, goal_{};
  std::vector<Shape> shapes_;
};

P3 corner(int dim, double at) {
  P3 p{};
  for (int i = 0; i < dim; ++i) p[static_cast<std::size_t>(i)] = at;
  return p;
}

// A slab across axis `axis` at [x0, x1] filling [0, 100] in the other axes, with a square (3D)
// or a slot (2D) of side w whose low corner is at `hole_lo` (in the other axes) left open.
void slab_with_hole(Builder& b, std::size_t axis, double x0, double x1, const P3& hole_lo,
                    double w) {
  const int dim = b.dim();
  const std::size_t u = (axis + 1) % static_cast<std::size_t>(dim);
  P3 lo{}, hi{};
  lo[axis] = x0;
  hi[axis] = x1;
  auto piece = [&](std::size_t ax, double a0, double a1, std::size_t bx, double b0, double b1) {
    if (a1 - a0 <= 0 || (dim == 3 && b1 - b0 <= 0)) return;
    P3 l = lo, h = hi;
    l[ax] = a0;
    h[ax] = a1;
    if (dim == 3) {
      l[bx] = b0;
      h[bx] = b1;
    }
    b.wall(l, h);
  };
  if (dim == 2) {
    piece(u, 0, hole_lo[u], u, 0, 0);
    piece(u, hole_lo[u] + w, kExtent, u, 0, 0);
    return;
  }
  const std::size_t v = (axis + 2) % 3;
  piece(u, 0, hole_lo[u], v, 0, kExtent);            // below the hole in u, whole v
  piece(u, hole_lo[u] + w, kExtent, v, 0, kExtent);  // above it
  piece(u, hole_lo[u], hole_lo[u] + w, v, 0, hole_lo[v]);
  piece(u, hole_lo[u], hole_lo[u] + w, v, hole_lo[v] + w, kExtent);
}

// A narrow width for a family's deliberate openings: between g and 3 g (at least the robot's
// diameter plus g, so it is passable).
double narrow(Builder& b, double g, double robot) {
  const double lo = std::max(g, 1e-2) + 2 * robot;
  return b.uniform(lo, lo + 2 * std::max(g, 0.5));
}

bool make_clutter(const GenerateOptions& o, Builder& b) {
  b.set_query(corner(o.dim, 3), corner(o.dim, 97));
  const int count = o.count >= 0 ? o.count : (o.dim == 2 ? 50 : 150);
  const double lo = o.size_lo > 0 ? o.size_lo : (o.dim == 2 ? 6 : 10);
  const double hi = o.size_hi > 0 ? o.size_hi : (o.dim == 2 ? 16 : 25);
  b.clutter(count, lo, hi);
  return true;
}

// The start in a corner room whose walls (on the sides facing the rest of the scene) have
// `gaps` openings of narrow width; clutter outside. gaps == 0: the pocket is closed.
bool make_pocket(const GenerateOptions& o, Builder& b) {
  const double inner = b.uniform(14, 24), t = 2;
  b.set_query(corner(o.dim, inner / 2), corner(o.dim, 95));
  // Openings: each on a random wall (one per axis: the face at x_axis = inner), a random place.
  std::vector<std::pair<std::size_t, P3>> holes;
  std::vector<double> widths;
  for (int k = 0; k < o.gaps; ++k) {
    const auto axis = static_cast<std::size_t>(b.below(o.dim));
    const double w = narrow(b, o.min_gap, b.robot());
    // Openings in one wall keep at least g of wall between them: two that overlapped or nearly
    // touched would make an opening with a corner narrower than g. A place is drawn up to 20
    // times; an opening that finds none is left out.
    const std::size_t u = (axis + 1) % static_cast<std::size_t>(o.dim);
    const std::size_t v = (axis + 2) % 3;
    for (int attempt = 0; attempt < 20; ++attempt) {
      P3 at{};
      for (std::size_t i = 0; i < 3; ++i) at[i] = b.uniform(1, std::max(1.0, inner - w - 1));
      bool apart = true;
      for (std::size_t h = 0; h < holes.size(); ++h) {
        if (holes[h].first != axis) continue;
        const P3& q = holes[h].second;
        const double wq = widths[h];
        const bool apart_u = at[u] >= q[u] + wq + o.min_gap || q[u] >= at[u] + w + o.min_gap;
        const bool apart_v =
            o.dim == 2 ? false : at[v] >= q[v] + wq + o.min_gap || q[v] >= at[v] + w + o.min_gap;
        apart = apart && (apart_u || apart_v);
      }
      if (!apart) continue;
      holes.push_back({axis, at});
      widths.push_back(w);
      break;
    }
  }
  for (std::size_t axis = 0; axis < static_cast<std::size_t>(o.dim); ++axis) {
    // The wall's cross-section is [0, inner + t] in the other axes; its openings are cut out
    // by splitting it into strips (2D: segments; 3D: rows and the pieces around each hole).
    std::vector<std::pair<P3, double>> mine;
    for (std::size_t k = 0; k < holes.size(); ++k) {
      if (holes[k].first == axis) mine.push_back({holes[k].second, widths[k]});
    }
    const std::size_t u = (axis + 1) % static_cast<std::size_t>(o.dim);
    const std::size_t v = (axis + 2) % 3;
    // Cut along u at every opening's edges; in 3D each strip is cut along v around the
    // openings it contains.
    std::vector<double> cuts = {0, inner + t};
    for (const auto& [at, w] : mine) {
      cuts.push_back(at[u]);
      cuts.push_back(at[u] + w);
    }
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
      const double u0 = cuts[c], u1 = cuts[c + 1];
      if (u1 - u0 <= 1e-9) continue;
      const double um = (u0 + u1) / 2;
      std::vector<std::pair<double, double>> open;  // v intervals open in this strip
      for (const auto& [at, w] : mine) {
        if (um > at[u] && um < at[u] + w) open.push_back({at[v], at[v] + w});
      }
      if (o.dim == 2) {
        if (!open.empty()) continue;  // a 2D opening is the whole strip
        P3 lo{}, hi{};
        lo[axis] = inner;
        hi[axis] = inner + t;
        lo[u] = u0;
        hi[u] = u1;
        b.wall(lo, hi);
        continue;
      }
      std::sort(open.begin(), open.end());
      double v0 = 0;
      auto strip = [&](double a, double z) {
        if (z - a <= 1e-9) return;
        P3 lo{}, hi{};
        lo[axis] = inner;
        hi[axis] = inner + t;
        lo[u] = u0;
        hi[u] = u1;
        lo[v] = a;
        hi[v] = z;
        b.wall(lo, hi);
      };
      for (const auto& [a, z] : open) {
        strip(v0, std::max(v0, a));
        v0 = std::max(v0, z);
      }
      strip(v0, inner + t);
    }
  }
  Shape room;
  for (int i = 0; i < o.dim; ++i) room.hi[static_cast<std::size_t>(i)] = inner + t;
  const int count = o.count >= 0 ? o.count : (o.dim == 2 ? 50 : 120);
  const double lo = o.size_lo > 0 ? o.size_lo : (o.dim == 2 ? 6 : 10);
  const double hi = o.size_hi > 0 ? o.size_hi : (o.dim == 2 ? 16 : 25);
  b.clutter(count, lo, hi, &room);
  return true;
}

// A trap around the start, open on the side away from the goal (x low), with inward lips that
// make a funnel; the goal beyond its closed back.
bool make_bugtrap(const GenerateOptions& o, Builder& b) {
  const double half = b.uniform(10, 18), t = 2, cx = b.uniform(half + 12, 50);
  const double cy = b.uniform(half + 5, kExtent - half - 5);
  const double cz = o.dim == 3 ? b.uniform(half + 5, kExtent - half - 5) : 0;
  P3 start{cx, cy, cz}, goal{92, b.uniform(10, 90), o.dim == 3 ? b.uniform(10, 90) : 0};
  b.set_query(start, goal);
  const double w = narrow(b, o.min_gap, b.robot());
  const double x0 = cx - half, x1 = cx + half;
  // Back (x high), and the sides across y (and z).
  P3 lo{x1 - t, cy - half, cz - half}, hi{x1, cy + half, cz + half};
  b.wall(lo, hi);
  for (std::size_t side = 1; side < static_cast<std::size_t>(o.dim); ++side) {
    for (const double at : {-1.0, 1.0}) {
      P3 l{x0, cy - half, cz - half}, h{x1, cy + half, cz + half};
      const double c = side == 1 ? cy : cz;
      l[side] = at < 0 ? c - half : c + half - t;
      h[side] = at < 0 ? c - half + t : c + half;
      b.wall(l, h);
    }
  }
  // The front (x low) with the opening of width w at the centre, and lips reaching inwards.
  P3 hole{0, cy - w / 2, cz - w / 2};
  const double lip = half * 0.6;
  if (o.dim == 2) {
    b.wall({x0, cy - half, 0}, {x0 + t, cy - w / 2, 0});
    b.wall({x0, cy + w / 2, 0}, {x0 + t, cy + half, 0});
    b.wall({x0, cy - w / 2 - t, 0}, {x0 + lip, cy - w / 2, 0});
    b.wall({x0, cy + w / 2, 0}, {x0 + lip, cy + w / 2 + t, 0});
  } else {
    b.wall({x0, cy - half, cz - half}, {x0 + t, hole[1], cz + half});
    b.wall({x0, hole[1] + w, cz - half}, {x0 + t, cy + half, cz + half});
    b.wall({x0, hole[1], cz - half}, {x0 + t, hole[1] + w, hole[2]});
    b.wall({x0, hole[1], hole[2] + w}, {x0 + t, hole[1] + w, cz + half});
    // A funnel: a square tube from the opening inwards.
    b.wall({x0, hole[1] - t, hole[2] - t}, {x0 + lip, hole[1], hole[2] + w + t});
    b.wall({x0, hole[1] + w, hole[2] - t}, {x0 + lip, hole[1] + w + t, hole[2] + w + t});
    b.wall({x0, hole[1], hole[2] - t}, {x0 + lip, hole[1] + w, hole[2]});
    b.wall({x0, hole[1], hole[2] + w}, {x0 + lip, hole[1] + w, hole[2] + w + t});
  }
  if (o.count > 0) {
    Shape trap;
    trap.lo = {x0 - 1, cy - half - 1, cz - half - 1};
    trap.hi = {x1 + 1, cy + half + 1, cz + half + 1};
    b.clutter(o.count, o.dim == 2 ? 5 : 8, o.dim == 2 ? 12 : 18, &trap);
  }
  return true;
}

// A perfect maze on cells x cells (randomised depth-first search), walls of thickness 2 on the
// cell borders; `loops` removes that share of the remaining inner walls. Start and goal in
// opposite corner cells.
bool make_maze(const GenerateOptions& o, Builder& b, std::string& message) {
  if (o.dim != 2) {
    message = "maze: 2D only (--dim 2)";
    return false;
  }
  const int n = o.cells;
  if (n < 2 || n > 64) {
    message = "maze: --cells must be in [2, 64]";
    return false;
  }
  const double cell = kExtent / n, t = std::min(2.0, cell / 4);
  b.set_query({cell / 2, cell / 2, 0}, {kExtent - cell / 2, kExtent - cell / 2, 0});
  // east[i][j]: wall between (i, j) and (i + 1, j); north[i][j]: between (i, j) and (i, j + 1).
  std::vector<char> east(static_cast<std::size_t>(n * n), 1), north(east);
  std::vector<char> seen(east.size(), 0);
  auto at = [n](int i, int j) { return static_cast<std::size_t>(i * n + j); };
  std::vector<std::pair<int, int>> stack = {{0, 0}};
  seen[0] = 1;
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    std::array<std::pair<int, int>, 4> next{};
    int k = 0;
    for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int a = i + di, c = j + dj;
      if (a >= 0 && a < n && c >= 0 && c < n && !seen[at(a, c)])
        next[static_cast<std::size_t>(k++)] = {a, c};
    }
    if (k == 0) {
      stack.pop_back();
      continue;
    }
    const auto [a, c] = next[static_cast<std::size_t>(b.below(k))];
    if (a != i) east[at(std::min(a, i), j)] = 0;
    if (c != j) north[at(i, std::min(c, j))] = 0;
    seen[at(a, c)] = 1;
    stack.push_back({a, c});
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i + 1 < n && east[at(i, j)] && !(o.loops > 0 && b.uniform(0, 1) < o.loops)) {
        const double x = (i + 1) * cell;
        b.wall({x - t / 2, std::max(0.0, j * cell - t / 2), 0},
               {x + t / 2, std::min(kExtent, (j + 1) * cell + t / 2), 0});
      }
      if (j + 1 < n && north[at(i, j)] && !(o.loops > 0 && b.uniform(0, 1) < o.loops)) {
        const double y = (j + 1) * cell;
        b.wall({std::max(0.0, i * cell - t / 2), y - t / 2, 0},
               {std::min(kExtent, (i + 1) * cell + t / 2), y + t / 2, 0});
      }
    }
  }
  return true;
}

// `walls` walls across x, evenly spaced, each with one narrow slot (2D) or square hole (3D) at
// a random place.
bool make_slits(const GenerateOptions& o, Builder& b, std::string& message) {
  if (o.walls < 1 || o.walls > 20) {
    message = "slits: --walls must be in [1, 20]";
    return false;
  }
  P3 start = corner(o.dim, 50), goal = corner(o.dim, 50);
  start[0] = 3;
  goal[0] = 97;
  b.set_query(start, goal);
  for (int k = 0; k < o.walls; ++k) {
    const double x = kExtent * (k + 1) / (o.walls + 1);
    const double w = narrow(b, o.min_gap, b.robot());
    P3 hole{};
    for (std::size_t i = 1; i < 3; ++i) hole[i] = b.uniform(5, kExtent - 5 - w);
    slab_with_hole(b, 0, x - 1, x + 1, hole, w);
  }
  return true;
}

bool make_forest(const GenerateOptions& o, Builder& b) {
  b.set_query(corner(o.dim, 3), corner(o.dim, 97));
  const int count = o.count >= 0 ? o.count : (o.dim == 2 ? 40 : 120);
  const double lo = o.size_lo > 0 ? o.size_lo : (o.dim == 2 ? 2 : 3);
  const double hi = o.size_hi > 0 ? o.size_hi : (o.dim == 2 ? 6 : 8);
  b.forest(count, lo, hi, true);
  return true;
}

}  // namespace

const std::vector<std::pair<std::string, std::string>>& generate_families() {
  static const std::vector<std::pair<std::string, std::string>> families = {
      {"clutter",
       "random axis-aligned boxes (--count, --size LO HI), start and goal in opposite corners"},
      {"pocket",
       "the start in a corner room whose walls have --gaps narrow openings (0: closed), clutter "
       "outside"},
      {"bugtrap", "the start inside a trap that opens, through a funnel, away from the goal"},
      {"maze", "a grid maze of --cells x --cells (2D), --loops removes a share of its walls"},
      {"slits", "--walls walls across x, each with one narrow slot (2D) or square hole (3D)"},
      {"forest", "discs/spheres and capsules (--count, --size = radii LO HI) for a sphere robot"},
  };
  return families;
}

bool generate_scene(const GenerateOptions& o, SceneDesc& out, std::string& message) {
  if (o.dim != 2 && o.dim != 3) {
    message = "--dim must be 2 or 3";
    return false;
  }
  if (!(o.min_gap >= 0) || o.min_gap > 20) {
    message = "--min-gap must be in [0, 20]";
    return false;
  }
  if (o.count > 2000 || o.gaps < 0 || o.gaps > 8 || !(o.loops >= 0 && o.loops <= 1)) {
    message = "--count must be at most 2000, --gaps in [0, 8], --loops in [0, 1]";
    return false;
  }
  if ((o.size_lo > 0) != (o.size_hi > 0) || o.size_lo > o.size_hi || o.size_hi > 50) {
    message = "--size LO HI needs 0 < LO <= HI <= 50";
    return false;
  }
  double robot = o.robot_radius;
  if (robot < 0) robot = o.family == "forest" ? 1 : 0;
  if (robot > 5) {
    message = "--robot-radius must be at most 5";
    return false;
  }
  Builder b(o, robot);
  bool ok = false;
  if (o.family == "clutter") {
    ok = make_clutter(o, b);
  } else if (o.family == "pocket") {
    ok = make_pocket(o, b);
  } else if (o.family == "bugtrap") {
    ok = make_bugtrap(o, b);
  } else if (o.family == "maze") {
    ok = make_maze(o, b, message);
  } else if (o.family == "slits") {
    ok = make_slits(o, b, message);
  } else if (o.family == "forest") {
    ok = make_forest(o, b);
  } else {
    message = "unknown family '" + o.family + "' (see 'ibrrt generate --help')";
    return false;
  }
  if (!ok) return false;
  b.write(out);
  char line[160];
  std::snprintf(line, sizeof(line),
                "generated: ibrrt generate %s --dim %d --seed %llu --min-gap %g", o.family.c_str(),
                o.dim, static_cast<unsigned long long>(o.seed), o.min_gap);
  out.comments.emplace_back(line);
  out.name = o.family + (o.min_gap == 0 ? "-gap0-" : "-") + std::to_string(o.dim) + "d-" +
             std::to_string(o.seed);
  return true;
}

int annotate_optimum(SceneDesc& scene) {
  ExactOptimum opt;
  SceneError err;
  const SceneLines lines;
  if (!exact_optimum(scene, lines, opt, err)) {
    scene.comments.push_back("optimum unknown: no exact method (" + err.message + ")");
    return 0;
  }
  if (!std::isfinite(opt.cost)) {
    scene.comments.emplace_back("no path: start and goal are not connected (exact solver)");
    return -1;
  }
  scene.optimum = opt.cost;
  return 1;
}

}  // namespace ibrrt::host
