// Exact optima of scenes (see optimum_3d.hpp for the model): the convex portal problem, the
// wall-and-hole chamber decomposition of 3D box scenes, the 2D reduction of a box robot, and the
// polygonal brackets.
#include "optimum/optimum_3d.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "optimum/visibility_graph.hpp"

namespace ibrrt::host {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------------------
// The convex portal problem.

// Projected Newton's constants: Armijo fraction, the width of the epsilon-active set (times the
// problem size), and iteration caps that a well-posed problem never reaches (it converges
// quadratically once the active set is found: ~10-30 iterations).
constexpr double kArmijo = 1e-4;
constexpr double kActiveWidth = 1e-4;
constexpr int kMaxNewton = 500;
constexpr int kMaxHalvings = 60;
// Segment smoothing sqrt(|d|^2 + delta^2), delta this times the problem size, from the first
// to the last stage of the continuation: the last is far below the 1e-9 the optimum is wanted
// to (the length at its minimum exceeds the true minimum by ~delta per zero-length segment),
// and large enough for 1/delta to stay within double precision.
constexpr double kSmoothing = 1e-11;
constexpr double kFirstSmoothing = 1e-3;
// The dual bound: segments shorter than this (times the size) get a chosen multiplier, and a
// coordinate this near a bound counts as on it.
constexpr double kShortSegment = 1e-7;
constexpr double kAtBound = 1e-9;
// A change of f within this many times |f| is rounding.
constexpr double kFlat = 1e-14;

// Cholesky of the n x n matrix a (row-major, lower triangle used) in place; false if not
// positive definite to working precision.
bool cholesky(std::vector<double>& a, std::size_t n) {
  for (std::size_t j = 0; j < n; ++j) {
    double d = a[j * n + j];
    for (std::size_t k = 0; k < j; ++k) d -= a[j * n + k] * a[j * n + k];
    if (!(d > 0)) return false;
    d = std::sqrt(d);
    a[j * n + j] = d;
    for (std::size_t i = j + 1; i < n; ++i) {
      double s = a[i * n + j];
      for (std::size_t k = 0; k < j; ++k) s -= a[i * n + k] * a[j * n + k];
      a[i * n + j] = s / d;
    }
  }
  return true;
}

void cholesky_solve(const std::vector<double>& l, std::size_t n, std::vector<double>& b) {
  for (std::size_t i = 0; i < n; ++i) {
    double s = b[i];
    for (std::size_t k = 0; k < i; ++k) s -= l[i * n + k] * b[k];
    b[i] = s / l[i * n + i];
  }
  for (std::size_t i = n; i-- > 0;) {
    double s = b[i];
    for (std::size_t k = i + 1; k < n; ++k) s -= l[k * n + i] * b[k];
    b[i] = s / l[i * n + i];
  }
}

class PortalProblem {
 public:
  PortalProblem(const Point3& start, const Point3& goal, std::span<const Box3> portals)
      : start_(start), goal_(goal), k_(portals.size()) {
    double size = std::hypot(goal[0] - start[0], goal[1] - start[1], goal[2] - start[2]);
    lo_.resize(3 * k_);
    hi_.resize(3 * k_);
    for (std::size_t i = 0; i < k_; ++i) {
      for (std::size_t c = 0; c < 3; ++c) {
        lo_[3 * i + c] = portals[i].lo[c];
        hi_[3 * i + c] = portals[i].hi[c];
        if (!(portals[i].lo[c] <= portals[i].hi[c])) {
          throw std::invalid_argument("shortest_portal_path: a portal has lo > hi");
        }
        size = std::max(
            {size, std::abs(portals[i].lo[c] - start[c]), std::abs(portals[i].hi[c] - start[c])});
      }
    }
    size_ = std::max(size, 1e-300);
    delta_ = kSmoothing * size_;
    free_pos_.assign(3 * k_, -1);
    for (std::size_t v = 0; v < 3 * k_; ++v) {
      if (lo_[v] < hi_[v]) {
        free_pos_[v] = static_cast<std::int64_t>(free_.size());
        free_.push_back(v);
      }
    }
  }

  std::size_t vars() const { return 3 * k_; }
  double size() const { return size_; }
  double delta() const { return delta_; }
  void set_smoothing(double relative) { delta_ = relative * size_; }
  double lo(std::size_t v) const { return lo_[v]; }
  double hi(std::size_t v) const { return hi_[v]; }
  const std::vector<std::size_t>& free_vars() const { return free_; }
  std::int64_t free_pos(std::size_t v) const { return free_pos_[v]; }

  // Point j of the polyline: 0 the start, 1..k the portals, k + 1 the goal.
  const double* point(const std::vector<double>& x, std::size_t j) const {
    if (j == 0) return start_.data();
    if (j == k_ + 1) return goal_.data();
    return &x[3 * (j - 1)];
  }

  // Smoothed length; also the true length and, if grad is given, the smoothed gradient.
  double eval(const std::vector<double>& x, double* length, std::vector<double>* grad) const {
    double f = 0, len = 0;
    if (grad != nullptr) grad->assign(3 * k_, 0.0);
    for (std::size_t j = 0; j <= k_; ++j) {
      const double* a = point(x, j);
      const double* b = point(x, j + 1);
      const double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      const double phi = std::sqrt(dd + delta_ * delta_);
      f += phi;
      len += std::sqrt(dd);
      if (grad == nullptr) continue;
      for (std::size_t c = 0; c < 3; ++c) {
        if (j >= 1) (*grad)[3 * (j - 1) + c] -= d[c] / phi;
        if (j + 1 <= k_) (*grad)[3 * j + c] += d[c] / phi;
      }
    }
    if (length != nullptr) *length = len;
    return f;
  }

