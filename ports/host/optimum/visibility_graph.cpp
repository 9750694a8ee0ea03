// The exact 2D optimum by a lazily built visibility graph (see visibility_graph.hpp for the
// model). The geometry is kept in angles: around any point, each obstacle that contains it
// covers a closed arc of directions (a half-plane on an edge, its corner angle at a vertex, all
// of them inside), and every decision is made on the union of those arcs.
#include "optimum/visibility_graph.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

namespace ibrrt::host {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Angles closer than this are equal: arcs meeting within it touch (a seam), and a direction must
// be this far inside an arc to count as inside. atan2 of the scene's coordinates is exact to
// ~1e-15, so only true coincidences fall within it.
constexpr double kAngleTol = 1e-12;
// Contacts: a point within kRelativeTol times the scene size of an edge is on it.
constexpr double kRelativeTol = 1e-11;

double wrap_2pi(double a) {
  a = std::fmod(a, kTwoPi);
  if (a < 0) a += kTwoPi;
  if (a >= kTwoPi) a -= kTwoPi;
  return a;
}

// The sweep orders directions by a pseudo-angle instead of atan2 (the hot loop calls it for
// every obstacle vertex): the "diamond angle", monotone in the true angle, [0, 4) for a full
// turn counter-clockwise from +x. Exact ties stay ties, and kAngleTol keeps its meaning within
// a factor of 2 (its slope against the true angle lies in [1/2, 1] per radian).
constexpr double kTurn = 4;
constexpr double kHalf = 2;

double pseudo_angle(double dx, double dy) {  // (dx, dy) != 0
  if (dy >= 0) return dx >= 0 ? dy / (dx + dy) : 1 - dx / (dy - dx);
  return dx < 0 ? 2 - dy / (-dx - dy) : 3 + dx / (dx - dy);
}

double wrap_pm_half(double a) {  // to (-2, 2]
  a = std::fmod(a, kTurn);
  if (a < 0) a += kTurn;
  return a > kHalf ? a - kTurn : a;
}

// The part of the closed arc [s, s + len] (s in [0, 2 pi)) inside the open arc (lo, hi) and its
// copy one turn later.
double overlap(double s, double len, double lo, double hi) {
  const double e = s + len;
  const double a = std::max(0.0, std::min(e, hi) - std::max(s, lo));
  const double b = std::max(0.0, std::min(e, hi + kTwoPi) - std::max(s, lo + kTwoPi));
  return a + b;
}

// Arcs blocked, seen from one point: sorted disjoint closed intervals of (-2, 2] pseudo-angles.
// An obstacle is inserted once the sweep has passed all of it, so a direction strictly inside
// the union hides everything farther along it.
class Occlusion {
 public:
  void clear() { iv_.clear(); }

  void insert(double lo, double hi) {  // hi - lo <= a full turn
    const double width = hi - lo;
    if (width >= kTurn - kAngleTol) {
      iv_.assign(1, {-kHalf, kHalf});
      return;
    }
    const double a = wrap_pm_half(lo);
    const double b = a + width;
    if (b > kHalf) {
      add(a, kHalf);
      add(-kHalf, b - kTurn);
    } else {
      add(a, b);
    }
  }

  // theta strictly inside the union (arcs that touch at a seam count as one).
  bool hides(double theta) const {
    constexpr double q = kAngleTol / 4;  // < half the merge gap, so both ends lie in one arc
    return covers(theta - q) && covers(theta + q);
  }

  // Every direction of [lo, hi] (less than half a turn) strictly inside the union.
  bool hides_range(double lo, double hi) const {
    constexpr double q = kAngleTol / 4;
    double a = wrap_pm_half(lo - q);
    double b = a + (hi - lo) + 2 * q;
    auto it = std::upper_bound(iv_.begin(), iv_.end(), a,
                               [](double v, const auto& iv) { return v < iv.first; });
    if (it == iv_.begin()) return false;
    --it;
    if (a > it->second) return false;
    if (b <= it->second) return true;
    // Through the half turn: the arc must continue in the interval that starts at -2.
    if (it->second < kHalf - kAngleTol || iv_.front().first > -kHalf + kAngleTol) return false;
    return b - kTurn <= iv_.front().second;
  }

  bool full() const {
    return iv_.size() == 1 && iv_[0].first <= -kHalf + kAngleTol &&
           iv_[0].second >= kHalf - kAngleTol;
  }

 private:
  void add(double a, double b) {
    auto first = std::lower_bound(iv_.begin(), iv_.end(), a - kAngleTol,
                                  [](const auto& iv, double v) { return iv.second < v; });
    auto last = first;
    while (last != iv_.end() && last->first <= b + kAngleTol) {
      a = std::min(a, last->first);
      b = std::max(b, last->second);
      ++last;
    }
    first = iv_.erase(first, last);
    iv_.insert(first, {a, b});
  }

