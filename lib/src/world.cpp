// ibrrt — the world: validation, the broadphase tree, the analytic narrowphase and the libccd
// bridge. See world.hpp for the contract and detail/collision.hpp for the narrowphase split.
#include "ibrrt/world.hpp"

#include <ccd/ccd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <new>
#include <utility>

#include "ibrrt/detail/collision.hpp"

namespace ibrrt::inline IBRRT_ABI {
namespace detail {

// ---------------------------------------------------------------------------------------------
// Analytic narrowphase

template <int Dim>
Scalar segment_segment_distance_sq(const Vec<Dim>& p0, const Vec<Dim>& p1, const Vec<Dim>& q0,
                                   const Vec<Dim>& q1) {
  const Vec<Dim> d = p1 - p0;
  const Vec<Dim> e = q1 - q0;
  const Vec<Dim> r = p0 - q0;
  const Scalar dd = d.squaredNorm();
  const Scalar ee = e.squaredNorm();
  auto clamp01 = [](Scalar x) {
    return x < Scalar(0) ? Scalar(0) : (x > Scalar(1) ? Scalar(1) : x);
  };
  if (dd == Scalar(0) && ee == Scalar(0)) return r.squaredNorm();
  if (dd == Scalar(0)) return segment_point_distance_sq<Dim>(q0, q1, p0);
  if (ee == Scalar(0)) return segment_point_distance_sq<Dim>(p0, p1, q0);
  // The lines' closest s is ((d x e) . (e x r)) / |d x e|^2 (Lagrange's identity turns
  // Ericson's (b f - c e) / (a e - b^2) into this). Cross products keep their relative accuracy
  // for nearly parallel segments, where a e - b^2 cancels to noise in Scalar arithmetic.
  Scalar num;
  Scalar den;
  if constexpr (Dim == 2) {
    const Scalar de = d[0] * e[1] - d[1] * e[0];
    const Scalar re = r[0] * e[1] - r[1] * e[0];
    num = -de * re;
    den = de * de;
  } else {
    auto cross = [](const Vec<Dim>& x, const Vec<Dim>& y) {
      return Vec<Dim>(x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2],
                      x[0] * y[1] - x[1] * y[0]);
    };
    const Vec<Dim> n = cross(d, e);
    num = -n.dot(cross(r, e));
    den = n.squaredNorm();
  }
  // Parallel to 1e-6 rad: every s is as good (the gap varies by < 1e-6 per unit length).
  Scalar s = den > Scalar(1e-12) * dd * ee ? clamp01(num / den) : Scalar(0);
  Scalar t = (r + s * d).dot(e) / ee;
  if (t < Scalar(0) || t > Scalar(1)) {
    t = clamp01(t);
    s = clamp01((t * e - r).dot(d) / dd);
  }
  return (r + s * d - t * e).squaredNorm();
}

template <int Dim>
Scalar segment_box_distance_sq(const Vec<Dim>& a, const Vec<Dim>& b, const Vec<Dim>& lo,
                               const Vec<Dim>& hi) {
  const Vec<Dim> d = b - a;
  auto distance_sq_at = [&](Scalar t) {
    Scalar sum = 0;
    for (int i = 0; i < Dim; ++i) {
      const Scalar x = a[i] + t * d[i];
      const Scalar excess = x < lo[i] ? lo[i] - x : (x > hi[i] ? x - hi[i] : Scalar(0));
      sum += excess * excess;
    }
    return sum;
  };
  // Breakpoints: where the segment crosses a face plane. Between two of them every axis stays
  // below, inside or above its slab, so the squared distance is one quadratic in t.
  Scalar ts[2 * Dim + 2];
  int n = 0;
  ts[n++] = 0;
  ts[n++] = 1;
  for (int i = 0; i < Dim; ++i) {
    if (d[i] == Scalar(0)) continue;
    const Scalar t_lo = (lo[i] - a[i]) / d[i];
    const Scalar t_hi = (hi[i] - a[i]) / d[i];
    if (t_lo > Scalar(0) && t_lo < Scalar(1)) ts[n++] = t_lo;
    if (t_hi > Scalar(0) && t_hi < Scalar(1)) ts[n++] = t_hi;
  }
  for (int k = 1; k < n; ++k) {  // insertion sort: at most 2 Dim + 2 entries
    const Scalar t = ts[k];
    int j = k;
    for (; j > 0 && ts[j - 1] > t; --j) ts[j] = ts[j - 1];
    ts[j] = t;
  }
  Scalar best = distance_sq_at(Scalar(0));
  for (int k = 0; k + 1 < n; ++k) {
    const Scalar t0 = ts[k];
    const Scalar t1 = ts[k + 1];
    const Scalar mid = (t0 + t1) / Scalar(2);
    // On this piece the squared distance is the sum over the outside axes of (alpha + d t)^2.
    Scalar curvature = 0;
    Scalar slope = 0;
    for (int i = 0; i < Dim; ++i) {
      const Scalar x = a[i] + mid * d[i];
      Scalar alpha;
      if (x < lo[i]) {
        alpha = a[i] - lo[i];
      } else if (x > hi[i]) {
        alpha = a[i] - hi[i];
      } else {
        continue;
      }
      curvature += d[i] * d[i];
      slope += alpha * d[i];
    }
    Scalar t = t0;
    if (curvature > Scalar(0)) {
      t = -slope / curvature;
      t = t < t0 ? t0 : (t > t1 ? t1 : t);
    }
    best = std::min(best, distance_sq_at(t));
    best = std::min(best, distance_sq_at(t1));
  }
  return best;
}

template <int Dim>
Vec<Dim> cylinder_reach(const Vec<Dim>& axis, Scalar half_height, Scalar radius) {
  Vec<Dim> reach;
  for (int i = 0; i < Dim; ++i) {
    const double u = static_cast<double>(axis[i]);
    const double exact = static_cast<double>(half_height) * std::fabs(u) +
                         static_cast<double>(radius) * std::sqrt(std::max(0.0, 1.0 - u * u));
    Scalar r = static_cast<Scalar>(exact);
    if (static_cast<double>(r) < exact) r = std::nextafter(r, std::numeric_limits<Scalar>::max());
    reach[i] = r;
  }
  return reach;
}

template <int Dim>
bool segment_hits_rounded_box(const Vec<Dim>& a, const Vec<Dim>& b, const Vec<Dim>& lo,
                              const Vec<Dim>& hi, Scalar r) {
  const Vec<Dim> grow = Vec<Dim>::Constant(r);
  if (!segment_hits_box<Dim>(a, b, lo - grow, hi + grow)) return false;
  if (segment_hits_box<Dim>(a, b, lo, hi)) return true;
  return segment_box_distance_sq<Dim>(a, b, lo, hi) <= r * r;
}

namespace {

template <int Dim>
Scalar robot_radius(const Robot<Dim>& robot) {
  return robot.kind == RobotKind::sphere ? robot.radius : Scalar(0);
}

// Shortens a capsule axis q0 -> q1 that reaches far beyond the motion a -> b to the part that
// can come within r of it, without changing the answer: with q0 the end nearer the motion and L
// (an L1 bound, which cannot overflow where the Euclidean norm would) its distance to the
// farther of a and b, no axis point more than L + r from q0 is within r of the motion. Needed
// because the distances are computed from q0 in Scalar: for an axis 1e10 to 1e25 long the
// closest point q0 + t (q1 - q0) carried errors of ulps of the length, far more than r (false
// hits 500 units away), and |q1 - q0|^2 overflowed to inf, so that a point on the axis was
// reported free (fuzz_scene, regress-scene-capsule-huge-*). Both ends far away (an axis passing
// through the world from 1e25 away on either side) are beyond Scalar precision and unchanged.
template <int Dim>
void capsule_axis_within_reach(const Vec<Dim>& a, const Vec<Dim>& b, Scalar r, Vec<Dim>& q0,
                               Vec<Dim>& q1) {
  auto l1 = [](const Vec<Dim>& v) { return v.cwiseAbs().sum(); };
  const Scalar reach0 = std::max(l1(Vec<Dim>(q0 - a)), l1(Vec<Dim>(q0 - b)));
  const Scalar reach1 = std::max(l1(Vec<Dim>(q1 - a)), l1(Vec<Dim>(q1 - b)));
  if (reach1 < reach0) std::swap(q0, q1);
  const Scalar keep = std::min(reach0, reach1) + r;
  const Vec<Dim> e = q1 - q0;
  const Scalar m = e.cwiseAbs().maxCoeff();  // |e| = m |e / m| without overflow
  if (!(m > Scalar(0)) || !std::isfinite(m) || !std::isfinite(keep)) return;
  const Vec<Dim> u = e / m;
  const Scalar len_u = u.norm();  // in [1, sqrt(Dim)]
  // Twice the length needed, so that rounding the new end cannot cut off a point within reach.
  if (!(m * len_u > Scalar(4) * keep)) return;  // short enough: keep the exact end
  q1 = q0 + u * (Scalar(2) * keep / len_u);
}

}  // namespace

template <int Dim>
bool robot_hits_analytic(const Robot<Dim>& robot, const Obstacle<Dim>& o, const Vec<Dim>& a,
                         const Vec<Dim>& b) {
  switch (o.kind) {
    case ShapeKind::box: {
      if (robot.kind == RobotKind::sphere) {
        return segment_hits_rounded_box<Dim>(a, b, o.aabb.lo, o.aabb.hi, robot.radius);
      }
      // The expression of World::leaf_box, so that a broadphase leaf and this test agree to the
      // bit.
      const Vec<Dim> half = robot_half_extents(robot);
      return segment_hits_box<Dim>(a, b, o.aabb.lo - half, o.aabb.hi + half);
    }
    case ShapeKind::oriented_box: {
      // In the box's frame the box is [-h, h].
      const Vec<Dim> local_a = o.rotation.transpose() * (a - o.center);
      const Vec<Dim> local_b = o.rotation.transpose() * (b - o.center);
      if (robot.kind == RobotKind::sphere) {
        return segment_hits_rounded_box<Dim>(local_a, local_b, -o.half_extents, o.half_extents,
                                             robot.radius);
      }
      return segment_hits_box<Dim>(local_a, local_b, -o.half_extents, o.half_extents);
    }
    case ShapeKind::sphere: {
      if (robot.kind == RobotKind::box) {
        // A ball grown by a box is the box grown by the ball.
        return segment_hits_rounded_box<Dim>(a, b, o.center - robot.half_extents,
                                             o.center + robot.half_extents, o.radius);
      }
      const Scalar r = o.radius + robot_radius(robot);
      return segment_point_distance_sq<Dim>(a, b, o.center) <= r * r;
    }
    case ShapeKind::capsule: {
      const Scalar r = o.radius + robot_radius(robot);
      Vec<Dim> q0 = o.a;
      Vec<Dim> q1 = o.b;
      capsule_axis_within_reach<Dim>(a, b, r, q0, q1);
      return segment_segment_distance_sq<Dim>(a, b, q0, q1) <= r * r;
    }
    case ShapeKind::polytope:
    case ShapeKind::cylinder:
      break;
  }
  IBRRT_ASSERT(false);  // no analytic path for this pair: see has_analytic_path()
  return true;          // conservative
}

// ---------------------------------------------------------------------------------------------
// The libccd bridge
//
// libccd is 3D. R^2 lifts into R^3 as prisms: every 2D shape S becomes S x [-1, 1]. Two prisms
// intersect iff their 2D sections do, and the Minkowski difference of two prisms is
// (S1 - S2) x [-2, 2], full-dimensional whenever S1 - S2 is (always, since the obstacle is
// grown by the contact margin), so GJK never meets the flat simplices a z = 0 embedding would
// give it.
//
// The bodies are computed in libccd's precision (ccd_real_t: double for Debian's libccd, float
// for a single-precision target build), relative to the obstacle's centre, so that libccd's
// absolute tolerances (CCD_EPS) see numbers of the size of the obstacle rather than of its
// distance from the origin.
//
// GJK, not MPR: libccd 2.1's ccdGJKIntersect stops after max_iterations, but ccdMPRIntersect's
// portal refinement loops without a cap. GJK returns "no intersection" also when it runs out of
// iterations, so the trampoline counts support calls: a test that used them all reports a hit.
//
// "No intersection" is believed only with a proof: a direction d in which the Minkowski
// difference's support point w = s1(d) - s2(-d) has w . d < 0, so that the whole difference lies
// on the far side of a plane through the origin. libccd's own exit for separated bodies is that
// test, but its other exits give up without one. In doSimplex2, when the origin lies about
// 1.5e-8 from the line through the first two support points A and B (inside the segment), the
// squared length of the new direction (AB x AO) x AB = |AB|^2 |AB x AO|^2 can fall under
// CCD_EPS while |AB x AO|^2, tested just before for "origin on the segment", does not (|AB| < 1);
// __ccdGJK then returns "not found" for bodies that overlap deeply (fuzz/fuzz_motion,
// regress-ccd-gjk-line-exit: a sphere robot swept along a box's diagonal to its corner). Every
// such exit means the origin is on or next to a simplex feature, that is touching or
// overlapping (within the contact margin): without the proof the answer is a hit.
// The trampoline evaluates the proof for every support pair libccd asks for (support1, then
// support2 on the negated direction: libccd's __ccdSupport).

namespace {

template <int Dim>
using VecC = Eigen::Matrix<ccd_real_t, Dim, 1>;  // libccd's precision

// The last support1 call (direction and point, as libccd saw them) and whether some support
// pair proved the bodies apart.
struct CcdSeparation {
  ccd_vec3_t dir{};
  ccd_vec3_t s1{};
  bool have_s1 = false;
  bool proved = false;
};

template <int Dim>
struct CcdBody {
  const Robot<Dim>* robot = nullptr;        // the swept robot, or
  const Obstacle<Dim>* obstacle = nullptr;  // an obstacle grown by margin
  const Vec<Dim>* vertex_pool = nullptr;
  VecC<Dim> origin = VecC<Dim>::Zero();  // subtracted from every point
  VecC<Dim> seg_a = VecC<Dim>::Zero();   // swept robot: segment, relative to origin
  VecC<Dim> seg_b = VecC<Dim>::Zero();
  ccd_real_t margin = 0;
  ccd_real_t inv_scale = 1;  // every point libccd sees is (p - origin) * inv_scale
  std::uint32_t* support_calls = nullptr;
  CcdSeparation* separation = nullptr;
};

template <int Dim>
VecC<Dim> box_support(const VecC<Dim>& half, const VecC<Dim>& dir) {
  VecC<Dim> s;
  for (int i = 0; i < Dim; ++i) s[i] = dir[i] >= ccd_real_t(0) ? half[i] : -half[i];
  return s;
}

template <int Dim>
VecC<Dim> body_support(const CcdBody<Dim>& body, const VecC<Dim>& dir) {
  const ccd_real_t len = dir.norm();
  const VecC<Dim> unit = len > ccd_real_t(0) ? VecC<Dim>(dir / len) : VecC<Dim>::Zero();
  if (body.obstacle == nullptr) {
    VecC<Dim> s = dir.dot(body.seg_b - body.seg_a) >= ccd_real_t(0) ? body.seg_b : body.seg_a;
    const Robot<Dim>& robot = *body.robot;
    if (robot.kind == RobotKind::sphere) {
      s += static_cast<ccd_real_t>(robot.radius) * unit;
    } else if (robot.kind == RobotKind::box) {
      s += box_support<Dim>(robot.half_extents.template cast<ccd_real_t>(), dir);
    }
    return s;
  }
  const Obstacle<Dim>& o = *body.obstacle;
  const VecC<Dim> center = o.center.template cast<ccd_real_t>() - body.origin;
  VecC<Dim> s = center;
  switch (o.kind) {
    case ShapeKind::box:
      s += box_support<Dim>(o.half_extents.template cast<ccd_real_t>(), dir);
      break;
    case ShapeKind::oriented_box: {
      const Eigen::Matrix<ccd_real_t, Dim, Dim> rot = o.rotation.template cast<ccd_real_t>();
      s +=
          rot * box_support<Dim>(o.half_extents.template cast<ccd_real_t>(), rot.transpose() * dir);
      break;
    }
    case ShapeKind::sphere:
      s += static_cast<ccd_real_t>(o.radius) * unit;
      break;
    case ShapeKind::capsule: {
      const VecC<Dim> a = o.a.template cast<ccd_real_t>() - body.origin;
      const VecC<Dim> b = o.b.template cast<ccd_real_t>() - body.origin;
      s = (dir.dot(b - a) >= ccd_real_t(0) ? b : a) + static_cast<ccd_real_t>(o.radius) * unit;
      break;
    }
    case ShapeKind::cylinder:
      if constexpr (Dim == 3) {
        // The cap (of the two) the direction points to, then the rim point of that cap farthest
        // along the direction's part across the axis. Along the axis itself every rim point is
        // as far: the cap centre is one of them.
        const VecC<3> u = o.rotation.col(2).template cast<ccd_real_t>();
        const ccd_real_t along = dir.dot(u);
        const ccd_real_t h = static_cast<ccd_real_t>(o.half_extents[2]);
        s += (along >= ccd_real_t(0) ? h : -h) * u;
        const VecC<3> across = dir - along * u;
        const ccd_real_t across_len = across.norm();
        if (across_len > ccd_real_t(0)) {
          s += static_cast<ccd_real_t>(o.radius) / across_len * across;
        }
      }
      break;
    case ShapeKind::polytope: {
      const Vec<Dim>* v = body.vertex_pool + o.first_vertex;
      ccd_real_t best = -std::numeric_limits<ccd_real_t>::infinity();
      for (std::int32_t i = 0; i < o.vertex_count; ++i) {
        const VecC<Dim> p = v[i].template cast<ccd_real_t>() - body.origin;
        const ccd_real_t h = p.dot(dir);
        if (h > best) {
          best = h;
          s = p;
        }
      }
      break;
    }
  }
  return s + body.margin * unit;
}

// The one trampoline from libccd's support callbacks to ours (support1 and support2 both).
template <int Dim>
void ccd_support(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const auto& body = *static_cast<const CcdBody<Dim>*>(obj);
  VecC<Dim> d;
  for (int i = 0; i < Dim; ++i) d[i] = dir->v[i];
  const VecC<Dim> s = body_support<Dim>(body, d) * body.inv_scale;
  for (int i = 0; i < Dim; ++i) out->v[i] = s[i];
  if constexpr (Dim == 2) {  // the prism's z extent
    out->v[2] = dir->v[2] >= ccd_real_t(0) ? ccd_real_t(1) : ccd_real_t(-1);
  }
  if (body.support_calls != nullptr) ++*body.support_calls;
  if (body.separation != nullptr) {
    CcdSeparation& sep = *body.separation;
    if (body.obstacle == nullptr) {  // support1: the swept robot, along dir
      sep.dir = *dir;
      sep.s1 = *out;
      sep.have_s1 = true;
    } else if (sep.have_s1) {  // support2: the obstacle, along -dir
      ccd_real_t h = 0;
      for (int i = 0; i < 3; ++i) h += (sep.s1.v[i] - out->v[i]) * sep.dir.v[i];
      sep.proved = sep.proved || h < ccd_real_t(0);
      sep.have_s1 = false;
    }
  }
}

template <int Dim>
VecC<Dim> body_center(const CcdBody<Dim>& body) {
  if (body.obstacle == nullptr) return (body.seg_a + body.seg_b) * ccd_real_t(0.5);
  return body.obstacle->center.template cast<ccd_real_t>() - body.origin;
}

template <int Dim>
void ccd_center(const void* obj, ccd_vec3_t* out) {
  const auto& body = *static_cast<const CcdBody<Dim>*>(obj);
  const VecC<Dim> c = body_center<Dim>(body) * body.inv_scale;
  out->v[2] = 0;
  for (int i = 0; i < Dim; ++i) out->v[i] = c[i];
}

// Start GJK along the line between the centres: the first support point is then an extreme
// point of the Minkowski difference on the far side from the origin, which for separated
// bodies usually ends the test in one or two iterations.
template <int Dim>
void ccd_first_dir(const void* obj1, const void* obj2, ccd_vec3_t* dir) {
  const VecC<Dim> c = body_center<Dim>(*static_cast<const CcdBody<Dim>*>(obj1)) -
                      body_center<Dim>(*static_cast<const CcdBody<Dim>*>(obj2));
  dir->v[0] = 1;
  dir->v[1] = 0;
  dir->v[2] = 0;
  if (c.squaredNorm() > ccd_real_t(0)) {
    for (int i = 0; i < Dim; ++i) dir->v[i] = c[i];
  }
}

}  // namespace

template <int Dim>
bool robot_hits_ccd(const Robot<Dim>& robot, const Obstacle<Dim>& o, const Vec<Dim>* vertex_pool,
                    const Vec<Dim>& a, const Vec<Dim>& b, std::uint32_t max_iterations,
                    CollisionStats* stats) {
  // Bounding boxes first: the swept robot's against the grown obstacle's.
  const Vec<Dim> half = robot_half_extents(robot);
  const Vec<Dim> grow = Vec<Dim>::Constant(Scalar(2) * World<Dim>::kContactMargin);
  const Vec<Dim> lo = a.cwiseMin(b) - half;
  const Vec<Dim> hi = a.cwiseMax(b) + half;
  for (int i = 0; i < Dim; ++i) {
    if (hi[i] < o.aabb.lo[i] - grow[i] || lo[i] > o.aabb.hi[i] + grow[i]) return false;
  }
  // Then the segment itself against the grown obstacle's box: an axis-aligned separating plane
  // proves the pair apart at any scale, where GJK cannot. With an obstacle 1e17 to 1e25 units
  // long (a polytope point or an oriented box side far out), the unit scaling below shrinks the
  // gap to the robot under libccd's tolerances and GJK reported hits for motions that miss the
  // obstacle's box (fuzz_scene, regress-scene-ccd-huge-*). The slack covers the slab test's
  // rounding (a few ulps of the coordinates) and stays under World's leaf padding, so that the
  // broadphase never prunes a pair that this test would hand to GJK.
  Scalar reach = half.maxCoeff();
  for (int i = 0; i < Dim; ++i) reach = std::max({reach, std::fabs(a[i]), std::fabs(b[i])});
  const Vec<Dim> slack = grow + Vec<Dim>::Constant(Scalar(4e-6) * reach);
  if (!segment_hits_box<Dim>(a, b, o.aabb.lo - half - slack, o.aabb.hi + half + slack)) {
    return false;
  }
  if (stats != nullptr) ++stats->ccd_calls;

  std::uint32_t support_calls = 0;
  CcdSeparation separation;
  CcdBody<Dim> swept;
  swept.robot = &robot;
  swept.origin = o.center.template cast<ccd_real_t>();
  swept.seg_a = a.template cast<ccd_real_t>() - swept.origin;
  swept.seg_b = b.template cast<ccd_real_t>() - swept.origin;
  swept.support_calls = &support_calls;
  CcdBody<Dim> grown;
  grown.obstacle = &o;
  grown.vertex_pool = vertex_pool;
  grown.origin = swept.origin;
  grown.margin = static_cast<ccd_real_t>(World<Dim>::kContactMargin);
  swept.separation = &separation;
  grown.separation = &separation;
  // Magnify a pair smaller than a unit to unit size: GJK's answer is scale-invariant, libccd's
  // absolute tolerances (and, in 2D, the prism's unit half-height) are not. Without this,
  // obstacles of a few hundredths of a unit were reported free where they overlapped (found by
  // fuzz/fuzz_motion). Pairs of a unit or more are left as they are: shrinking them to unit size
  // made libccd miss overlaps of its own at that scale (tests/test_world.cpp, 2D box robot
  // against a sphere).
  ccd_real_t size = 0;
  for (int i = 0; i < Dim; ++i) {
    size = std::max(size, static_cast<ccd_real_t>(hi[i] - lo[i]));
    size = std::max(size, static_cast<ccd_real_t>(o.aabb.hi[i] - o.aabb.lo[i]));
  }
  const ccd_real_t inv_scale = size > ccd_real_t(0) && size < ccd_real_t(1) ? 1 / size : 1;
  swept.inv_scale = inv_scale;
  grown.inv_scale = inv_scale;

  ccd_t ccd;
  ccd.first_dir = ccd_first_dir<Dim>;
  ccd.support1 = ccd_support<Dim>;
  ccd.support2 = ccd_support<Dim>;
  ccd.center1 = ccd_center<Dim>;
  ccd.center2 = ccd_center<Dim>;
  ccd.max_iterations = max_iterations;
  // ccdGJKIntersect reads none of the tolerances; set for completeness.
  ccd.epa_tolerance = ccd_real_t(1e-4);
  ccd.mpr_tolerance = ccd_real_t(1e-9);
  ccd.dist_tolerance = ccd_real_t(1e-9);
  if (ccdGJKIntersect(&swept, &grown, &ccd) != 0) return true;
  // "Not found" without a separating direction: libccd gave up near a touching simplex.
  if (!separation.proved) return true;
  // __ccdGJK calls support1 once, then once per iteration: more calls than iterations means it
  // used them all (or decided in the very last one): report a collision.
  return support_calls > max_iterations;
}

template <int Dim>
bool robot_hits(const Robot<Dim>& robot, const Obstacle<Dim>& o, const Vec<Dim>* vertex_pool,
                const Vec<Dim>& a, const Vec<Dim>& b, const NarrowphaseOptions& options,
                CollisionStats* stats) {
  if (stats != nullptr) ++stats->narrowphase;
  if (!options.force_ccd && has_analytic_path(robot.kind, o.kind)) {
    return robot_hits_analytic<Dim>(robot, o, a, b);
  }
  return robot_hits_ccd<Dim>(robot, o, vertex_pool, a, b, options.ccd_max_iterations, stats);
}

template <int Dim>
bool motion_free_brute_force(const World<Dim>& world, const Vec<Dim>& a_in, const Vec<Dim>& b_in,
                             const NarrowphaseOptions& options) {
  if (!world.finalized() || !world.in_bounds(a_in) || !world.in_bounds(b_in)) return false;
  // From the lexicographically smaller end, as World::motion_free sweeps.
  const bool swap = lexicographically_less<Dim>(b_in, a_in);
  const Vec<Dim>& a = swap ? b_in : a_in;
  const Vec<Dim>& b = swap ? a_in : b_in;
  for (std::int32_t i = 0; i < world.obstacle_count(); ++i) {
    if (robot_hits<Dim>(world.robot(), world.obstacle(i), world.vertex_pool(), a, b, options,
                        nullptr)) {
      return false;
    }
  }
  return true;
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------
// World

namespace {

template <int Dim>
bool all_finite(const Vec<Dim>& v) {
  for (int i = 0; i < Dim; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

template <int Dim>
bool all_positive(const Vec<Dim>& v) {
  for (int i = 0; i < Dim; ++i) {
    if (!(v[i] > Scalar(0))) return false;
  }
  return true;
}

template <int Dim>
bool finite_box(const Aabb<Dim>& box) {
  return all_finite<Dim>(box.lo) && all_finite<Dim>(box.hi);
}

bool positive_finite(Scalar x) { return std::isfinite(x) && x > Scalar(0); }

Status open_for_adding(bool initialized, bool finalized) {
  if (!initialized) return Status::not_initialized;
  if (finalized) return Status::world_not_finalized;
  return Status::ok;
}

template <int Dim>
bool robot_valid(const Robot<Dim>& robot) {
  if (!std::isfinite(robot.radius) || robot.radius < Scalar(0)) return false;
  if (!all_finite<Dim>(robot.half_extents)) return false;
  for (int i = 0; i < Dim; ++i) {
    if (robot.half_extents[i] < Scalar(0)) return false;
  }
  switch (robot.kind) {
    case RobotKind::point:
      return true;
    case RobotKind::sphere:
      return robot.radius > Scalar(0);
    case RobotKind::box:
      return all_positive<Dim>(robot.half_extents);
  }
  return false;  // not a RobotKind
}

}  // namespace

template <int Dim>
Status World<Dim>::init(const Aabb<Dim>& bounds, const Robot<Dim>& robot, void* storage,
                        std::size_t storage_bytes, std::int32_t max_obstacles,
                        std::int32_t max_vertices) {
  if (max_obstacles < 0 || max_vertices < 0 || max_obstacles > kMaxObstaclesLimit) {
    return Status::invalid_argument;
  }
  if (!finite_box<Dim>(bounds)) return Status::invalid_argument;
  for (int i = 0; i < Dim; ++i) {
    if (!(bounds.lo[i] < bounds.hi[i])) return Status::invalid_argument;
  }
  if (!robot_valid<Dim>(robot)) return Status::invalid_argument;
  const Vec<Dim> half = detail::robot_half_extents(robot);
  if (!all_finite<Dim>(Vec<Dim>(bounds.lo - half)) ||
      !all_finite<Dim>(Vec<Dim>(bounds.hi + half))) {
    return Status::invalid_argument;
  }

  // bytes_required() in 64 bits: on a 32-bit target it could wrap, and a wrapped size must not
  // pass for a big enough buffer.
  const auto o = static_cast<std::uint64_t>(max_obstacles);
  const auto v = static_cast<std::uint64_t>(max_vertices);
  auto up = [](std::uint64_t n) {
    return (n + kStorageAlignment - 1) / kStorageAlignment * kStorageAlignment;
  };
  const std::uint64_t obstacle_bytes = up(o * sizeof(Obstacle<Dim>));
  const std::uint64_t vertex_bytes = up(v * sizeof(Vec<Dim>));
  const std::uint64_t node_bytes = up(2 * o * sizeof(BvhNode));
  const std::uint64_t item_bytes = up(o * sizeof(std::int32_t));
  const std::uint64_t required = obstacle_bytes + vertex_bytes + node_bytes + item_bytes;
  if (required > std::numeric_limits<std::size_t>::max()) return Status::storage_too_small;
  if (required > 0 && (storage == nullptr || storage_bytes < required)) {
    return Status::storage_too_small;
  }
  if (reinterpret_cast<std::uintptr_t>(storage) % kStorageAlignment != 0) {
    return Status::storage_misaligned;
  }

  // Every offset is below required, which fits a size_t.
  auto* base = static_cast<std::byte*>(storage);
  const auto vertex_at = static_cast<std::size_t>(obstacle_bytes);
  const auto node_at = static_cast<std::size_t>(obstacle_bytes + vertex_bytes);
  const auto item_at = static_cast<std::size_t>(obstacle_bytes + vertex_bytes + node_bytes);
  bounds_ = bounds;
  robot_ = robot;
  robot_half_ = half;
  obstacles_ = reinterpret_cast<Obstacle<Dim>*>(base);
  vertices_ = reinterpret_cast<Vec<Dim>*>(base + vertex_at);
  bvh_nodes_ = reinterpret_cast<BvhNode*>(base + node_at);
  bvh_items_ = reinterpret_cast<std::int32_t*>(base + item_at);
  if (max_obstacles == 0) {
    obstacles_ = nullptr;
    bvh_nodes_ = nullptr;
    bvh_items_ = nullptr;
  }
  if (max_vertices == 0) vertices_ = nullptr;
  max_obstacles_ = max_obstacles;
  max_vertices_ = max_vertices;
  obstacle_count_ = 0;
  vertex_count_ = 0;
  bvh_node_count_ = 0;
  pad_ = 0;
  ++generation_;
  initialized_ = true;
  finalized_ = false;
  return Status::ok;
}

// The common tail of add_*: o is valid; checks its box and the capacity, then stores it.
template <int Dim>
Status World<Dim>::add(const Obstacle<Dim>& o) {
  // Finite inputs can still overflow (a centre near FLT_MAX): the boxes the broadphase uses
  // must be finite.
  const Aabb<Dim> inflated = leaf_box(o);
  if (!finite_box<Dim>(o.aabb) || !finite_box<Dim>(inflated)) return Status::invalid_argument;
  if (obstacle_count_ >= max_obstacles_) return Status::capacity_exceeded;
  new (&obstacles_[obstacle_count_]) Obstacle<Dim>(o);
  ++obstacle_count_;
  ++generation_;
  return Status::ok;
}

template <int Dim>
Status World<Dim>::add_box(const Vec<Dim>& center, const Vec<Dim>& full_size) {
  if (const Status s = open_for_adding(initialized_, finalized_); s != Status::ok) return s;
  if (!all_finite<Dim>(center) || !all_finite<Dim>(full_size) || !all_positive<Dim>(full_size)) {
    return Status::invalid_argument;
  }
  Obstacle<Dim> o;
  o.kind = ShapeKind::box;
  o.center = center;
  o.half_extents = full_size / Scalar(2);
  o.aabb = {center - o.half_extents, center + o.half_extents};
  return add(o);
}

template <int Dim>
Status World<Dim>::add_oriented_box(const Vec<Dim>& center, const Vec<Dim>& full_size,
                                    const Mat<Dim>& rotation) {
  if (const Status s = open_for_adding(initialized_, finalized_); s != Status::ok) return s;
  if (!all_finite<Dim>(center) || !all_finite<Dim>(full_size) || !all_positive<Dim>(full_size)) {
    return Status::invalid_argument;
  }
  for (int i = 0; i < Dim * Dim; ++i) {
    if (!std::isfinite(rotation.data()[i])) return Status::invalid_argument;
  }
  // Orthonormal to float precision (a reflection is allowed: a box is symmetric).
  const Mat<Dim> gram = rotation.transpose() * rotation - Mat<Dim>::Identity();
  if (!(gram.cwiseAbs().maxCoeff() <= Scalar(1e-4))) return Status::invalid_argument;
  Obstacle<Dim> o;
  o.kind = ShapeKind::oriented_box;
  o.center = center;
  o.half_extents = full_size / Scalar(2);
  o.rotation = rotation;
  const Vec<Dim> reach = rotation.cwiseAbs() * o.half_extents;
  o.aabb = {center - reach, center + reach};
  return add(o);
}

template <int Dim>
Status World<Dim>::add_sphere(const Vec<Dim>& center, Scalar radius) {
  if (const Status s = open_for_adding(initialized_, finalized_); s != Status::ok) return s;
  if (!all_finite<Dim>(center) || !positive_finite(radius)) return Status::invalid_argument;
  Obstacle<Dim> o;
  o.kind = ShapeKind::sphere;
  o.center = center;
  o.radius = radius;
  o.aabb = {center - Vec<Dim>::Constant(radius), center + Vec<Dim>::Constant(radius)};
  return add(o);
}

template <int Dim>
Status World<Dim>::add_capsule(const Vec<Dim>& a, const Vec<Dim>& b, Scalar radius) {
  if (const Status s = open_for_adding(initialized_, finalized_); s != Status::ok) return s;
  if (!all_finite<Dim>(a) || !all_finite<Dim>(b) || !positive_finite(radius)) {
    return Status::invalid_argument;
  }
  Obstacle<Dim> o;
  o.kind = ShapeKind::capsule;
  o.a = a;
  o.b = b;
  o.radius = radius;
  o.center = (a + b) / Scalar(2);
  o.aabb = {a.cwiseMin(b) - Vec<Dim>::Constant(radius), a.cwiseMax(b) + Vec<Dim>::Constant(radius)};
  return add(o);
}

template <int Dim>
Status World<Dim>::add_polytope(const Vec<Dim>* vertices, std::int32_t count) {
  if (const Status s = open_for_adding(initialized_, finalized_); s != Status::ok) return s;
  if (vertices == nullptr || count < Dim + 1) return Status::invalid_argument;
  Vec<Dim> sum = Vec<Dim>::Zero();
  Aabb<Dim> box{vertices[0], vertices[0]};
  for (std::int32_t i = 0; i < count; ++i) {
    if (!all_finite<Dim>(vertices[i])) return Status::invalid_argument;
    sum += vertices[i];
    box.lo = box.lo.cwiseMin(vertices[i]);
    box.hi = box.hi.cwiseMax(vertices[i]);
  }
  Obstacle<Dim> o;
  o.kind = ShapeKind::polytope;
  o.center = sum / static_cast<Scalar>(count);
  // The mean of the vertices lies in their hull; keep it there when the sum overflowed.
  if (!all_finite<Dim>(o.center)) o.center = (box.lo + box.hi) / Scalar(2);
  o.aabb = box;
  o.first_vertex = vertex_count_;
  o.vertex_count = count;
  if (!finite_box<Dim>(leaf_box(o)) || !all_finite<Dim>(o.center)) return Status::invalid_argument;
  if (obstacle_count_ >= max_obstacles_ || count > max_vertices_ - vertex_count_) {
    return Status::capacity_exceeded;
  }
  const Status status = add(o);
  if (status != Status::ok) return status;
  for (std::int32_t i = 0; i < count; ++i) {
    new (&vertices_[vertex_count_ + i]) Vec<Dim>(vertices[i]);
  }
  vertex_count_ += count;
  return Status::ok;
}

template <int Dim>
Status World<Dim>::add_cylinder(const Vec<Dim>& center, const Vec<Dim>& axis, Scalar height,
                                Scalar radius) requires(Dim == 3) {
  // (The body under if constexpr: clang 14 instantiates a constrained member of an explicitly
  // instantiated class whatever its constraint says, and World<2> has no 3D vectors.)
  if constexpr (Dim != 3) {
    return Status::invalid_argument;
  } else {
    if (const Status s = open_for_adding(initialized_, finalized_); s != Status::ok) return s;
    if (!all_finite<Dim>(center) || !all_finite<Dim>(axis) || !positive_finite(height) ||
        !positive_finite(radius)) {
      return Status::invalid_argument;
    }
    // A unit axis to float precision, as add_oriented_box asks an orthonormal rotation; stored
    // normalised, so that the support function's cap and rim points lie where the caller meant.
    const Scalar len = axis.norm();
    if (!(std::fabs(len - Scalar(1)) <= Scalar(1e-4))) return Status::invalid_argument;
    Obstacle<Dim> o;
    o.kind = ShapeKind::cylinder;
    o.center = center;
    const Vec<3> u = axis / len;
    // Columns 0 and 1: across the axis, from the world axis least along it (Eigen/Core has no
    // cross product; lib/ includes no more of Eigen).
    auto cross = [](const Vec<3>& x, const Vec<3>& y) {
      return Vec<3>(x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2],
                    x[0] * y[1] - x[1] * y[0]);
    };
    int least = 0;
    u.cwiseAbs().minCoeff(&least);
    const Vec<3> v = cross(u, Vec<3>::Unit(least)).normalized();
    o.rotation.col(0) = v;
    o.rotation.col(1) = cross(u, v);
    o.rotation.col(2) = u;
    o.radius = radius;
    o.half_extents = Vec<3>(radius, radius, height / Scalar(2));
    o.a = center - o.half_extents[2] * u;
    o.b = center + o.half_extents[2] * u;
    const Vec<3> reach = detail::cylinder_reach<3>(u, o.half_extents[2], radius);
    o.aabb = {center - reach, center + reach};
    return add(o);
  }
}

template <int Dim>
Aabb<Dim> World<Dim>::leaf_box(const Obstacle<Dim>& o) const {
  return {o.aabb.lo - robot_half_, o.aabb.hi + robot_half_};
}

// Builds the tree top-down over bvh_items_ with a median split (nth_element on the box centres
// along the widest axis of the centres). A range of m items splits into floor(m/2) and
// ceil(m/2), so the range at depth k holds at most ceil(m / 2^k) items and every leaf (one
// item) is at depth <= ceil(log2 n) <= 30 for n <= kMaxObstaclesLimit = 2^30. The build and
// query stacks push at most one entry per level besides the current node: 31 < kBvhStackSize.
// With one item per leaf a subtree over m items has 2m - 1 nodes, which places every node
// without recursion: left child = node + 1, right child = node + 2 floor(m/2).
template <int Dim>
Status World<Dim>::finalize() {
  if (!initialized_) return Status::not_initialized;
  if (finalized_) return Status::ok;
  // Rounding slack: a Scalar slab test on a segment inside the bounds errs by a few ulps of
  // the bounds' size (and of the robot's, which reaches obstacles outside them). Leaves that
  // only prune (a narrowphase decides) are grown by pad_, which also covers libccd's contact
  // margin twice; inner nodes by 2 pad_ over their leaves' exact boxes, so a node test never
  // rejects what one of its leaves' tests would accept.
  Scalar scale = robot_half_.maxCoeff();
  for (int i = 0; i < Dim; ++i) {
    scale = std::max(
        {scale, std::fabs(bounds_.lo[i]), std::fabs(bounds_.hi[i]), bounds_.hi[i] - bounds_.lo[i]});
  }
  pad_ = Scalar(1e-5) * scale + Scalar(2) * kContactMargin;

  const std::int32_t n = obstacle_count_;
  for (std::int32_t i = 0; i < n; ++i) bvh_items_[i] = i;
  struct Range {
    std::int32_t node, begin, end;
  };
  Range stack[kBvhStackSize];
  int top = 0;
  if (n > 0) stack[top++] = {0, 0, n};
  const bool exact_boxes = robot_.kind != RobotKind::sphere;
  while (top > 0) {
    const Range r = stack[--top];
    Aabb<Dim> box = leaf_box(obstacles_[bvh_items_[r.begin]]);
    Aabb<Dim> centres{box.lo + box.hi, box.lo + box.hi};  // twice the centres
    for (std::int32_t k = r.begin + 1; k < r.end; ++k) {
      const Aabb<Dim> b = leaf_box(obstacles_[bvh_items_[k]]);
      box.lo = box.lo.cwiseMin(b.lo);
      box.hi = box.hi.cwiseMax(b.hi);
      centres.lo = centres.lo.cwiseMin(Vec<Dim>(b.lo + b.hi));
      centres.hi = centres.hi.cwiseMax(Vec<Dim>(b.lo + b.hi));
    }
    BvhNode* node = new (&bvh_nodes_[r.node]) BvhNode{};
    if (r.end - r.begin == 1) {
      const std::int32_t item = bvh_items_[r.begin];
      node->index = item;
      node->box = box;
      node->tag = kLeafExact;
      if (obstacles_[item].kind != ShapeKind::box || !exact_boxes) {
        const Vec<Dim> grow = Vec<Dim>::Constant(pad_);
        node->box = {box.lo - grow, box.hi + grow};
        node->tag = kLeafNarrow;
      }
      continue;
    }
    const Vec<Dim> grow = Vec<Dim>::Constant(Scalar(2) * pad_);
    node->box = {box.lo - grow, box.hi + grow};
    node->tag = kInner;
    int axis = 0;
    (centres.hi - centres.lo).maxCoeff(&axis);
    const std::int32_t half = (r.end - r.begin) / 2;
    const Obstacle<Dim>* obstacles = obstacles_;
    std::nth_element(bvh_items_ + r.begin, bvh_items_ + r.begin + half, bvh_items_ + r.end,
                     [obstacles, axis](std::int32_t x, std::int32_t y) {
                       const Scalar cx = obstacles[x].aabb.lo[axis] + obstacles[x].aabb.hi[axis];
                       const Scalar cy = obstacles[y].aabb.lo[axis] + obstacles[y].aabb.hi[axis];
                       return cx < cy || (cx == cy && x < y);
                     });
    node->index = r.node + 2 * half;
    IBRRT_ASSERT(top + 2 <= kBvhStackSize);
    stack[top++] = {node->index, r.begin + half, r.end};
    stack[top++] = {r.node + 1, r.begin, r.begin + half};
  }
  bvh_node_count_ = n > 0 ? 2 * n - 1 : 0;
  ++generation_;
  finalized_ = true;
  return Status::ok;
}

template <int Dim>
bool World<Dim>::in_bounds(const Vec<Dim>& x) const {
  if (!initialized_) return false;
  for (int i = 0; i < Dim; ++i) {
    if (!(x[i] >= bounds_.lo[i] && x[i] <= bounds_.hi[i])) return false;
  }
  return true;
}

template <int Dim>
Scalar World<Dim>::bounds_measure() const {
  if (!initialized_) return 0;
  Scalar m = 1;
  for (int i = 0; i < Dim; ++i) m *= bounds_.hi[i] - bounds_.lo[i];
  return m;
}

template <int Dim>
bool World<Dim>::hits(const Robot<Dim>& robot, const Obstacle<Dim>& o, const Vec<Dim>& a,
                      const Vec<Dim>& b, CollisionStats* stats) const {
  detail::NarrowphaseOptions options;
  options.ccd_max_iterations = ccd_max_iterations_;
  options.force_ccd = force_ccd_;
  return detail::robot_hits<Dim>(robot, o, vertices_, a, b, options, stats);
}

template <int Dim>
bool World<Dim>::state_free(const Vec<Dim>& x, CollisionStats* stats) const {
  return sweep_free<false>(x, x, robot_, 0, stats);
}

template <int Dim>
bool World<Dim>::motion_free(const Vec<Dim>& a, const Vec<Dim>& b, CollisionStats* stats) const {
  // Symmetric to the bit: the segment is always swept from its lexicographically smaller end.
  // The planners test an edge from whichever end they hold, a path is read from start to goal,
  // and at extreme scales the rounding of the two directions differs (fuzz_planner found paths
  // whose edges had been accepted one way and failed the other).
  return detail::lexicographically_less<Dim>(b, a) ? sweep_free<false>(b, a, robot_, 0, stats)
                                                   : sweep_free<false>(a, b, robot_, 0, stats);
}

template <int Dim>
Robot<Dim> World<Dim>::grown_robot(Scalar margin) const {
  switch (robot_.kind) {
    case RobotKind::point:
      return Robot<Dim>::sphere(margin);
    case RobotKind::sphere:
      return Robot<Dim>::sphere(robot_.radius + margin);
    case RobotKind::box:
      break;
  }
  Robot<Dim> grown = robot_;
  grown.half_extents = robot_.half_extents + Vec<Dim>::Constant(margin);
  return grown;
}

template <int Dim>
bool World<Dim>::motion_clear(const Vec<Dim>& a, const Vec<Dim>& b, Scalar margin,
                              CollisionStats* stats) const {
  if (!(margin > Scalar(0))) {
    // 0 is motion_free itself; so, defensively, is a negative or NaN margin.
    return motion_free(a, b, stats);
  }
  const Robot<Dim> grown = grown_robot(margin);
  return detail::lexicographically_less<Dim>(b, a) ? sweep_free<true>(b, a, grown, margin, stats)
                                                   : sweep_free<true>(a, b, grown, margin, stats);
}

// The hot path. Per node: the segment's bounding box against the node box (comparisons only),
// then a slab test with precomputed reciprocals (inner nodes and pruning leaves, whose padded
// boxes carry the slack for the reciprocals' rounding and libccd's margin), or the exact divided
// slab test (box leaves, where it is the whole narrowphase). Stops at the first hit.
// kGrown (motion_clear): `robot` is the robot grown by `grow`, so every node box grows by `grow`
// as well, and every leaf becomes a pruning leaf (its box grown by pad_ too) whose narrowphase
// tests the grown robot: a point grown into a ball is no longer decided by the leaf box alone.
template <int Dim>
template <bool kGrown>
bool World<Dim>::sweep_free(const Vec<Dim>& a, const Vec<Dim>& b, const Robot<Dim>& robot,
                            Scalar grow, CollisionStats* stats) const {
  IBRRT_ASSERT(finalized_);
  if (!finalized_) return false;
  if (stats != nullptr) ++stats->queries;
  if (!in_bounds(a) || !in_bounds(b)) return false;
  if (bvh_node_count_ == 0) return true;

  const Vec<Dim> d = b - a;
  const Vec<Dim> seg_lo = a.cwiseMin(b);
  const Vec<Dim> seg_hi = a.cwiseMax(b);
  Scalar inv[Dim];
  for (int i = 0; i < Dim; ++i) inv[i] = d[i] != Scalar(0) ? Scalar(1) / d[i] : Scalar(0);
  auto slab = [&](const Vec<Dim>& lo, const Vec<Dim>& hi) {
    Scalar t0 = 0;
    Scalar t1 = 1;
    for (int i = 0; i < Dim; ++i) {
      if (d[i] == Scalar(0)) continue;  // the bounding-box test covers this axis
      const Scalar ta = (lo[i] - a[i]) * inv[i];
      const Scalar tb = (hi[i] - a[i]) * inv[i];
      t0 = std::max(t0, std::min(ta, tb));
      t1 = std::min(t1, std::max(ta, tb));
    }
    return t0 <= t1;
  };

  std::uint32_t visited = 0;
  bool free = true;
  std::int32_t stack[kBvhStackSize];
  int top = 0;
  std::int32_t node_index = 0;
  for (;;) {
    const BvhNode& node = bvh_nodes_[node_index];
    ++visited;
    Aabb<Dim> box = node.box;
    std::int32_t tag = node.tag;
    if (tag == kLeafExact && (kGrown || force_ccd_)) {  // (force_ccd_: a testing aid)
      box = {node.box.lo - Vec<Dim>::Constant(pad_), node.box.hi + Vec<Dim>::Constant(pad_)};
      tag = kLeafNarrow;
    }
    if constexpr (kGrown) {
      box = {box.lo - Vec<Dim>::Constant(grow), box.hi + Vec<Dim>::Constant(grow)};
    } else {
      (void)grow;
    }
    bool overlap = true;
    for (int i = 0; i < Dim; ++i) {
      overlap = overlap && seg_hi[i] >= box.lo[i] && seg_lo[i] <= box.hi[i];
    }
    if (overlap) {
      if (tag == kInner) {
        if (slab(box.lo, box.hi)) {
          IBRRT_ASSERT(top < kBvhStackSize);
          stack[top++] = node.index;
          node_index = node_index + 1;
          continue;
        }
      } else if (tag == kLeafExact) {
        if (stats != nullptr) ++stats->narrowphase;
        if (detail::segment_hits_box<Dim>(a, b, box.lo, box.hi)) {
          free = false;
          break;
        }
      } else if (slab(box.lo, box.hi) &&
                 hits(kGrown ? robot : robot_, obstacles_[node.index], a, b, stats)) {
        free = false;
        break;
      }
    }
    if (top == 0) break;
    node_index = stack[--top];
  }
  if (stats != nullptr) stats->broadphase_nodes += visited;
  return free;
}

#define IBRRT_INSTANTIATE_COLLISION(D)                                                             \
  template Scalar detail::segment_segment_distance_sq<D>(const Vec<D>&, const Vec<D>&,             \
                                                         const Vec<D>&, const Vec<D>&);            \
  template Scalar detail::segment_box_distance_sq<D>(const Vec<D>&, const Vec<D>&, const Vec<D>&,  \
                                                     const Vec<D>&);                               \
  template Vec<D> detail::cylinder_reach<D>(const Vec<D>&, Scalar, Scalar);                        \
  template bool detail::segment_hits_rounded_box<D>(const Vec<D>&, const Vec<D>&, const Vec<D>&,   \
                                                    const Vec<D>&, Scalar);                        \
  template bool detail::robot_hits_analytic<D>(const Robot<D>&, const Obstacle<D>&, const Vec<D>&, \
                                               const Vec<D>&);                                     \
  template bool detail::robot_hits_ccd<D>(const Robot<D>&, const Obstacle<D>&, const Vec<D>*,      \
                                          const Vec<D>&, const Vec<D>&, std::uint32_t,             \
                                          CollisionStats*);                                        \
  template bool detail::robot_hits<D>(const Robot<D>&, const Obstacle<D>&, const Vec<D>*,          \
                                      const Vec<D>&, const Vec<D>&,                                \
                                      const detail::NarrowphaseOptions&, CollisionStats*);         \
  template bool detail::motion_free_brute_force<D>(const World<D>&, const Vec<D>&, const Vec<D>&,  \
                                                   const detail::NarrowphaseOptions&);             \
  template class World<D>;
IBRRT_INSTANTIATE_COLLISION(2)
IBRRT_INSTANTIATE_COLLISION(3)
#undef IBRRT_INSTANTIATE_COLLISION

}  // namespace ibrrt::inline IBRRT_ABI