  // The Hessian of the smoothed length restricted to the variables of `pos` (pos[v] >= 0:
  // row pos[v]), into h (m x m, row-major).
  void hessian(const std::vector<double>& x, const std::vector<std::int64_t>& pos, std::size_t m,
               std::vector<double>& h) const {
    h.assign(m * m, 0.0);
    auto add = [&](std::size_t va, std::size_t vb, double value) {
      const std::int64_t ra = pos[va], rb = pos[vb];
      if (ra < 0 || rb < 0) return;
      h[static_cast<std::size_t>(ra) * m + static_cast<std::size_t>(rb)] += value;
    };
    for (std::size_t j = 0; j <= k_; ++j) {
      const double* a = point(x, j);
      const double* b = point(x, j + 1);
      const double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const double phi2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2] + delta_ * delta_;
      const double phi = std::sqrt(phi2);
      for (std::size_t r = 0; r < 3; ++r) {
        for (std::size_t c = 0; c < 3; ++c) {
          const double mrc = ((r == c ? 1.0 : 0.0) - d[r] * d[c] / phi2) / phi;
          // Segment j joins point j (variable block j - 1) and point j + 1 (block j).
          if (j >= 1) add(3 * (j - 1) + r, 3 * (j - 1) + c, mrc);
          if (j + 1 <= k_) add(3 * j + r, 3 * j + c, mrc);
          if (j >= 1 && j + 1 <= k_) {
            add(3 * (j - 1) + r, 3 * j + c, -mrc);
            add(3 * j + r, 3 * (j - 1) + c, -mrc);
          }
        }
      }
    }
  }

  std::size_t segments() const { return k_ + 1; }

 private:
  Point3 start_, goal_;
  std::size_t k_;
  std::vector<double> lo_, hi_;
  std::vector<std::size_t> free_;
  std::vector<std::int64_t> free_pos_;
  double size_ = 1, delta_ = 0;
};

double clamp(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

// A lower bound on the minimum of the (unsmoothed) length, valid at any x: the Lagrangian dual
// of min sum |d_j(x)| over the portals, sum |d| = max over unit-ball u of sum u_j . d_j, gives
//   min f >= sum_j u_j . d_j(x) - FW(c),   c = the gradient of sum_j u_j . d_j in x,
// for every u with |u_j| <= 1, where FW(c) = max over the portals of c . (x - y). The bound is
// tight at the minimum with u_j = d_j / |d_j|; where a segment has (almost) zero length (two
// portals touch) any u_j in the ball is allowed, and it is chosen, coordinate by coordinate,
// to satisfy the optimality conditions of its two end points as far as the ball permits.
double certified_lower(const PortalProblem& p, const std::vector<double>& x) {
  const std::size_t segs = p.segments();
  const std::size_t k = segs - 1;
  const double tau = kShortSegment * p.size();  // shorter: u_j is chosen, not d_j / |d_j|
  const double at_bound = kAtBound * p.size();  // this near a bound: on it
  std::vector<std::array<double, 3>> d(segs), u(segs);
  std::vector<double> len(segs);
  for (std::size_t j = 0; j < segs; ++j) {
    const double* a = p.point(x, j);
    const double* b = p.point(x, j + 1);
    for (std::size_t c = 0; c < 3; ++c) d[j][c] = b[c] - a[c];
    len[j] = std::sqrt(d[j][0] * d[j][0] + d[j][1] * d[j][1] + d[j][2] * d[j][2]);
    for (std::size_t c = 0; c < 3; ++c) u[j][c] = len[j] > tau ? d[j][c] / len[j] : 0.0;
  }
  // Where point q (1..k) sits in coordinate c: -1 at its lower bound, +1 upper, 0 inside,
  // 2 fixed (a zero-width portal side).
  auto where = [&](std::size_t q, std::size_t c) {
    const std::size_t v = 3 * (q - 1) + c;
    if (!(p.lo(v) < p.hi(v))) return 2;
    if (x[v] - p.lo(v) <= at_bound) return -1;
    if (p.hi(v) - x[v] <= at_bound) return 1;
    return 0;
  };
  for (std::size_t j = 0; j < segs; ++j) {
    if (len[j] > tau) continue;
    for (std::size_t c = 0; c < 3; ++c) {
      // Point j (if a portal point) has gradient u[j-1] - u[j]; point j + 1 has u[j] - u[j+1].
      double lo = -1, hi = 1;
      if (j >= 1) {
        const double prev = u[j - 1][c];
        switch (where(j, c)) {
          case -1:
            hi = std::min(hi, prev);
            break;  // gradient >= 0
          case 1:
            lo = std::max(lo, prev);
            break;  // gradient <= 0
          case 0:
            lo = std::max(lo, prev);
            hi = std::min(hi, prev);
            break;
          default:
            break;
        }
      }
      if (j + 1 <= k) {
        const double next = u[j + 1][c];
        switch (where(j + 1, c)) {
          case -1:
            lo = std::max(lo, next);
            break;
          case 1:
            hi = std::min(hi, next);
            break;
          case 0:
            lo = std::max(lo, next);
            hi = std::min(hi, next);
            break;
          default:
            break;
        }
      }
      u[j][c] = lo <= hi ? clamp(0.0, lo, hi) : (lo + hi) / 2;
    }
    const double norm = std::sqrt(u[j][0] * u[j][0] + u[j][1] * u[j][1] + u[j][2] * u[j][2]);
    if (norm > 1) {
      for (double& v : u[j]) v /= norm;
    }
  }
  double value = 0;
  for (std::size_t j = 0; j < segs; ++j) {
    value += u[j][0] * d[j][0] + u[j][1] * d[j][1] + u[j][2] * d[j][2];
  }
  for (const std::size_t v : p.free_vars()) {
    const std::size_t q = v / 3 + 1, c = v % 3;  // point q, coordinate c
    const double g = u[q - 1][c] - u[q][c];
    value -= g > 0 ? g * (x[v] - p.lo(v)) : g * (x[v] - p.hi(v));
  }
  return value;
}

}  // namespace