  bool covers(double x) const {
    x = wrap_pm_half(x);
    auto it = std::upper_bound(iv_.begin(), iv_.end(), x,
                               [](double v, const auto& iv) { return v < iv.first; });
    if (it == iv_.begin()) return false;
    --it;
    return x <= it->second;
  }

  std::vector<std::pair<double, double>> iv_;
};

// The intersection of two closed arcs each at most pi long (one arc, possibly a point).
bool intersect_arcs(double s1, double l1, double s2, double l2, double& s, double& l) {
  const double d = wrap_2pi(s2 - s1);
  if (d <= l1 + kAngleTol) {
    s = s2;
    l = std::max(0.0, std::min(l2, l1 - d));
    return true;
  }
  const double e = wrap_2pi(s1 - s2);
  if (e <= l2 + kAngleTol) {
    s = s1;
    l = std::max(0.0, std::min(l1, l2 - e));
    return true;
  }
  return false;
}

// The closed arc of directions from (ux, uy) to a convex polygon not containing it, as
// pseudo-angles [lo, hi], at most half a turn: the extreme vertex directions, measured from the
// direction of an inside point (cx, cy) so that no wrap can occur. Vertices within tol of the
// viewpoint are skipped (the viewpoint is then on the polygon's boundary).
void angular_range(double ux, double uy, double cx, double cy, const double* xs, const double* ys,
                   std::uint32_t count, double tol, double& lo, double& hi) {
  const double ref = pseudo_angle(cx - ux, cy - uy);
  double a_lo = 0, a_hi = 0;
  for (std::uint32_t v = 0; v < count; ++v) {
    const double vx = xs[v] - ux, vy = ys[v] - uy;
    if (vx * vx + vy * vy <= tol * tol) continue;
    const double a = wrap_pm_half(pseudo_angle(vx, vy) - ref);
    a_lo = std::min(a_lo, a);
    a_hi = std::max(a_hi, a);
  }
  lo = ref + a_lo;
  hi = ref + a_hi;
}

std::vector<Point2> convex_hull(std::vector<Point2> p, double tol) {
  std::sort(p.begin(), p.end(), [](const Point2& a, const Point2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  p.erase(std::unique(p.begin(), p.end(),
                      [](const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; }),
          p.end());
  if (p.size() < 3) return {};
  // Monotone chain; points within tol of a hull edge are dropped (no 180-degree vertices).
  auto turn = [tol](const Point2& o, const Point2& a, const Point2& b) {
    const double ax = a.x - o.x, ay = a.y - o.y, bx = b.x - o.x, by = b.y - o.y;
    const double len = std::hypot(bx, by);
    return (ax * by - ay * bx) > tol * len;  // o -> a -> b turns left, a more than tol off o-b
  };
  std::vector<Point2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && !turn(h[k - 2], h[k - 1], p[i])) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && !turn(h[k - 2], h[k - 1], p[i - 1])) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h.size() >= 3 ? h : std::vector<Point2>{};
}

std::string line_text(int line) { return line > 0 ? "line " + std::to_string(line) + ": " : ""; }

}  // namespace

VisibilityGraph2d::VisibilityGraph2d(const SceneDesc& scene) {
  if (scene.dim != 2) throw std::invalid_argument("visibility graph: the scene is not 2D");
  if (scene.robot != SceneDesc::RobotKind::point) {
    throw std::invalid_argument("visibility graph: only a point robot is supported");
  }
  for (int i = 0; i < 2; ++i) {
    lo_[i] = scene.lo[i];
    hi_[i] = scene.hi[i];
    if (!(lo_[i] < hi_[i])) throw std::invalid_argument("visibility graph: empty bounds");
  }
  const double size = std::max(hi_[0] - lo_[0], hi_[1] - lo_[1]);
  tol_ = kRelativeTol * std::max(size, std::max(std::abs(lo_[0]), std::abs(lo_[1])));

  for (const ShapeDesc& s : scene.obstacles) {
    std::vector<Point2> pts;
    switch (s.kind) {
      case ShapeDesc::Kind::box: {
        const double hx = s.size[0] / 2, hy = s.size[1] / 2;
        const double x = s.center[0], y = s.center[1];
        pts = {{x - hx, y - hy}, {x + hx, y - hy}, {x + hx, y + hy}, {x - hx, y + hy}};
        break;
      }
      case ShapeDesc::Kind::oriented_box: {
        // Row-major rotation, columns are the box axes; 2D uses the top-left 2x2 block.
        const double ax = s.rotation[0], ay = s.rotation[3];
        const double bx = s.rotation[1], by = s.rotation[4];
        const double hx = s.size[0] / 2, hy = s.size[1] / 2;
        for (const auto& [u, v] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
          pts.push_back(
              {s.center[0] + u * hx * ax + v * hy * bx, s.center[1] + u * hx * ay + v * hy * by});
        }
        break;
      }
      case ShapeDesc::Kind::polytope:
        for (std::size_t i = 0; i + 1 < s.vertices.size(); i += 2) {
          pts.push_back({s.vertices[i], s.vertices[i + 1]});
        }
        break;
      case ShapeDesc::Kind::sphere:
      case ShapeDesc::Kind::capsule:
      case ShapeDesc::Kind::cylinder:
        throw std::invalid_argument(line_text(s.line) +
                                    "visibility graph: discs and capsules are not polygons (only "
                                    "box, obox and polygon obstacles have an exact optimum here)");
    }
    add_polygon(std::move(pts), s.line);
  }
  scene_obstacles_ = polys_.size();
  build_grid();
  build_nodes();
}

