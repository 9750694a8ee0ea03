// Test support — the brute-force collision twin, shared by tests/test_world.cpp and the fuzzers
// (fuzz/fuzz_motion.cpp, fuzz/fuzz_planner.cpp): an independent "robot at p against shape"
// clearance, in double precision, never calling the code under test.
//
// clearance(p) is 1-Lipschitz in p and sign-safe: > 0 means the robot at p is at least that far
// from the shape, < 0 that it overlaps it by at least that much. classify_motion marches along
// the segment with the step the clearance allows (band / 2 inside the band), so "free" is proved
// for every point of the segment, not only at samples; cases within `band` of touching are
// "unsure" and not compared.
//
// Cylinders (3D): the exact signed distance for point and sphere robots; for a box robot, the
// separating-axis gap to two 64-sided prisms, one inscribed in the cylinder and one
// circumscribed about it (inner within C within outer): a positive gap to the outer prism is a
// distance the robot keeps from the cylinder, a negative gap to the inner one (exact for
// polytopes: minus the penetration depth) an overlap it has at least; in between, 0 ("unsure"
// within a relative 1.2e-3 of the radius). Nothing here is libccd or a support function.
//
// Also the shapes as a World is given them (ShapeInput), with their twins (make_twin), the
// World call that adds them (add_shape) and the polytope hulls both random generators use.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "ibrrt/world.hpp"