PortalPath shortest_portal_path(const Point3& start, const Point3& goal,
                                std::span<const Box3> portals, double rel_tol, double cutoff) {
  PortalProblem p(start, goal, portals);
  const std::size_t k = portals.size();
  const std::size_t n = p.vars();
  // Start from the straight line, clamped into the portals.
  std::vector<double> x(n);
  for (std::size_t i = 0; i < k; ++i) {
    const double t = static_cast<double>(i + 1) / static_cast<double>(k + 1);
    for (std::size_t c = 0; c < 3; ++c) {
      x[3 * i + c] = clamp(start[c] + t * (goal[c] - start[c]), p.lo(3 * i + c), p.hi(3 * i + c));
    }
  }

  PortalPath r;
  r.cost = kInf;
  r.lower = -kInf;
  std::vector<double> grad, trial_grad, trial(n), h, rhs, dir(n);
  std::vector<std::int64_t> pos(n);
  bool done = false;
  // Continuation in the smoothing: where portals touch, the minimum has zero-length segments,
  // where the smoothed length's curvature is 1 / delta; each stage starts from the minimum of
  // the smoother one before, so that Newton stays in its quadratic range.
  for (double smoothing = kFirstSmoothing; !done; smoothing /= 10) {
    const bool last = smoothing <= kSmoothing * 1.5;
    p.set_smoothing(smoothing);
    double length = 0;
    double f = p.eval(x, &length, &grad);
    for (int stage_iterations = 0;; ++stage_iterations, ++r.iterations) {
      // Frank-Wolfe gap of the smoothed length, and the certified bound of the true one.
      double gap = 0, w = 0;
      for (const std::size_t v : p.free_vars()) {
        gap += grad[v] > 0 ? grad[v] * (x[v] - p.lo(v)) : grad[v] * (x[v] - p.hi(v));
        w = std::max(w, std::abs(x[v] - clamp(x[v] - grad[v], p.lo(v), p.hi(v))));
      }
      r.cost = length;
      r.lower = std::max(r.lower, certified_lower(p, x));
      if (cutoff >= 0 && r.lower > cutoff) {
        r.cut_off = done = true;
        break;
      }
      if (length - r.lower <= rel_tol * length) {
        done = true;
        break;
      }
      if (!last && gap <= p.delta()) break;  // close enough to warm-start the next stage
      if (stage_iterations >= kMaxNewton) break;

      // Epsilon-active set: variables at (or within eps of) a bound the gradient pushes out.
      const double eps = std::min(kActiveWidth * p.size(), w);
      std::size_t m = 0;
      std::fill(pos.begin(), pos.end(), -1);
      std::vector<std::size_t> active;
      for (const std::size_t v : p.free_vars()) {
        const bool at_lo = x[v] - p.lo(v) <= eps && grad[v] > 0;
        const bool at_hi = p.hi(v) - x[v] <= eps && grad[v] < 0;
        if (at_lo || at_hi) {
          active.push_back(v);
        } else {
          pos[v] = static_cast<std::int64_t>(m++);
        }
      }
      // Newton on the inactive variables; a diagonally scaled gradient step on the active ones.
      p.hessian(x, pos, m, h);
      double max_diag = 0;
      for (std::size_t i = 0; i < m; ++i) max_diag = std::max(max_diag, h[i * m + i]);
      rhs.assign(m, 0.0);
      for (const std::size_t v : p.free_vars()) {
        if (pos[v] >= 0) rhs[static_cast<std::size_t>(pos[v])] = -grad[v];
      }
      bool solved = m == 0;
      for (double mu = 0; !solved && mu <= max_diag; mu = mu == 0 ? 1e-12 * max_diag : mu * 100) {
        std::vector<double> l = h;
        for (std::size_t i = 0; i < m; ++i) l[i * m + i] += mu;
        if (cholesky(l, m)) {
          cholesky_solve(l, m, rhs);
          solved = true;
        }
      }
      std::fill(dir.begin(), dir.end(), 0.0);
      for (const std::size_t v : p.free_vars()) {
        if (pos[v] < 0) continue;
        dir[v] =
            solved ? rhs[static_cast<std::size_t>(pos[v])] : -grad[v] / std::max(max_diag, 1.0);
      }
      if (!active.empty()) {
        std::vector<std::int64_t> diag_pos(n, -1);
        for (std::size_t i = 0; i < active.size(); ++i)
          diag_pos[active[i]] = static_cast<std::int64_t>(i);
        std::vector<double> ha;
        p.hessian(x, diag_pos, active.size(), ha);
        for (std::size_t i = 0; i < active.size(); ++i) {
          const double dg = ha[i * active.size() + i];
          dir[active[i]] = -grad[active[i]] / (dg > 0 ? dg : 1.0);
        }
      }

      // Armijo along the projection arc.
      bool moved = false;
      double alpha = 1;
      for (int halving = 0; halving < kMaxHalvings; ++halving, alpha /= 2) {
        double predicted = 0;
        for (const std::size_t v : p.free_vars()) {
          trial[v] = clamp(x[v] + alpha * dir[v], p.lo(v), p.hi(v));
          predicted += pos[v] >= 0 ? -alpha * grad[v] * dir[v] : grad[v] * (x[v] - trial[v]);
        }
        for (std::size_t v = 0; v < n; ++v) {
          if (p.free_pos(v) < 0) trial[v] = x[v];
        }
        const double ft = p.eval(trial, nullptr, nullptr);
        bool accept = f - ft >= kArmijo * predicted && ft < f;
        if (!accept && halving == 0 && ft <= f + kFlat * std::abs(f)) {
          // Near the minimum the decrease falls below the rounding of f: take the full Newton
          // step if it still halves the projected gradient.
          p.eval(trial, nullptr, &trial_grad);
          double wt = 0;
          for (const std::size_t v : p.free_vars()) {
            wt = std::max(wt,
                          std::abs(trial[v] - clamp(trial[v] - trial_grad[v], p.lo(v), p.hi(v))));
          }
          accept = wt < 0.5 * w;
        }
        if (accept) {
          x.swap(trial);
          f = p.eval(x, &length, &grad);
          moved = true;
          break;
        }
      }
      if (!moved) break;  // no decrease left at working precision
    }
    if (last) break;
  }
  r.points.reserve(k + 2);
  for (std::size_t j = 0; j <= k + 1; ++j) {
    const double* q = p.point(x, j);
    r.points.push_back({q[0], q[1], q[2]});
  }
  // The polyline returned is x's: its length, not the best length seen.
  double length = 0;
  p.eval(x, &length, nullptr);
  r.cost = length;
  r.lower = std::min(r.lower, r.cost);  // the bound may exceed a feasible length by rounding
  return r;
}