void VisibilityGraph2d::add_polygon(std::vector<Point2> points, int line) {
  const std::vector<Point2> h = convex_hull(std::move(points), tol_);
  if (h.empty()) {
    throw std::invalid_argument(line_text(line) +
                                "visibility graph: degenerate obstacle (no area)");
  }
  Poly o;
  o.first = static_cast<std::uint32_t>(vx_.size());
  o.count = static_cast<std::uint32_t>(h.size());
  o.xmin = o.ymin = kInf;
  o.xmax = o.ymax = -kInf;
  for (const Point2& p : h) {
    vx_.push_back(p.x);
    vy_.push_back(p.y);
    o.cx += p.x;
    o.cy += p.y;
    o.xmin = std::min(o.xmin, p.x);
    o.xmax = std::max(o.xmax, p.x);
    o.ymin = std::min(o.ymin, p.y);
    o.ymax = std::max(o.ymax, p.y);
  }
  o.cx /= static_cast<double>(h.size());
  o.cy /= static_cast<double>(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Point2& a = h[i];
    const Point2& b = h[(i + 1) % h.size()];
    const double ex = b.x - a.x, ey = b.y - a.y, len = std::hypot(ex, ey);
    nx_.push_back(ey / len);
    ny_.push_back(-ex / len);
    nc_.push_back((ey * a.x - ex * a.y) / len);
    edge_angle_.push_back(wrap_2pi(std::atan2(ey, ex)));
  }
  polys_.push_back(o);
}

void VisibilityGraph2d::build_grid() {
  const double w = hi_[0] - lo_[0], h = hi_[1] - lo_[1];
  // About one obstacle per cell: segment walks then touch few obstacles, and the sweep's rings
  // grow in small steps.
  const double n = std::max(1.0, static_cast<double>(scene_obstacles_));
  const double target = std::max(w, h) / std::sqrt(n);
  const int in_x = std::clamp(static_cast<int>(std::ceil(w / target)), 1, 2048);
  const int in_y = std::clamp(static_cast<int>(std::ceil(h / target)), 1, 2048);
  cell_w_ = w / in_x;
  cell_h_ = h / in_y;
  nx_cells_ = in_x + 2;
  ny_cells_ = in_y + 2;
  origin_[0] = lo_[0] - cell_w_;
  origin_[1] = lo_[1] - cell_h_;

  // The outside of the bounds, as one ring of closed rectangles that meet the bounds exactly.
  auto xb = [&](int i) {
    if (i <= 0) return lo_[0] - cell_w_;
    if (i >= nx_cells_) return hi_[0] + cell_w_;
    if (i == nx_cells_ - 1) return hi_[0];
    return lo_[0] + (i - 1) * cell_w_;
  };
  auto yb = [&](int j) {
    if (j <= 0) return lo_[1] - cell_h_;
    if (j >= ny_cells_) return hi_[1] + cell_h_;
    if (j == ny_cells_ - 1) return hi_[1];
    return lo_[1] + (j - 1) * cell_h_;
  };
  for (int j = 0; j < ny_cells_; ++j) {
    for (int i = 0; i < nx_cells_; ++i) {
      if (i != 0 && j != 0 && i != nx_cells_ - 1 && j != ny_cells_ - 1) continue;
      add_polygon({{xb(i), yb(j)}, {xb(i + 1), yb(j)}, {xb(i + 1), yb(j + 1)}, {xb(i), yb(j + 1)}},
                  0);
    }
  }

  const std::size_t cells =
      static_cast<std::size_t>(nx_cells_) * static_cast<std::size_t>(ny_cells_);
  std::vector<std::uint32_t> count(cells + 1, 0);
  auto each_cell = [&](const Poly& o, auto&& f) {
    const int i0 = cell_x(o.xmin - tol_), i1 = cell_x(o.xmax + tol_);
    const int j0 = cell_y(o.ymin - tol_), j1 = cell_y(o.ymax + tol_);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i)
        f(static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_cells_) +
          static_cast<std::size_t>(i));
    }
  };
  for (const Poly& o : polys_) each_cell(o, [&](std::size_t c) { ++count[c + 1]; });
  for (std::size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
  cell_poly_begin_ = count;
  cell_polys_.assign(count[cells], 0);
  for (std::size_t k = 0; k < polys_.size(); ++k) {
    each_cell(polys_[k],
              [&](std::size_t c) { cell_polys_[count[c]++] = static_cast<std::uint32_t>(k); });
  }
  poly_stamp_.assign(polys_.size(), 0);
}