namespace ibrrt::test {

template <int Dim>
using Vd = Eigen::Matrix<double, Dim, 1>;
template <int Dim>
using Md = Eigen::Matrix<double, Dim, Dim>;

template <int Dim>
struct Twin {
  ShapeKind kind = ShapeKind::box;
  Vd<Dim> c = Vd<Dim>::Zero();
  Vd<Dim> h = Vd<Dim>::Zero();
  Md<Dim> rot = Md<Dim>::Identity();
  double r = 0;
  Vd<Dim> a = Vd<Dim>::Zero();
  Vd<Dim> b = Vd<Dim>::Zero();
  std::vector<Vd<Dim>> verts;               // boxes and polytopes: the hull's vertices
  std::vector<std::array<int, Dim>> faces;  // polytope boundary (2D edges, 3D triangles)
  std::vector<Vd<Dim>> normals;             // outward unit normals (boxes: the axes)
  std::vector<double> offsets;              // polytope: n . x <= offset inside
  std::vector<Vd<Dim>> edges;               // 3D: unit edge directions
  // Cylinder: c, r, rot.col(2) = the unit axis, h[2] = the half height, a and b = the cap
  // centres; prisms = {inscribed, circumscribed} polytope twins (make_cylinder_twin).
  std::vector<Twin> prisms;
};

template <int Dim>
Vd<Dim> to_d(const Vec<Dim>& v) {
  return v.template cast<double>();
}

// Boxes: from centre, half extents and rotation. Polytopes: from hull vertices and faces.
template <int Dim>
void finish_box_twin(Twin<Dim>& t) {
  t.verts.clear();
  for (int corner = 0; corner < (1 << Dim); ++corner) {
    Vd<Dim> q;
    for (int i = 0; i < Dim; ++i) q[i] = corner & (1 << i) ? t.h[i] : -t.h[i];
    t.verts.push_back(t.c + t.rot * q);
  }
  for (int i = 0; i < Dim; ++i) {
    t.normals.push_back(t.rot.col(i));
    if (Dim == 3) t.edges.push_back(t.rot.col(i));
  }
}

template <int Dim>
void finish_polytope_twin(Twin<Dim>& t) {
  Vd<Dim> mean = Vd<Dim>::Zero();
  for (const auto& v : t.verts) mean += v;
  mean /= static_cast<double>(t.verts.size());
  for (const auto& f : t.faces) {
    const Vd<Dim>& v0 = t.verts[static_cast<std::size_t>(f[0])];
    const Vd<Dim>& v1 = t.verts[static_cast<std::size_t>(f[1])];
    Vd<Dim> n;
    if constexpr (Dim == 2) {
      n = Vd<2>(v1[1] - v0[1], v0[0] - v1[0]);
    } else {
      const Vd<3>& v2 = t.verts[static_cast<std::size_t>(f[2])];
      n = (v1 - v0).cross(v2 - v0);
      t.edges.push_back((v1 - v0).normalized());
      t.edges.push_back((v2 - v1).normalized());
      t.edges.push_back((v0 - v2).normalized());
    }
    n.normalize();
    if (n.dot(mean - v0) > 0) n = -n;
    t.normals.push_back(n);
    t.offsets.push_back(n.dot(v0));
  }
}

// A cylinder twin from its centre, axis (any length > 0), full height and radius, in double.
inline Twin<3> make_cylinder_twin(const Vd<3>& c, const Vd<3>& axis, double height, double r) {
  constexpr int kSides = 64;
  Twin<3> t;
  t.kind = ShapeKind::cylinder;
  t.c = c;
  t.r = r;
  const Vd<3> u = axis.normalized();
  t.h = Vd<3>(r, r, height / 2);
  // A frame across the axis by Gram-Schmidt from the world axis least along it.
  int least = 0;
  u.cwiseAbs().minCoeff(&least);
  const Vd<3> v1 = (Vd<3>::Unit(least) - u * u[least]).normalized();
  const Vd<3> v2 = u.cross(v1);
  t.rot.col(0) = v1;
  t.rot.col(1) = v2;
  t.rot.col(2) = u;
  t.a = c - t.h[2] * u;
  t.b = c + t.h[2] * u;
  const double pi = 3.14159265358979323846;
  for (const double reach : {r, r / std::cos(pi / kSides)}) {
    Twin<3> p;
    p.kind = ShapeKind::polytope;
    for (const Vd<3>& cap : {t.a, t.b}) {
      for (int k = 0; k < kSides; ++k) {
        const double th = 2 * pi * k / kSides;
        p.verts.push_back(cap + reach * (std::cos(th) * v1 + std::sin(th) * v2));
      }
    }
    p.normals = {u, -u};
    p.edges = {u};
    for (int k = 0; k < kSides; ++k) {
      const double mid = 2 * pi * (k + 0.5) / kSides;  // face k joins vertices k and k + 1
      p.normals.push_back(std::cos(mid) * v1 + std::sin(mid) * v2);
      p.edges.push_back(-std::sin(mid) * v1 + std::cos(mid) * v2);
    }
    t.prisms.push_back(std::move(p));
  }
  return t;
}

// One obstacle as given to the World (Scalar values): the twin is built from these values.
template <int Dim>
struct ShapeInput {
  ShapeKind kind = ShapeKind::box;
  Vec<Dim> center = Vec<Dim>::Zero();
  Vec<Dim> full = Vec<Dim>::Zero();
  Mat<Dim> rotation = Mat<Dim>::Identity();
  Scalar radius = 0;
  Vec<Dim> a = Vec<Dim>::Zero(), b = Vec<Dim>::Zero();
  Vec<Dim> axis = Vec<Dim>::Unit(Dim - 1);  // cylinder (3D): unit axis and full height
  Scalar height = 0;
  std::vector<Vec<Dim>> points;  // polytope: hull vertices first, then interior points
  int hull_count = 0;
  std::vector<std::array<int, Dim>> faces;  // polytope boundary (2D edges, 3D triangles)
};

template <int Dim>
Twin<Dim> make_twin(const ShapeInput<Dim>& s) {
  Twin<Dim> t;
  t.kind = s.kind;
  t.c = to_d<Dim>(s.center);
  t.r = static_cast<double>(s.radius);
  t.a = to_d<Dim>(s.a);
  t.b = to_d<Dim>(s.b);
  if (s.kind == ShapeKind::box || s.kind == ShapeKind::oriented_box) {
    t.h = to_d<Dim>(s.full) / 2.0;
    if (s.kind == ShapeKind::oriented_box) t.rot = s.rotation.template cast<double>();
    finish_box_twin<Dim>(t);
  }
  if constexpr (Dim == 3) {
    if (s.kind == ShapeKind::cylinder) {
      return make_cylinder_twin(t.c, to_d<3>(s.axis), static_cast<double>(s.height), t.r);
    }
  }
  if (s.kind == ShapeKind::polytope) {
    for (int i = 0; i < s.hull_count; ++i) {
      t.verts.push_back(to_d<Dim>(s.points[static_cast<std::size_t>(i)]));
    }
    t.faces = s.faces;
    finish_polytope_twin<Dim>(t);
  }
  return t;
}

template <int Dim>
Status add_shape(World<Dim>& w, const ShapeInput<Dim>& s) {
  switch (s.kind) {
    case ShapeKind::box:
      return w.add_box(s.center, s.full);
    case ShapeKind::oriented_box:
      return w.add_oriented_box(s.center, s.full, s.rotation);
    case ShapeKind::sphere:
      return w.add_sphere(s.center, s.radius);
    case ShapeKind::capsule:
      return w.add_capsule(s.a, s.b, s.radius);
    case ShapeKind::polytope:
      return w.add_polytope(s.points.data(), static_cast<std::int32_t>(s.points.size()));
    case ShapeKind::cylinder:
      if constexpr (Dim == 3) return w.add_cylinder(s.center, s.axis, s.height, s.radius);
      break;
  }
  return Status::invalid_argument;
}

// A 3D hull in unit coordinates with its boundary triangles: a tetrahedron (type 0), a cube
// (1: vertex index x + 2 y + 4 z) or an octahedron (2: +x, -x, +y, -y, +z, -z). The random
// generators map it through a rotation and scales of their own.
inline void unit_polytope_3d(int type, std::vector<Vec<3>>& base,
                             std::vector<std::array<int, 3>>& faces) {
  if (type == 0) {
    base = {Vec<3>(1, 1, 1), Vec<3>(1, -1, -1), Vec<3>(-1, 1, -1), Vec<3>(-1, -1, 1)};
    faces = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  } else if (type == 1) {
    for (int i = 0; i < 8; ++i) {
      base.push_back(Vec<3>(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f));
    }
    for (int axis = 0; axis < 3; ++axis) {
      const int u = 1 << ((axis + 1) % 3);
      const int v = 1 << ((axis + 2) % 3);
      for (int side = 0; side < 2; ++side) {
        const int o = side ? 1 << axis : 0;
        const int q[4] = {o, o + u, o + u + v, o + v};
        faces.push_back({q[0], q[1], q[2]});
        faces.push_back({q[0], q[2], q[3]});
      }
    }
  } else {
    for (int i = 0; i < 3; ++i) {
      Vec<3> e = Vec<3>::Zero();
      e[i] = 1;
      base.push_back(e);
      base.push_back(-e);
    }
    for (int sx = 0; sx < 2; ++sx) {
      for (int sy = 0; sy < 2; ++sy) {
        for (int sz = 0; sz < 2; ++sz) faces.push_back({sx, 2 + sy, 4 + sz});
      }
    }
  }
}

// After the hull (s.points, s.hull_count): `extra` interior points, each a convex combination of
// the hull pulled towards the mean, with weights from uniform01(). The twin knows only the hull,
// so these must lie inside it: the weights are normalised by their sum however small it is (all
// zero: the mean). Dividing by max(sum, 1e-3) instead scaled a combination with weights summing
// below 1e-3 towards the origin, outside the hull at times, so the World got a larger polytope
// than the twin (fuzz finding regress-twin-interior-outside-*).
template <int Dim, class Uniform01>
void add_interior_points(ShapeInput<Dim>& s, int extra, Uniform01&& uniform01) {
  Vec<Dim> mean = Vec<Dim>::Zero();
  for (const auto& p : s.points) mean += p;
  mean /= static_cast<Scalar>(s.hull_count);
  for (int e = 0; e < extra; ++e) {
    Vec<Dim> sum = Vec<Dim>::Zero();
    Scalar weight = 0;
    for (int i = 0; i < s.hull_count; ++i) {
      const Scalar w = uniform01();
      sum += w * s.points[static_cast<std::size_t>(i)];
      weight += w;
    }
    const Vec<Dim> combination = weight > Scalar(0) ? Vec<Dim>(sum / weight) : mean;
    s.points.push_back(mean + Scalar(0.8) * (combination - mean));
  }
}

// Signed distance from p to the solid cylinder: radial and axial excess, as for a box of two
// coordinates.
inline double cylinder_signed_distance(const Twin<3>& t, const Vd<3>& p) {
  const Vd<3> u = t.rot.col(2);
  const Vd<3> q = p - t.c;
  const double along = q.dot(u);
  const double across = (q - along * u).norm();
  const double er = across - t.r;
  const double ez = std::fabs(along) - t.h[2];
  return std::hypot(std::max(er, 0.0), std::max(ez, 0.0)) + std::min(std::max(er, ez), 0.0);
}

template <int Dim>
double point_segment_distance(const Vd<Dim>& p, const Vd<Dim>& a, const Vd<Dim>& b) {
  const Vd<Dim> ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// Ericson, Real-Time Collision Detection, 5.1.5 (closest point on a triangle).
inline double point_triangle_distance(const Vd<3>& p, const Vd<3>& a, const Vd<3>& b,
                                      const Vd<3>& c) {
  const Vd<3> ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Vd<3> bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Vd<3> cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  }
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

template <int Dim>
double box_signed_distance(const Vd<Dim>& q, const Vd<Dim>& h) {
  const Vd<Dim> e = q.cwiseAbs() - h;
  return e.cwiseMax(0.0).norm() + std::min(e.maxCoeff(), 0.0);
}

template <int Dim>
double point_box_distance(const Vd<Dim>& p, const Vd<Dim>& lo, const Vd<Dim>& hi) {
  return (p - p.cwiseMax(lo).cwiseMin(hi)).norm();
}

template <int Dim>
double polytope_signed_distance(const Twin<Dim>& t, const Vd<Dim>& p) {
  double inside = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < t.normals.size(); ++i) {
    inside = std::max(inside, t.normals[i].dot(p) - t.offsets[i]);
  }
  if (inside <= 0) return inside;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& f : t.faces) {
    const Vd<Dim>& v0 = t.verts[static_cast<std::size_t>(f[0])];
    const Vd<Dim>& v1 = t.verts[static_cast<std::size_t>(f[1])];
    if constexpr (Dim == 2) {
      best = std::min(best, point_segment_distance<2>(p, v0, v1));
    } else {
      best = std::min(best,
                      point_triangle_distance(p, v0, v1, t.verts[static_cast<std::size_t>(f[2])]));
    }
  }
  return best;
}

