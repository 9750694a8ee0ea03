// ibrrt — the narrowphase: does the robot, swept along the segment a -> b, touch one obstacle?
//
// Every test is "segment a + t d, t in [0, 1], against the obstacle grown by the robot" (the
// robot is symmetric, so the Minkowski sum with it is the configuration-space obstacle). The
// analytic paths below decide that in Scalar arithmetic on closed sets; the rest go to libccd
// (robot_hits_ccd, in world.cpp), which sees the swept robot and the obstacle grown by
// World::kContactMargin as two convex support functions.
//
// Private to lib/ and the tests: the tests call both paths directly to compare them. The
// templates without a body here are instantiated for Dim = 2 and 3 in world.cpp.
#pragma once

#include <cstdint>

#include "ibrrt/config.hpp"
#include "ibrrt/world.hpp"

namespace ibrrt::inline IBRRT_ABI::detail {

// Every segment below is a -> b, that is a + t (b - a) for t in [0, 1].

// Closed test of the segment against the box [lo, hi]: the bounding boxes (exact comparisons),
// then slabs. Divisions rather than reciprocals: when an end point lies on a face, (face - a)
// and (b - a) round alike and t is exactly 0 or 1, so touching at an end point is a hit. Axes
// along which the segment does not move are a containment test (no 0 * inf), so a segment lying
// in a face is a hit too.
template <int Dim>
inline bool segment_hits_box(const Vec<Dim>& a, const Vec<Dim>& b, const Vec<Dim>& lo,
                             const Vec<Dim>& hi) {
  for (int i = 0; i < Dim; ++i) {
    if ((a[i] < lo[i] && b[i] < lo[i]) || (a[i] > hi[i] && b[i] > hi[i])) return false;
  }
  Scalar t0 = 0;
  Scalar t1 = 1;
  for (int i = 0; i < Dim; ++i) {
    const Scalar d = b[i] - a[i];
    if (d == Scalar(0)) continue;  // inside the slab: the box test above
    Scalar ta = (lo[i] - a[i]) / d;
    Scalar tb = (hi[i] - a[i]) / d;
    if (ta > tb) {
      const Scalar s = ta;
      ta = tb;
      tb = s;
    }
    if (ta > t0) t0 = ta;
    if (tb < t1) t1 = tb;
    if (t0 > t1) return false;
  }
  return true;
}

// Squared distance from the point p to the segment.
template <int Dim>
inline Scalar segment_point_distance_sq(const Vec<Dim>& a, const Vec<Dim>& b, const Vec<Dim>& p) {
  const Vec<Dim> d = b - a;
  const Scalar dd = d.squaredNorm();
  Scalar t = 0;
  if (dd > Scalar(0)) {
    t = (p - a).dot(d) / dd;
    t = t < Scalar(0) ? Scalar(0) : (t > Scalar(1) ? Scalar(1) : t);
  }
  return (a + t * d - p).squaredNorm();
}

// Squared distance between the segments p0 -> p1 and q0 -> q1 (Ericson, Real-Time Collision
// Detection, 5.1.9, with the line parameter from cross products; see world.cpp).
template <int Dim>
Scalar segment_segment_distance_sq(const Vec<Dim>& p0, const Vec<Dim>& p1, const Vec<Dim>& q0,
                                   const Vec<Dim>& q1);

// Squared distance between the segment and the box [lo, hi]: the minimum of a convex piecewise
// quadratic, whose pieces end where the segment crosses a face plane.
template <int Dim>
Scalar segment_box_distance_sq(const Vec<Dim>& a, const Vec<Dim>& b, const Vec<Dim>& lo,
                               const Vec<Dim>& hi);

// The segment against the box [lo, hi] grown by a ball of radius r (closed).
template <int Dim>
bool segment_hits_rounded_box(const Vec<Dim>& a, const Vec<Dim>& b, const Vec<Dim>& lo,
                              const Vec<Dim>& hi, Scalar r);

// The robot's bounding box half extents (0 for a point).
template <int Dim>
inline Vec<Dim> robot_half_extents(const Robot<Dim>& robot) {
  switch (robot.kind) {
    case RobotKind::sphere:
      return Vec<Dim>::Constant(robot.radius);
    case RobotKind::box:
      return robot.half_extents;
    case RobotKind::point:
      break;
  }
  return Vec<Dim>::Zero();
}

// Whether robot_hits_analytic decides this pair; the others go to libccd.
inline bool has_analytic_path(RobotKind robot, ShapeKind shape) {
  switch (shape) {
    case ShapeKind::box:
    case ShapeKind::sphere:
      return true;
    case ShapeKind::oriented_box:
    case ShapeKind::capsule:
      return robot != RobotKind::box;
    case ShapeKind::polytope:
    case ShapeKind::cylinder:  // libccd, for every robot (no closed-form swept test here)
      return false;
  }
  return false;
}

// The reach of a cylinder (unit axis u, half height h, radius r) along each world axis i, from
// its centre: h |u_i| + r sqrt(1 - u_i^2), which its two cap rims attain. In double, then
// rounded up, so that the box contains the cylinder's points as the libccd bridge sees them.
template <int Dim>
Vec<Dim> cylinder_reach(const Vec<Dim>& axis, Scalar half_height, Scalar radius);

// Requires has_analytic_path(robot.kind, o.kind). Exact on closed sets up to Scalar rounding.
template <int Dim>
bool robot_hits_analytic(const Robot<Dim>& robot, const Obstacle<Dim>& o, const Vec<Dim>& a,
                         const Vec<Dim>& b);

// libccd's GJK on (robot swept along a -> b) against (o grown by World::kContactMargin). A test
// that exhausts max_iterations reports a hit, and so does one that ends "not found" without a
// separating direction (see world.cpp). Counts one ccd call in stats (if not null).
template <int Dim>
bool robot_hits_ccd(const Robot<Dim>& robot, const Obstacle<Dim>& o, const Vec<Dim>* vertex_pool,
                    const Vec<Dim>& a, const Vec<Dim>& b, std::uint32_t max_iterations,
                    CollisionStats* stats);

struct NarrowphaseOptions {
  std::uint32_t ccd_max_iterations = 100;
  bool force_ccd = false;  // libccd for every pair
};

// The analytic path where there is one (unless forced), libccd otherwise. Counts one
// narrowphase test in stats.
template <int Dim>
bool robot_hits(const Robot<Dim>& robot, const Obstacle<Dim>& o, const Vec<Dim>* vertex_pool,
                const Vec<Dim>& a, const Vec<Dim>& b, const NarrowphaseOptions& options,
                CollisionStats* stats);

// a < b in lexicographic order. World::motion_free (and its brute-force twin) sweeps a segment
// from its smaller end, so that both directions give one answer to the bit.
template <int Dim>
bool lexicographically_less(const Vec<Dim>& a, const Vec<Dim>& b) {
  for (int i = 0; i < Dim; ++i) {
    if (a[i] != b[i]) return a[i] < b[i];
  }
  return false;
}

// Testing aid: World::motion_free without the broadphase, a loop over every obstacle.
template <int Dim>
bool motion_free_brute_force(const World<Dim>& world, const Vec<Dim>& a, const Vec<Dim>& b,
                             const NarrowphaseOptions& options);

}  // namespace ibrrt::inline IBRRT_ABI::detail