int VisibilityGraph2d::cell_x(double x) const {
  const double f = std::floor((x - origin_[0]) / cell_w_);
  return static_cast<int>(std::clamp(f, 0.0, static_cast<double>(nx_cells_ - 1)));
}

int VisibilityGraph2d::cell_y(double y) const {
  const double f = std::floor((y - origin_[1]) / cell_h_);
  return static_cast<int>(std::clamp(f, 0.0, static_cast<double>(ny_cells_ - 1)));
}

VisibilityGraph2d::Where VisibilityGraph2d::classify(const Poly& o, double px, double py,
                                                     Arc& sector) const {
  bool on = false;
  double s = 0, l = 0;
  for (std::uint32_t k = o.first; k < o.first + o.count; ++k) {
    const double d = nx_[k] * px + ny_[k] * py - nc_[k];
    if (d > tol_) return Where::outside;
    if (d < -tol_) continue;
    // On edge k: the inside is the half-plane left of the edge direction.
    if (!on) {
      s = edge_angle_[k];
      l = kPi;
      on = true;
    } else if (!intersect_arcs(s, l, edge_angle_[k], kPi, s, l)) {
      l = 0;  // only numerically possible: a sliver polygon
    }
  }
  if (!on) return Where::inside;
  sector = Arc{s, l};
  return Where::boundary;
}

void VisibilityGraph2d::covered_sectors(double px, double py, std::vector<Arc>& out,
                                        bool& full) const {
  out.clear();
  full = false;
  if (px < lo_[0] - tol_ || px > hi_[0] + tol_ || py < lo_[1] - tol_ || py > hi_[1] + tol_) {
    full = true;
    return;
  }
  const std::size_t c = static_cast<std::size_t>(cell_y(py)) * static_cast<std::size_t>(nx_cells_) +
                        static_cast<std::size_t>(cell_x(px));
  for (std::uint32_t k = cell_poly_begin_[c]; k < cell_poly_begin_[c + 1]; ++k) {
    const Poly& o = polys_[cell_polys_[k]];
    if (px < o.xmin - tol_ || px > o.xmax + tol_ || py < o.ymin - tol_ || py > o.ymax + tol_) {
      continue;
    }
    Arc a;
    switch (classify(o, px, py, a)) {
      case Where::outside:
        break;
      case Where::inside:
        full = true;
        return;
      case Where::boundary:
        out.push_back(a);
        break;
    }
  }
}

// The widest arc of free directions, i.e. the widest gap between the covered arcs. false if
// there is none (the covered arcs close the circle).
bool VisibilityGraph2d::largest_free_arc(std::vector<Arc>& sectors, Arc& free_arc) const {
  if (sectors.empty()) {
    free_arc = Arc{0, kTwoPi};
    return true;
  }
  std::vector<std::pair<double, double>> iv;
  for (const Arc& a : sectors) {
    const double e = a.start + a.length;
    if (e > kTwoPi) {
      iv.emplace_back(a.start, kTwoPi);
      iv.emplace_back(0.0, e - kTwoPi);
    } else {
      iv.emplace_back(a.start, e);
    }
  }
  std::sort(iv.begin(), iv.end());
  std::vector<std::pair<double, double>> merged;
  for (const auto& v : iv) {
    if (!merged.empty() && v.first <= merged.back().second + kAngleTol) {
      merged.back().second = std::max(merged.back().second, v.second);
    } else {
      merged.push_back(v);
    }
  }
  double best = -1;
  for (std::size_t i = 0; i < merged.size(); ++i) {
    const double from = merged[i].second;
    const double to = i + 1 < merged.size() ? merged[i + 1].first : merged[0].first + kTwoPi;
    if (to - from > best) {
      best = to - from;
      free_arc = Arc{wrap_2pi(from), to - from};
    }
  }
  return best > kAngleTol;
}