// The largest gap over a complete set of separating axes between the robot box (centre p, half
// extents hr) and a box or polytope: a lower bound on their distance when positive, minus their
// penetration depth when not.
template <int Dim>
double sat_gap(const Vd<Dim>& p, const Vd<Dim>& hr, const Twin<Dim>& t) {
  std::vector<Vd<Dim>> axes = t.normals;
  for (int i = 0; i < Dim; ++i) axes.push_back(Vd<Dim>::Unit(i));
  if constexpr (Dim == 3) {
    for (int i = 0; i < 3; ++i) {
      for (const auto& e : t.edges) {
        const Vd<3> n = Vd<3>::Unit(i).cross(e);
        if (n.norm() > 1e-9) axes.push_back(n.normalized());
      }
    }
  }
  double gap = -std::numeric_limits<double>::infinity();
  for (const auto& n : axes) {
    const double centre = p.dot(n);
    const double reach = hr.dot(n.cwiseAbs());
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (const auto& v : t.verts) {
      lo = std::min(lo, v.dot(n));
      hi = std::max(hi, v.dot(n));
    }
    gap = std::max({gap, lo - (centre + reach), (centre - reach) - hi});
  }
  return gap;
}

template <int Dim>
double clearance(const Robot<Dim>& robot, const Twin<Dim>& t, const Vd<Dim>& p) {
  if (robot.kind == RobotKind::box) {
    const Vd<Dim> hr = to_d<Dim>(robot.half_extents);
    switch (t.kind) {
      case ShapeKind::sphere:
        return point_box_distance<Dim>(t.c, p - hr, p + hr) - t.r;
      case ShapeKind::capsule: {
        // The distance to the box along the capsule's axis is convex: ternary search.
        auto f = [&](double s) {
          return point_box_distance<Dim>(t.a + s * (t.b - t.a), p - hr, p + hr);
        };
        double lo = 0, hi = 1;
        for (int k = 0; k < 100; ++k) {
          const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
          if (f(m1) <= f(m2)) {
            hi = m2;
          } else {
            lo = m1;
          }
        }
        return std::min({f(lo), f(0.0), f(1.0)}) - t.r;
      }
      case ShapeKind::cylinder: {
        const double outer = sat_gap<Dim>(p, hr, t.prisms[1]);
        if (outer > 0) return outer;
        const double inner = sat_gap<Dim>(p, hr, t.prisms[0]);
        return inner < 0 ? inner : 0.0;
      }
      default:
        return sat_gap<Dim>(p, hr, t);
    }
  }
  const double rho = robot.kind == RobotKind::sphere ? static_cast<double>(robot.radius) : 0.0;
  switch (t.kind) {
    case ShapeKind::box:
    case ShapeKind::oriented_box:
      return box_signed_distance<Dim>(t.rot.transpose() * (p - t.c), t.h) - rho;
    case ShapeKind::sphere:
      return (p - t.c).norm() - t.r - rho;
    case ShapeKind::capsule:
      return point_segment_distance<Dim>(p, t.a, t.b) - t.r - rho;
    case ShapeKind::polytope:
      return polytope_signed_distance<Dim>(t, p) - rho;
    case ShapeKind::cylinder:
      if constexpr (Dim == 3) return cylinder_signed_distance(t, p) - rho;
      break;
  }
  return 0;
}