namespace {

// ---------------------------------------------------------------------------------------------
// The chamber decomposition of a 3D box scene.

struct SceneBox {
  double lo[3], hi[3];
  int line;
};

struct Chamber {
  double lo[3], hi[3];
  int axis = -1;  // the wall's axis; -1 for a leaf
  double w0 = 0, w1 = 0;
  int child[2] = {-1, -1};
  std::vector<int> boxes;  // a leaf's loose boxes, or the wall's boxes
};

struct Hole {
  int chamber = -1;        // the chamber whose wall it is in
  double lo[3], hi[3];     // its prism: [w0, w1] along the wall's axis
  int leaf[2] = {-1, -1};  // the leaves its faces (at w0, at w1) open into
};

struct Failure {
  int line = 0;
  std::string message;
};

class Decomposition {
 public:
  Decomposition(std::vector<SceneBox> boxes, const double* lo, const double* hi)
      : boxes_(std::move(boxes)) {
    Chamber root;
    for (int i = 0; i < 3; ++i) {
      root.lo[i] = lo[i];
      root.hi[i] = hi[i];
    }
    chambers_.push_back(root);
    std::vector<int> all(boxes_.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    split(0, std::move(all));
  }

  // Finds the leaf each hole face opens into; false (and why) if a face spans two of them.
  bool connect_holes(Failure& fail) {
    for (Hole& h : holes_) {
      const Chamber& c = chambers_[static_cast<std::size_t>(h.chamber)];
      for (int side = 0; side < 2; ++side) {
        double lo[3], hi[3];
        for (int i = 0; i < 3; ++i) {
          lo[i] = h.lo[i];
          hi[i] = h.hi[i];
        }
        const double at = side == 0 ? c.w0 : c.w1;
        lo[c.axis] = hi[c.axis] = at;
        int blocking = -1;
        h.leaf[side] = locate(c.child[side], lo, hi, blocking);
        if (h.leaf[side] < 0) {
          fail.line = wall_line(blocking);
          fail.message = "a hole of the wall at line " + std::to_string(wall_line(h.chamber)) +
                         " opens onto this wall (its face spans two chambers); no exact method";
          return false;
        }
      }
    }
    return true;
  }

  // The leaf containing point p, or -1 with the chamber whose wall slab holds it.
  int locate_point(const double* p, int& blocking) const { return locate(0, p, p, blocking); }

  int wall_line(int chamber) const {
    const Chamber& c = chambers_[static_cast<std::size_t>(chamber)];
    return c.boxes.empty() ? 0 : boxes_[static_cast<std::size_t>(c.boxes.front())].line;
  }

  const std::vector<Chamber>& chambers() const { return chambers_; }
  const std::vector<Hole>& holes() const { return holes_; }
  const std::vector<SceneBox>& boxes() const { return boxes_; }

  // A hole's face on `side` (0: at w0, 1: at w1).
  Box3 face(const Hole& h, int side) const {
    const Chamber& c = chambers_[static_cast<std::size_t>(h.chamber)];
    Box3 b;
    for (std::size_t i = 0; i < 3; ++i) {
      b.lo[i] = h.lo[i];
      b.hi[i] = h.hi[i];
    }
    const auto a = static_cast<std::size_t>(c.axis);
    b.lo[a] = b.hi[a] = side == 0 ? c.w0 : c.w1;
    return b;
  }

 private:
  int locate(int node, const double* lo, const double* hi, int& blocking) const {
    while (true) {
      const Chamber& c = chambers_[static_cast<std::size_t>(node)];
      if (c.axis < 0) return node;
      if (hi[c.axis] <= c.w0) {
        node = c.child[0];
      } else if (lo[c.axis] >= c.w1) {
        node = c.child[1];
      } else {
        blocking = node;
        return -1;
      }
    }
  }

  // Several sets of boxes may qualify as a wall of a chamber (a beam across a slab of it is a
  // wall with two huge holes); the one leaving the least of the cross-section open is taken, so
  // that a wall with a door wins over a slice of the structure around it. A box that reaches
  // into the wall's slab without being part of it is accepted if that part lies on the wall's
  // solid (it meets no hole): it is cut at the slab, which leaves the union unchanged. That is
  // what boxes grown by a box robot do where two walls meet.
  void split(int node, std::vector<int> inside) {
    if (inside.empty()) return;
    struct Candidate {
      int axis = -1;
      double w0 = 0, w1 = 0, open = kInf;
      std::vector<int> wall, below, above, across;
      std::vector<std::array<double, 4>> rects;
    } best;
    const Chamber& c = chambers_[static_cast<std::size_t>(node)];
    for (int a = 0; a < 3; ++a) {
      std::vector<std::pair<double, double>> extents;
      for (const int b : inside) {
        const SceneBox& s = boxes_[static_cast<std::size_t>(b)];
        extents.emplace_back(s.lo[a], s.hi[a]);
      }
      std::sort(extents.begin(), extents.end());
      extents.erase(std::unique(extents.begin(), extents.end()), extents.end());
      const int u = (a + 1) % 3, v = (a + 2) % 3;
      const double area = (c.hi[u] - c.lo[u]) * (c.hi[v] - c.lo[v]);
      for (const auto& [w0, w1] : extents) {
        if (!(w0 > c.lo[a] && w1 < c.hi[a])) continue;
        Candidate k;
        k.axis = a;
        k.w0 = w0;
        k.w1 = w1;
        for (const int b : inside) {
          const SceneBox& s = boxes_[static_cast<std::size_t>(b)];
          if (s.lo[a] == w0 && s.hi[a] == w1) {
            k.wall.push_back(b);
          } else if (s.hi[a] <= w0) {
            k.below.push_back(b);
          } else if (s.lo[a] >= w1) {
            k.above.push_back(b);
          } else {
            k.across.push_back(b);
          }
        }
        if (!holes_of(c, a, k.wall, k.rects)) continue;
        bool on_solid = true;
        for (const int b : k.across) {
          const SceneBox& s = boxes_[static_cast<std::size_t>(b)];
          for (const auto& r : k.rects) {
            if (s.lo[u] < r[1] && r[0] < s.hi[u] && s.lo[v] < r[3] && r[2] < s.hi[v]) {
              on_solid = false;
            }
          }
        }
        if (!on_solid) continue;
        k.open = 0;
        for (const auto& r : k.rects) k.open += (r[1] - r[0]) * (r[3] - r[2]);
        k.open /= area;
        if (k.open < best.open) best = std::move(k);
      }
    }
    if (best.axis < 0) {
      chambers_[static_cast<std::size_t>(node)].boxes = std::move(inside);  // a leaf, not empty
      return;
    }
    const int a = best.axis;
    for (const int b : best.across) {  // cut at the slab: the parts outside it, if any
      const SceneBox s = boxes_[static_cast<std::size_t>(b)];
      if (s.lo[a] < best.w0) {
        SceneBox part = s;
        part.hi[a] = best.w0;
        best.below.push_back(static_cast<int>(boxes_.size()));
        boxes_.push_back(part);
      }
      if (s.hi[a] > best.w1) {
        SceneBox part = s;
        part.lo[a] = best.w1;
        best.above.push_back(static_cast<int>(boxes_.size()));
        boxes_.push_back(part);
      }
    }
    Chamber lower = c, upper = c;
    lower.hi[a] = best.w0;
    upper.lo[a] = best.w1;
    const int first = static_cast<int>(chambers_.size());
    chambers_.push_back(lower);
    chambers_.push_back(upper);
    Chamber& split_chamber = chambers_[static_cast<std::size_t>(node)];
    split_chamber.axis = a;
    split_chamber.w0 = best.w0;
    split_chamber.w1 = best.w1;
    split_chamber.child[0] = first;
    split_chamber.child[1] = first + 1;
    split_chamber.boxes = best.wall;
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    for (const auto& r : best.rects) {
      Hole h;
      h.chamber = node;
      h.lo[a] = best.w0;
      h.hi[a] = best.w1;
      h.lo[u] = r[0];
      h.hi[u] = r[1];
      h.lo[v] = r[2];
      h.hi[v] = r[3];
      holes_.push_back(h);
    }
    split(first, std::move(best.below));
    split(first + 1, std::move(best.above));
  }

  // The uncovered part of c's cross-section across axis a, if it is a union of disjoint
  // rectangles (u0, u1, v0, v1); false otherwise.
  bool holes_of(const Chamber& c, int a, const std::vector<int>& wall,
                std::vector<std::array<double, 4>>& out) const {
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    std::vector<double> us = {c.lo[u], c.hi[u]}, vs = {c.lo[v], c.hi[v]};
    for (const int b : wall) {
      const SceneBox& s = boxes_[static_cast<std::size_t>(b)];
      us.push_back(clamp(s.lo[u], c.lo[u], c.hi[u]));
      us.push_back(clamp(s.hi[u], c.lo[u], c.hi[u]));
      vs.push_back(clamp(s.lo[v], c.lo[v], c.hi[v]));
      vs.push_back(clamp(s.hi[v], c.lo[v], c.hi[v]));
    }
    std::sort(us.begin(), us.end());
    us.erase(std::unique(us.begin(), us.end()), us.end());
    std::sort(vs.begin(), vs.end());
    vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
    const std::size_t nu = us.size() - 1, nv = vs.size() - 1;
    std::vector<char> covered(nu * nv, 0);
    auto index = [](const std::vector<double>& t, double x) {
      return static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), x) - t.begin());
    };
    for (const int b : wall) {
      const SceneBox& s = boxes_[static_cast<std::size_t>(b)];
      const std::size_t i0 = index(us, clamp(s.lo[u], c.lo[u], c.hi[u]));
      const std::size_t i1 = index(us, clamp(s.hi[u], c.lo[u], c.hi[u]));
      const std::size_t j0 = index(vs, clamp(s.lo[v], c.lo[v], c.hi[v]));
      const std::size_t j1 = index(vs, clamp(s.hi[v], c.lo[v], c.hi[v]));
      for (std::size_t i = i0; i < i1; ++i) {
        for (std::size_t j = j0; j < j1; ++j) covered[i * nv + j] = 1;
      }
    }
    // Connected components of the uncovered cells (sharing an edge), each a full rectangle.
    std::vector<char> seen(nu * nv, 0);
    std::vector<std::size_t> stack;
    for (std::size_t start = 0; start < nu * nv; ++start) {
      if (covered[start] || seen[start]) continue;
      std::size_t imin = nu, imax = 0, jmin = nv, jmax = 0, count = 0;
      stack.assign(1, start);
      seen[start] = 1;
      while (!stack.empty()) {
        const std::size_t cell = stack.back();
        stack.pop_back();
        ++count;
        const std::size_t i = cell / nv, j = cell % nv;
        imin = std::min(imin, i);
        imax = std::max(imax, i);
        jmin = std::min(jmin, j);
        jmax = std::max(jmax, j);
        const std::size_t next[4] = {i > 0 ? cell - nv : cell, i + 1 < nu ? cell + nv : cell,
                                     j > 0 ? cell - 1 : cell, j + 1 < nv ? cell + 1 : cell};
        for (const std::size_t q : next) {
          if (!covered[q] && !seen[q]) {
            seen[q] = 1;
            stack.push_back(q);
          }
        }
      }
      if (count != (imax - imin + 1) * (jmax - jmin + 1)) return false;
      out.push_back({us[imin], us[imax + 1], vs[jmin], vs[jmax + 1]});
    }
    return true;
  }

  std::vector<SceneBox> boxes_;
  std::vector<Chamber> chambers_;
  std::vector<Hole> holes_;
};