void VisibilityGraph2d::build_nodes() {
  std::vector<Point2> corners;
  for (std::size_t k = 0; k < scene_obstacles_; ++k) {
    const Poly& o = polys_[k];
    for (std::uint32_t v = o.first; v < o.first + o.count; ++v) {
      if (vx_[v] < lo_[0] - tol_ || vx_[v] > hi_[0] + tol_ || vy_[v] < lo_[1] - tol_ ||
          vy_[v] > hi_[1] + tol_) {
        continue;
      }
      corners.push_back({vx_[v], vy_[v]});
    }
  }
  std::sort(corners.begin(), corners.end(), [](const Point2& a, const Point2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  corners.erase(
      std::unique(corners.begin(), corners.end(),
                  [](const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; }),
      corners.end());
  std::vector<Arc> sectors;
  for (const Point2& p : corners) {
    bool full = false;
    covered_sectors(p.x, p.y, sectors, full);
    Arc free_arc;
    if (full || !largest_free_arc(sectors, free_arc)) continue;
    if (free_arc.length <= kPi + kAngleTol) continue;  // no shortest path bends here
    node_x_.push_back(p.x);
    node_y_.push_back(p.y);
    const Arc blocked{wrap_2pi(free_arc.start + free_arc.length), kTwoPi - free_arc.length};
    blocked_from_x_.push_back(std::cos(blocked.start));
    blocked_from_y_.push_back(std::sin(blocked.start));
    blocked_to_x_.push_back(std::cos(blocked.start + blocked.length));
    blocked_to_y_.push_back(std::sin(blocked.start + blocked.length));
  }

  const std::size_t cells =
      static_cast<std::size_t>(nx_cells_) * static_cast<std::size_t>(ny_cells_);
  std::vector<std::uint32_t> count(cells + 1, 0);
  auto cell_of = [&](std::size_t n) {
    return static_cast<std::size_t>(cell_y(node_y_[n])) * static_cast<std::size_t>(nx_cells_) +
           static_cast<std::size_t>(cell_x(node_x_[n]));
  };
  for (std::size_t n = 0; n < node_x_.size(); ++n) ++count[cell_of(n) + 1];
  for (std::size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
  cell_node_begin_ = count;
  cell_nodes_.assign(count[cells], 0);
  for (std::size_t n = 0; n < node_x_.size(); ++n) {
    cell_nodes_[count[cell_of(n)]++] = static_cast<std::uint32_t>(n);
  }
}

bool VisibilityGraph2d::in_union_interior(Point2 p) const {
  if (p.x < lo_[0] - tol_ || p.x > hi_[0] + tol_ || p.y < lo_[1] - tol_ || p.y > hi_[1] + tol_) {
    return true;
  }
  std::vector<Arc> sectors;
  bool full = false;
  covered_sectors(p.x, p.y, sectors, full);
  Arc free_arc;
  return full || !largest_free_arc(sectors, free_arc);
}

// Calls visit(cell index) for every grid cell the segment passes through (Amanatides & Woo);
// stops early when visit returns false. Polygons are registered in every cell their bounding
// box reaches within tol_, so a walk that rounds past a cell corner still meets them.
template <class Visit>
void VisibilityGraph2d::for_cells_on_segment(double ax, double ay, double bx, double by,
                                             Visit&& visit) const {
  int i = cell_x(ax), j = cell_y(ay);
  const double dx = bx - ax, dy = by - ay;
  const int si = dx > 0 ? 1 : (dx < 0 ? -1 : 0);
  const int sj = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
  double tx = kInf, ty = kInf, dtx = kInf, dty = kInf;
  if (si != 0) {
    const double edge = origin_[0] + (i + (si > 0 ? 1 : 0)) * cell_w_;
    tx = (edge - ax) / dx;
    dtx = cell_w_ / std::abs(dx);
  }
  if (sj != 0) {
    const double edge = origin_[1] + (j + (sj > 0 ? 1 : 0)) * cell_h_;
    ty = (edge - ay) / dy;
    dty = cell_h_ / std::abs(dy);
  }
  for (int guard = nx_cells_ + ny_cells_ + 2; guard > 0; --guard) {
    if (!visit(static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_cells_) +
               static_cast<std::size_t>(i))) {
      return;
    }
    if (std::min(tx, ty) > 1) return;
    if (tx < ty) {
      i += si;
      tx += dtx;
    } else {
      j += sj;
      ty += dty;
    }
    if (i < 0 || j < 0 || i >= nx_cells_ || j >= ny_cells_) return;
  }
}

bool VisibilityGraph2d::segment_valid(Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len = std::hypot(dx, dy);
  if (len <= tol_) return true;
  if (++stamp_ == 0) {
    std::fill(poly_stamp_.begin(), poly_stamp_.end(), 0);
    stamp_ = 1;
  }
  contacts_.clear();
  const double sxmin = std::min(a.x, b.x) - tol_, sxmax = std::max(a.x, b.x) + tol_;
  const double symin = std::min(a.y, b.y) - tol_, symax = std::max(a.y, b.y) + tol_;
  bool blocked = false;
  for_cells_on_segment(a.x, a.y, b.x, b.y, [&](std::size_t c) {
    for (std::uint32_t k = cell_poly_begin_[c]; k < cell_poly_begin_[c + 1]; ++k) {
      const std::uint32_t id = cell_polys_[k];
      if (poly_stamp_[id] == stamp_) continue;
      poly_stamp_[id] = stamp_;
      const Poly& o = polys_[id];
      if (o.xmax < sxmin || o.xmin > sxmax || o.ymax < symin || o.ymin > symax) continue;
      // Clip the segment to the closed polygon grown by tol_ (Cyrus-Beck).
      double t0 = 0, t1 = 1;
      bool hit = true;
      for (std::uint32_t e = o.first; e < o.first + o.count && hit; ++e) {
        const double num = nc_[e] + tol_ - (nx_[e] * a.x + ny_[e] * a.y);
        const double den = nx_[e] * dx + ny_[e] * dy;
        if (den == 0) {
          hit = num >= 0;
        } else if (den > 0) {
          t1 = std::min(t1, num / den);
        } else {
          t0 = std::max(t0, num / den);
        }
        if (t0 > t1) hit = false;
      }
      if (!hit) continue;
      // A chord of a convex polygon lies in one edge or its inside is in the interior.
      const double tm = (t0 + t1) / 2;
      const double mx = a.x + tm * dx, my = a.y + tm * dy;
      double depth = -kInf;
      for (std::uint32_t e = o.first; e < o.first + o.count; ++e) {
        depth = std::max(depth, nx_[e] * mx + ny_[e] * my - nc_[e]);
      }
      if (depth < -tol_) {
        blocked = true;
        return false;
      }
      contacts_.push_back({id, t0, t1});
    }
    return true;
  });
  if (blocked) return false;
  if (contacts_.empty()) return true;

  // Only boundary contacts are left: apply the local rule at each of them and in between.
  breaks_.clear();
  breaks_.push_back(0);
  breaks_.push_back(1);
  // A boundary contact is a touched vertex or a stretch along an edge between two vertices (or
  // the segment's ends), so the vertices near the segment are all the places where it changes.
  // (The clipped interval itself is padded by tol_ / sin(angle) and would misplace them.)
  for (const Contact& c : contacts_) {
    const Poly& o = polys_[c.poly];
    for (std::uint32_t v = o.first; v < o.first + o.count; ++v) {
      const double t =
          std::clamp(((vx_[v] - a.x) * dx + (vy_[v] - a.y) * dy) / (len * len), 0.0, 1.0);
      if (std::hypot(a.x + t * dx - vx_[v], a.y + t * dy - vy_[v]) <= tol_) breaks_.push_back(t);
    }
  }
  std::sort(breaks_.begin(), breaks_.end());
  const double dt = tol_ / len;
  std::size_t kept = 1;
  for (std::size_t i = 1; i < breaks_.size(); ++i) {
    if (breaks_[i] - breaks_[kept - 1] > dt) breaks_[kept++] = breaks_[i];
  }
  breaks_.resize(kept);
  if (1 - breaks_.back() <= dt) breaks_.back() = 1;

  const double theta = std::atan2(dy, dx);
  auto rule_holds = [&](double t) {
    const double px = a.x + t * dx, py = a.y + t * dy;
    sectors_.clear();
    for (const Contact& c : contacts_) {
      if (t < c.t0 - dt || t > c.t1 + dt) continue;
      Arc s;
      switch (classify(polys_[c.poly], px, py, s)) {
        case Where::outside:
          break;
        case Where::inside:
          return false;
        case Where::boundary:
          sectors_.push_back(s);
          break;
      }
    }
    // Arriving along theta + pi and leaving along theta is the limit of free paths iff one of
    // the two open half-circles between those directions is free of covered arcs.
    bool left = false, right = false;
    for (const Arc& s : sectors_) {
      const double rel = wrap_2pi(s.start - theta);
      left = left || overlap(rel, s.length, 0, kPi) > kAngleTol;
      right = right || overlap(rel, s.length, kPi, kTwoPi) > kAngleTol;
    }
    return !(left && right);
  };
  for (std::size_t i = 0; i + 1 < breaks_.size(); ++i) {
    if (i > 0 && !rule_holds(breaks_[i])) return false;
    if (!rule_holds((breaks_[i] + breaks_[i + 1]) / 2)) return false;
  }
  return true;
}

// Shortest paths bend only around the union, so an edge that enters or leaves a corner must keep
// the corner's blocked arc (less than pi wide) on one side of its line: neither the direction
// (dx, dy) (length len) nor its opposite may lie strictly inside the arc.
bool VisibilityGraph2d::cuts_corner(std::int32_t node, double dx, double dy, double len) const {
  const auto k = static_cast<std::size_t>(node);
  const double sx = blocked_from_x_[k], sy = blocked_from_y_[k];
  const double ex = blocked_to_x_[k], ey = blocked_to_y_[k];
  const double tol = kAngleTol * len;
  const double c1 = sx * dy - sy * dx;  // > 0: (dx, dy) is counter-clockwise of the arc start
  const double c2 = dx * ey - dy * ex;  // > 0: (dx, dy) is clockwise of the arc end
  return (c1 > tol && c2 > tol) || (c1 < -tol && c2 < -tol);
}

ShortestPath2d VisibilityGraph2d::shortest_path(Point2 start, Point2 goal) {
  ShortestPath2d out;
  out.cost = kInf;
  if (in_union_interior(start) || in_union_interior(goal)) return out;

  const auto n = static_cast<std::int32_t>(node_x_.size());
  const std::int32_t s_id = n, g_id = n + 1;
  auto px = [&](std::int32_t v) {
    return v < n ? node_x_[static_cast<std::size_t>(v)] : (v == s_id ? start.x : goal.x);
  };
  auto py = [&](std::int32_t v) {
    return v < n ? node_y_[static_cast<std::size_t>(v)] : (v == s_id ? start.y : goal.y);
  };
  auto h = [&](std::int32_t v) {
    const double dx = px(v) - goal.x, dy = py(v) - goal.y;
    return std::sqrt(dx * dx + dy * dy);
  };

  const auto total = static_cast<std::size_t>(n) + 2;
  std::vector<double> g(total, kInf);
  std::vector<std::int32_t> parent(total, -1);
  std::vector<std::uint8_t> closed(total, 0);
  using Entry = std::pair<double, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  g[static_cast<std::size_t>(s_id)] = 0;
  open.push({h(s_id), s_id});

  const int goal_cell_x = cell_x(goal.x), goal_cell_y = cell_y(goal.y);
  const double ring_step = std::min(cell_w_, cell_h_);
  struct Event {
    double key;
    std::int32_t kind;  // 0: node (before obstacles at equal keys), 1: obstacle
    std::int32_t id;
    bool operator>(const Event& o) const { return key > o.key || (key == o.key && kind > o.kind); }
  };
  std::vector<Event> events;  // a min-heap on (key, kind)
  auto later = [](const Event& a, const Event& b) { return a > b; };
  Occlusion occlusion;
  std::vector<std::uint32_t> seen(polys_.size(), 0);
  std::uint32_t sweep = 0;

  while (!open.empty()) {
    const std::int32_t u = open.top().second;
    open.pop();
    const auto uz = static_cast<std::size_t>(u);
    if (closed[uz]) continue;
    closed[uz] = 1;
    ++out.expanded;
    if (u == g_id) break;

    // The sweep: rings of cells around u, nearest first. An event is handled once no cell left
    // can hold anything nearer (cells in ring r + 1 are at least r * ring_step away).
    const double ux = px(u), uy = py(u);
    const int ci = cell_x(ux), cj = cell_y(uy);
    ++sweep;
    occlusion.clear();
    events.clear();
    auto push = [&](const Event& e) {
      events.push_back(e);
      std::push_heap(events.begin(), events.end(), later);
    };
    // The geometric filters that do not depend on the sweep run before a node joins the heap:
    // closed nodes, no improvement, and edges not tangent to the union at both ends.
    auto offer = [&](std::int32_t v, double vx, double vy) {
      const auto vz = static_cast<std::size_t>(v);
      if (closed[vz]) return;
      const double dx = vx - ux, dy = vy - uy;
      const double d = std::sqrt(dx * dx + dy * dy);
      if (!(g[uz] + d < g[vz])) return;
      if (u < n && cuts_corner(u, dx, dy, d)) return;
      if (v < n && cuts_corner(v, dx, dy, d)) return;
      push({d, 0, v});
    };
    auto push_cell = [&](int i, int j) {
      const std::size_t c = static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_cells_) +
                            static_cast<std::size_t>(i);
      for (std::uint32_t k = cell_poly_begin_[c]; k < cell_poly_begin_[c + 1]; ++k) {
        const std::uint32_t id = cell_polys_[k];
        if (seen[id] == sweep) continue;
        seen[id] = sweep;
        const Poly& o = polys_[id];
        double far2 = 0;
        for (std::uint32_t v = o.first; v < o.first + o.count; ++v) {
          const double dx = vx_[v] - ux, dy = vy_[v] - uy;
          far2 = std::max(far2, dx * dx + dy * dy);
        }
        push({std::sqrt(far2), 1, static_cast<std::int32_t>(id)});
      }
      for (std::uint32_t k = cell_node_begin_[c]; k < cell_node_begin_[c + 1]; ++k) {
        const std::uint32_t v = cell_nodes_[k];
        offer(static_cast<std::int32_t>(v), node_x_[v], node_y_[v]);
      }
      if (i == goal_cell_x && j == goal_cell_y) offer(g_id, goal.x, goal.y);
    };
    auto handle = [&](const Event& e) {
      if (e.kind == 1) {
        const Poly& o = polys_[static_cast<std::size_t>(e.id)];
        double lo = 0, hi = 0;
        angular_range(ux, uy, o.cx, o.cy, &vx_[o.first], &vy_[o.first], o.count, tol_, lo, hi);
        occlusion.insert(lo, hi);
        return;
      }
      const std::int32_t v = e.id;
      const auto vz = static_cast<std::size_t>(v);
      const double cost = g[uz] + e.key;
      if (!(cost < g[vz])) return;
      const double vx = px(v), vy = py(v);
      if (occlusion.hides(pseudo_angle(vx - ux, vy - uy))) return;
      ++out.edge_tests;
      if (!segment_valid({ux, uy}, {vx, vy})) return;
      g[vz] = cost;
      parent[vz] = u;
      open.push({cost + h(v), v});
    };
    if (u < n) {
      // Directions no tangent edge leaves u along: the corner's blocked arc and its opposite.
      // Hiding them up front lets the sweep stop as soon as the rest is hidden.
      const double from = pseudo_angle(blocked_from_x_[uz], blocked_from_y_[uz]);
      double to = pseudo_angle(blocked_to_x_[uz], blocked_to_y_[uz]);
      if (to < from) to += kTurn;
      occlusion.insert(from, to);
      occlusion.insert(from + kHalf, to + kHalf);
    }
    // Cells of ring r are at least (r - 1) * ring_step away, beyond every obstacle inserted so
    // far: a cell whose directions are all hidden holds nothing visible and is skipped, and a
    // ring of such cells ends the sweep. (Its obstacles still come in through visible cells.)
    auto cell_hidden = [&](int i, int j) {
      const double x0 = origin_[0] + i * cell_w_, y0 = origin_[1] + j * cell_h_;
      const double xs[4] = {x0, x0 + cell_w_, x0 + cell_w_, x0};
      const double ys[4] = {y0, y0, y0 + cell_h_, y0 + cell_h_};
      double lo = 0, hi = 0;
      angular_range(ux, uy, x0 + cell_w_ / 2, y0 + cell_h_ / 2, xs, ys, 4, 0, lo, hi);
      return occlusion.hides_range(lo, hi);
    };
    for (int r = 0;; ++r) {
      const int i0 = ci - r, i1 = ci + r, j0 = cj - r, j1 = cj + r;
      const bool last = i0 <= 0 && j0 <= 0 && i1 >= nx_cells_ - 1 && j1 >= ny_cells_ - 1;
      bool visible = false;
      auto visit = [&](int i, int j) {
        if (r >= 2 && cell_hidden(i, j)) return;
        visible = true;
        push_cell(i, j);
      };
      for (int j = std::max(j0, 0); j <= std::min(j1, ny_cells_ - 1); ++j) {
        if (j == j0 || j == j1) {
          for (int i = std::max(i0, 0); i <= std::min(i1, nx_cells_ - 1); ++i) visit(i, j);
        } else {
          if (i0 >= 0) visit(i0, j);
          if (i1 < nx_cells_) visit(i1, j);
        }
      }
      const double reach = (last || !visible) ? kInf : r * ring_step;
      while (!events.empty() && events.front().key <= reach && !occlusion.full()) {
        std::pop_heap(events.begin(), events.end(), later);
        const Event e = events.back();
        events.pop_back();
        handle(e);
      }
      if (last || !visible || occlusion.full()) break;
    }
  }

  if (!closed[static_cast<std::size_t>(g_id)]) return out;
  out.cost = g[static_cast<std::size_t>(g_id)];
  for (std::int32_t v = g_id; v != -1; v = parent[static_cast<std::size_t>(v)]) {
    out.path.push_back({px(v), py(v)});
  }
  std::reverse(out.path.begin(), out.path.end());
  return out;
}

ShortestPath2d optimal_path_2d(const SceneDesc& scene) {
  VisibilityGraph2d vg(scene);
  return vg.shortest_path({scene.start[0], scene.start[1]}, {scene.goal[0], scene.goal[1]});
}

double optimal_cost_2d(const SceneDesc& scene) { return optimal_path_2d(scene).cost; }

}  // namespace ibrrt::host