enum class Verdict { free, hit, unsure };

inline const char* name(Verdict v) {
  return v == Verdict::free ? "free" : (v == Verdict::hit ? "hit" : "unsure");
}

// The smallest clearance over several shapes.
template <int Dim>
double clearance(const Robot<Dim>& robot, const std::vector<Twin<Dim>>& shapes, const Vd<Dim>& p) {
  double g = std::numeric_limits<double>::infinity();
  for (const auto& t : shapes) g = std::min(g, clearance<Dim>(robot, t, p));
  return g;
}

template <int Dim>
Verdict classify_state(const Robot<Dim>& robot, const std::vector<Twin<Dim>>& shapes,
                       const Vec<Dim>& x, double band) {
  const double g = clearance<Dim>(robot, shapes, to_d<Dim>(x));
  return g > band ? Verdict::free : (g < -band ? Verdict::hit : Verdict::unsure);
}

// At most max_steps clearance evaluations; a march that runs out is "unsure".
template <int Dim>
Verdict classify_motion(const Robot<Dim>& robot, const std::vector<Twin<Dim>>& shapes,
                        const Vec<Dim>& af, const Vec<Dim>& bf, double band, int max_steps) {
  const Vd<Dim> a = to_d<Dim>(af);
  const Vd<Dim> b = to_d<Dim>(bf);
  const double len = (b - a).norm();
  bool touched = false;
  double s = 0;
  for (int step_count = 0;; ++step_count) {
    if (step_count >= max_steps) return Verdict::unsure;
    const Vd<Dim> p = len > 0 ? Vd<Dim>(a + (b - a) * (s / len)) : a;
    const double g = clearance<Dim>(robot, shapes, p);
    if (g < -band) return Verdict::hit;
    double step = g - band / 2;
    if (g <= band) {
      touched = true;
      step = band / 2;
    }
    if (s >= len) break;
    s = std::min(len, s + step);
  }
  return touched ? Verdict::unsure : Verdict::free;
}

}  // namespace ibrrt::test