// True iff segment a-b meets the closed box [lo, hi] (slab test).
bool segment_meets_box(const Point3& a, const Point3& b, const double* lo, const double* hi) {
  double t0 = 0, t1 = 1;
  for (std::size_t i = 0; i < 3; ++i) {
    const double d = b[i] - a[i];
    if (d == 0) {
      if (a[i] < lo[i] || a[i] > hi[i]) return false;
      continue;
    }
    double ta = (lo[i] - a[i]) / d, tb = (hi[i] - a[i]) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// Box faces are computed from centre and size (c - s / 2), so two faces meant to coincide may
// differ by an ulp, and a wall would then overlap its neighbour. Coordinates closer than this
// (times the scene size) along an axis, chained, are made one: the bound if one of them is a
// bound, else the smallest. The optimum moves by O(1e-9) at most.
constexpr double kSnap = 1e-9;

void snap_coordinates(std::vector<SceneBox>& boxes, const SceneDesc& scene) {
  double size = 0;
  for (int i = 0; i < 3; ++i) size = std::max(size, scene.hi[i] - scene.lo[i]);
  const double tol = kSnap * size;
  for (int a = 0; a < 3; ++a) {
    std::vector<double> values = {scene.lo[a], scene.hi[a]};
    for (const SceneBox& b : boxes) {
      values.push_back(b.lo[a]);
      values.push_back(b.hi[a]);
    }
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
    std::vector<double> snapped(values.size());
    for (std::size_t i = 0, j = 0; i < values.size(); i = j) {
      // The cluster values[i, j): the bound if it holds one, else its smallest value.
      double rep = values[i];
      for (j = i + 1; j < values.size() && values[j] - values[j - 1] <= tol; ++j) {
      }
      for (std::size_t q = i; q < j; ++q) {
        if (values[q] == scene.lo[a] || values[q] == scene.hi[a]) rep = values[q];
      }
      for (std::size_t q = i; q < j; ++q) snapped[q] = rep;
    }
    auto snap = [&](double x) {
      const auto it = std::lower_bound(values.begin(), values.end(), x);
      return snapped[static_cast<std::size_t>(it - values.begin())];
    };
    for (SceneBox& b : boxes) {
      b.lo[a] = snap(b.lo[a]);
      b.hi[a] = snap(b.hi[a]);
    }
  }
}

// How many channels (simple paths of the leaf graph) are solved at most.
constexpr std::size_t kMaxChannels = 200'000;
// The certified accuracy the optimum is returned to.
constexpr double kOptimumRelTol = 1e-9;

SceneError error_at(const SceneDesc& scene, int line, const std::string& message) {
  SceneError e;
  e.file = scene.name;
  e.line = line;
  e.message = message;
  return e;
}

const char* kind_name(ShapeDesc::Kind k) {
  switch (k) {
    case ShapeDesc::Kind::box:
      return "box";
    case ShapeDesc::Kind::oriented_box:
      return "obox";
    case ShapeDesc::Kind::sphere:
      return "sphere";
    case ShapeDesc::Kind::capsule:
      return "capsule";
    case ShapeDesc::Kind::polytope:
      return "polygon/polyhedron";
    case ShapeDesc::Kind::cylinder:
      return "cylinder";
  }
  return "shape";
}

// ---------------------------------------------------------------------------------------------
// 2D polygons: hulls and Minkowski sums.

using P2 = std::array<double, 2>;

double cross(const P2& o, const P2& a, const P2& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Andrew's monotone chain, counter-clockwise, collinear points dropped.
std::vector<P2> hull(std::vector<P2> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<P2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// The Minkowski sum of two convex polygons (merging their edges by angle).
std::vector<P2> minkowski(std::vector<P2> a, std::vector<P2> b) {
  a = hull(std::move(a));
  b = hull(std::move(b));
  if (a.size() < 3 || b.size() < 3) {  // a point or a segment: sum every pair
    std::vector<P2> all;
    for (const P2& p : a) {
      for (const P2& q : b) all.push_back({p[0] + q[0], p[1] + q[1]});
    }
    return hull(std::move(all));
  }
  auto lowest_first = [](std::vector<P2>& p) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < p.size(); ++i) {
      if (p[i][1] < p[best][1] || (p[i][1] == p[best][1] && p[i][0] < p[best][0])) best = i;
    }
    std::rotate(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(best), p.end());
  };
  lowest_first(a);
  lowest_first(b);
  std::vector<P2> out;
  std::size_t i = 0, j = 0;
  const std::size_t na = a.size(), nb = b.size();
  while (i < na || j < nb) {
    out.push_back({a[i % na][0] + b[j % nb][0], a[i % na][1] + b[j % nb][1]});
    const P2 ea = {a[(i + 1) % na][0] - a[i % na][0], a[(i + 1) % na][1] - a[i % na][1]};
    const P2 eb = {b[(j + 1) % nb][0] - b[j % nb][0], b[(j + 1) % nb][1] - b[j % nb][1]};
    const double c = ea[0] * eb[1] - ea[1] * eb[0];
    if (j >= nb || (i < na && c > 0)) {
      ++i;
    } else if (i >= na || c < 0) {
      ++j;
    } else {
      ++i;
      ++j;
    }
  }
  return hull(std::move(out));
}

// A regular polygon around (cx, cy): inscribed in the circle of radius r, or circumscribed
// about it (vertices at r / cos(pi / n)).
std::vector<P2> regular(double cx, double cy, double r, int sides, bool outer) {
  const double rv = outer ? r / std::cos(std::numbers::pi / sides) : r;
  std::vector<P2> p;
  for (int i = 0; i < sides; ++i) {
    const double t = 2 * std::numbers::pi * (i + 0.5) / sides;
    p.push_back({cx + rv * std::cos(t), cy + rv * std::sin(t)});
  }
  return p;
}

std::vector<P2> obox_corners_2d(const ShapeDesc& s) {
  const double ax = s.rotation[0], ay = s.rotation[3];
  const double bx = s.rotation[1], by = s.rotation[4];
  const double hx = s.size[0] / 2, hy = s.size[1] / 2;
  std::vector<P2> p;
  for (const auto& [u, v] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    p.push_back({s.center[0] + u * hx * ax + v * hy * bx, s.center[1] + u * hx * ay + v * hy * by});
  }
  return p;
}

// An obstacle as a convex polygon; discs and capsules by regular polygons (sides 0: refused).
bool obstacle_polygon(const ShapeDesc& s, int sides, bool outer, std::vector<P2>& out) {
  out.clear();
  switch (s.kind) {
    case ShapeDesc::Kind::box: {
      const double hx = s.size[0] / 2, hy = s.size[1] / 2, x = s.center[0], y = s.center[1];
      out = {{x - hx, y - hy}, {x + hx, y - hy}, {x + hx, y + hy}, {x - hx, y + hy}};
      return true;
    }
    case ShapeDesc::Kind::oriented_box:
      out = obox_corners_2d(s);
      return true;
    case ShapeDesc::Kind::polytope:
      for (std::size_t i = 0; i + 1 < s.vertices.size(); i += 2)
        out.push_back({s.vertices[i], s.vertices[i + 1]});
      return true;
    case ShapeDesc::Kind::sphere:
      if (sides == 0) return false;
      out = regular(s.center[0], s.center[1], s.radius, sides, outer);
      return true;
    case ShapeDesc::Kind::capsule: {
      if (sides == 0) return false;
      out = regular(s.a[0], s.a[1], s.radius, sides, outer);
      const std::vector<P2> b = regular(s.b[0], s.b[1], s.radius, sides, outer);
      out.insert(out.end(), b.begin(), b.end());
      return true;
    }
    case ShapeDesc::Kind::cylinder:  // 3D only
      return false;
  }
  return false;
}

// The robot as a convex polygon centred on its reference point (reflected: C-obstacles are
// O + (-R); every robot here is symmetric, but say what is meant).
std::vector<P2> robot_polygon(const SceneDesc& scene, int sides, bool outer) {
  switch (scene.robot) {
    case SceneDesc::RobotKind::point:
      return {{0, 0}};
    case SceneDesc::RobotKind::box: {
      const double hx = scene.robot_size[0] / 2, hy = scene.robot_size[1] / 2;
      return {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
    }
    case SceneDesc::RobotKind::sphere:
      return regular(0, 0, scene.robot_radius, sides, outer);
  }
  return {{0, 0}};
}

// The point-robot scene of C-obstacles: each obstacle grown by the robot.
SceneDesc grown_scene_2d(const SceneDesc& scene, int sides, bool outer) {
  SceneDesc g = scene;
  g.robot = SceneDesc::RobotKind::point;
  g.obstacles.clear();
  std::vector<P2> robot = robot_polygon(scene, sides, outer);
  for (P2& q : robot) q = {-q[0], -q[1]};
  std::vector<P2> poly;
  for (const ShapeDesc& s : scene.obstacles) {
    if (!obstacle_polygon(s, sides, outer, poly)) continue;
    ShapeDesc o;
    o.line = s.line;
    o.kind = ShapeDesc::Kind::polytope;
    for (const P2& q : minkowski(poly, robot)) {
      o.vertices.push_back(q[0]);
      o.vertices.push_back(q[1]);
    }
    g.obstacles.push_back(std::move(o));
  }
  return g;
}

bool solve_2d(const SceneDesc& point_scene, ExactOptimum& out, SceneError& err) {
  try {
    VisibilityGraph2d vg(point_scene);
    const ShortestPath2d sp = vg.shortest_path({point_scene.start[0], point_scene.start[1]},
                                               {point_scene.goal[0], point_scene.goal[1]});
    out.cost = sp.cost;
    out.lower = sp.cost;
    out.method = "visibility graph";
    out.path.clear();
    for (const Point2& p : sp.path) out.path.push_back({p.x, p.y, 0});
    return true;
  } catch (const std::invalid_argument& e) {
    // The visibility graph names the obstacle as "line N: ..."; keep N as the error's line.
    std::string message = e.what();
    int line = 0;
    if (message.rfind("line ", 0) == 0) {
      const std::size_t colon = message.find(": ");
      if (colon != std::string::npos) {
        line = std::atoi(message.c_str() + 5);
        message = message.substr(colon + 2);
      }
    }
    err = error_at(point_scene, line, message);
    return false;
  }
}

bool exact_2d(const SceneDesc& scene, const SceneLines& lines, ExactOptimum& out, SceneError& err) {
  if (scene.robot == SceneDesc::RobotKind::sphere) {
    err = error_at(scene, lines.robot,
                   "no exact method for a disc robot (its C-obstacles are not polygons; see "
                   "'ibrrt optimum --bracket')");
    return false;
  }
  for (const ShapeDesc& s : scene.obstacles) {
    if (s.kind == ShapeDesc::Kind::sphere || s.kind == ShapeDesc::Kind::capsule) {
      err = error_at(scene, s.line,
                     std::string("no exact method for a ") + kind_name(s.kind) +
                         " (not a polygon; see 'ibrrt optimum --bracket')");
      return false;
    }
  }
  if (scene.robot == SceneDesc::RobotKind::point) return solve_2d(scene, out, err);
  return solve_2d(grown_scene_2d(scene, 0, false), out, err);
}

}  // namespace

bool optimal_path_3d(const SceneDesc& scene, const SceneLines& lines, ExactOptimum& out,
                     SceneError& err) {
  out = ExactOptimum{};
  out.method = "wall-and-hole chambers";
  if (scene.dim != 3) {
    err = error_at(scene, lines.dim, "the wall-and-hole method is 3D only");
    return false;
  }
  if (scene.robot == SceneDesc::RobotKind::sphere) {
    err = error_at(scene, lines.robot,
                   "no exact method for a sphere robot (its C-obstacles are not boxes; see "
                   "'ibrrt optimum --bracket')");
    return false;
  }
  double grow[3] = {0, 0, 0};
  if (scene.robot == SceneDesc::RobotKind::box) {
    for (int i = 0; i < 3; ++i) grow[i] = scene.robot_size[i] / 2;
  }
  std::vector<SceneBox> boxes;
  for (const ShapeDesc& s : scene.obstacles) {
    if (s.kind != ShapeDesc::Kind::box) {
      err = error_at(scene, s.line,
                     std::string("no exact method in 3D for a ") + kind_name(s.kind) +
                         " (only axis-aligned boxes forming walls with holes)");
      return false;
    }
    SceneBox b;
    b.line = s.line;
    bool inside = true;
    for (int i = 0; i < 3; ++i) {
      // Grown by the robot, clipped to the bounds (the robot's reference point stays inside).
      b.lo[i] = std::max(s.center[i] - s.size[i] / 2 - grow[i], scene.lo[i]);
      b.hi[i] = std::min(s.center[i] + s.size[i] / 2 + grow[i], scene.hi[i]);
      inside = inside && b.lo[i] < b.hi[i];
    }
    if (inside) boxes.push_back(b);
  }
  snap_coordinates(boxes, scene);

  Decomposition dec(std::move(boxes), scene.lo, scene.hi);
  Failure fail;
  if (!dec.connect_holes(fail)) {
    err = error_at(scene, fail.line, fail.message);
    return false;
  }
  int blocking = -1;
  const int start_leaf = dec.locate_point(scene.start, blocking);
  if (start_leaf < 0) {
    err = error_at(scene, lines.start,
                   "the start lies in the slab of the wall at line " +
                       std::to_string(dec.wall_line(blocking)) + "; no exact method");
    return false;
  }
  const int goal_leaf = dec.locate_point(scene.goal, blocking);
  if (goal_leaf < 0) {
    err = error_at(scene, lines.goal,
                   "the goal lies in the slab of the wall at line " +
                       std::to_string(dec.wall_line(blocking)) + "; no exact method");
    return false;
  }
  for (const Chamber& c : dec.chambers()) {
    if (c.axis < 0) {
      ++out.leaves;
    } else {
      ++out.walls;
    }
  }
  out.holes = dec.holes().size();

  // The leaf graph: for each leaf, the holes it opens into and on which side.
  std::vector<std::vector<std::pair<int, int>>> adjacent(dec.chambers().size());
  for (std::size_t h = 0; h < dec.holes().size(); ++h) {
    const Hole& hole = dec.holes()[h];
    adjacent[static_cast<std::size_t>(hole.leaf[0])].emplace_back(static_cast<int>(h), 0);
    adjacent[static_cast<std::size_t>(hole.leaf[1])].emplace_back(static_cast<int>(h), 1);
  }

  // Every channel (simple leaf path) from the start's leaf to the goal's, depth first.
  const Point3 start = {scene.start[0], scene.start[1], scene.start[2]};
  const Point3 goal = {scene.goal[0], scene.goal[1], scene.goal[2]};
  PortalPath best;
  best.cost = kInf;
  best.lower = kInf;
  std::vector<char> visited(dec.chambers().size(), 0);
  std::vector<Box3> portals;
  std::vector<std::pair<int, int>> channel, best_channel;  // (hole, side entered from)
  double lower = kInf;  // the least certified bound over the channels not cut off
  bool too_many = false;
  auto visit = [&](auto&& self, int leaf) -> void {
    if (too_many) return;
    if (leaf == goal_leaf) {
      if (++out.channels > kMaxChannels) {
        too_many = true;
        return;
      }
      const double cutoff = std::isfinite(best.cost) ? best.cost : -1;
      PortalPath p = shortest_portal_path(start, goal, portals, 1e-12, cutoff);
      if (p.cut_off) return;  // its minimum is above the best so far
      lower = std::min(lower, p.lower);
      if (p.cost < best.cost) {
        best = std::move(p);
        best_channel = channel;
      }
      return;
    }
    visited[static_cast<std::size_t>(leaf)] = 1;
    for (const auto& [h, side] : adjacent[static_cast<std::size_t>(leaf)]) {
      const Hole& hole = dec.holes()[static_cast<std::size_t>(h)];
      const int next = hole.leaf[1 - side];
      if (visited[static_cast<std::size_t>(next)]) continue;
      portals.push_back(dec.face(hole, side));
      portals.push_back(dec.face(hole, 1 - side));
      channel.emplace_back(h, side);
      self(self, next);
      channel.pop_back();
      portals.pop_back();
      portals.pop_back();
    }
    visited[static_cast<std::size_t>(leaf)] = 0;
  };
  visit(visit, start_leaf);
  if (too_many) {
    err = error_at(scene, 0,
                   "more than " + std::to_string(kMaxChannels) +
                       " channels through the holes; no exact method within reach");
    return false;
  }
  if (!std::isfinite(best.cost)) {  // start and goal are not connected
    out.cost = out.lower = kInf;
    return true;
  }
  if (best.cost - lower > kOptimumRelTol * best.cost) {
    err = error_at(
        scene, 0,
        "the convex solver did not reach 1e-9 (gap " + std::to_string(best.cost - lower) + ")");
    return false;
  }
  // The polyline must keep clear of the loose boxes (which the bound above ignores).
  const double tol = 1e-9 * std::max({scene.hi[0] - scene.lo[0], scene.hi[1] - scene.lo[1],
                                      scene.hi[2] - scene.lo[2]});
  for (const Chamber& c : dec.chambers()) {
    if (c.axis >= 0) continue;
    for (const int b : c.boxes) {
      const SceneBox& s = dec.boxes()[static_cast<std::size_t>(b)];
      const double lo[3] = {s.lo[0] + tol, s.lo[1] + tol, s.lo[2] + tol};
      const double hi[3] = {s.hi[0] - tol, s.hi[1] - tol, s.hi[2] - tol};
      for (std::size_t j = 0; j + 1 < best.points.size(); ++j) {
        if (segment_meets_box(best.points[j], best.points[j + 1], lo, hi)) {
          err = error_at(scene, s.line,
                         "this box forms no wall and lies across the shortest path through the "
                         "walls; no exact method");
          return false;
        }
      }
    }
  }
  out.cost = best.cost;
  out.lower = lower;
  out.path = std::move(best.points);
  for (std::size_t i = 0; i < best_channel.size(); ++i) {
    const int h = best_channel[i].first;
    const Hole& hole = dec.holes()[static_cast<std::size_t>(h)];
    const Chamber& c = dec.chambers()[static_cast<std::size_t>(hole.chamber)];
    WallCrossing w;
    w.axis = c.axis;
    w.w0 = c.w0;
    w.w1 = c.w1;
    for (std::size_t a = 0; a < 3; ++a) {
      w.chamber.lo[a] = c.lo[a];
      w.chamber.hi[a] = c.hi[a];
      w.hole.lo[a] = hole.lo[a];
      w.hole.hi[a] = hole.hi[a];
    }
    for (const int b : c.boxes) {
      const SceneBox& s = dec.boxes()[static_cast<std::size_t>(b)];
      w.boxes.push_back(Box3{{s.lo[0], s.lo[1], s.lo[2]}, {s.hi[0], s.hi[1], s.hi[2]}});
    }
    w.line = dec.wall_line(hole.chamber);
    w.in = out.path[1 + 2 * i];
    w.out = out.path[2 + 2 * i];
    out.crossings.push_back(std::move(w));
  }
  return true;
}

bool exact_optimum(const SceneDesc& scene, const SceneLines& lines, ExactOptimum& out,
                   SceneError& err) {
  if (scene.dim == 3) return optimal_path_3d(scene, lines, out, err);
  out = ExactOptimum{};
  return exact_2d(scene, lines, out, err);
}

bool optimum_bracket(const SceneDesc& scene, const SceneLines& lines, int sides,
                     OptimumBracket& out, SceneError& err) {
  if (sides < 3) {
    err = error_at(scene, 0, "the bracket needs polygons of at least 3 sides");
    return false;
  }
  ExactOptimum exact;
  SceneError ignored;
  if (exact_optimum(scene, lines, exact, ignored)) {
    out.lower = out.upper = exact.cost;
    return true;
  }
  if (scene.dim == 2) {
    ExactOptimum inner, outer;
    if (!solve_2d(grown_scene_2d(scene, sides, false), inner, err)) return false;
    if (!solve_2d(grown_scene_2d(scene, sides, true), outer, err)) return false;
    out.lower = inner.cost;
    out.upper = outer.cost;
    return true;
  }
  if (scene.robot != SceneDesc::RobotKind::sphere) {  // the 3D method refused for another reason
    err = ignored;
    return false;
  }
  SceneDesc cube = scene;
  cube.robot = SceneDesc::RobotKind::box;
  ExactOptimum inner, outer;
  const double r = scene.robot_radius;
  for (double& s : cube.robot_size) s = 2 * r / std::sqrt(3.0);
  if (!optimal_path_3d(cube, lines, inner, err)) return false;
  for (double& s : cube.robot_size) s = 2 * r;
  if (!optimal_path_3d(cube, lines, outer, err)) return false;
  out.lower = inner.cost;
  out.upper = outer.cost;
  return true;
}

}  // namespace ibrrt::host
