// ibrrt fuzz — the motion test (World::motion_free / state_free) on random shapes against
// independent answers.
//
// The input picks the dimension, a robot, 1 to 4 obstacles of any kind (polytopes with a known
// hull: polygons in convex position, tetrahedra, parallelepipeds, octahedra, plus interior
// points; cylinders in 3D), a scale (2^-4 to 2^5) and an offset (up to 256 units) applied to
// everything, and a segment (random, zero length, or ending on an obstacle's feature). Checks, on
// the analytic path and with every test forced to libccd:
//  - state and motion against the twin (tests/support/twin.hpp: clearance marched along the
//  segment, which
//    samples it densely enough to prove "free" everywhere), outside a band of touching;
//  - the BVH against a brute-force loop over the obstacles (detail::motion_free_brute_force):
//    exactly equal;
//  - exact answers where they exist: a point robot among axis-aligned boxes is blocked exactly
//    when a closed box contains it (float comparisons), and a motion from or to a blocked state
//    is blocked.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "fuzz_input.hpp"
#include "fuzz_world_input.hpp"
#include "ibrrt/detail/collision.hpp"
#include "ibrrt/world.hpp"
#include "support/twin.hpp"

namespace {

using namespace ibrrt;
using fuzz::Input;
using fuzz::print_vec;
using test::ShapeInput;
using test::Twin;
using test::Vd;
using test::Verdict;

constexpr int kMaxObstacles = 4;
constexpr int kMaxVertices = 64;

template <int Dim>
Vec<Dim> unit_vec(Input& in) {
  for (int tries = 0; tries < 4; ++tries) {
    const Vec<Dim> v = fuzz::uniform_vec<Dim>(in, -1, 1);
    const Scalar n = v.norm();
    if (n > Scalar(0.1)) return v / n;
  }
  return Vec<Dim>::Unit(0);
}

// Hull vertices in unit coordinates (transformed by the caller), with their faces.
template <int Dim>
void polytope(Input& in, ShapeInput<Dim>& s) {
  const Vec<Dim> c = fuzz::uniform_vec<Dim>(in, -0.5f, 0.5f);
  const Mat<Dim> rot = fuzz::rotation<Dim>(in);
  if constexpr (Dim == 2) {
    // Angles in convex position on an ellipse, at least 0.3 apart: spread k slots over the
    // circle and jitter each within its slot.
    const int k = in.range(3, 7);
    const float slot = 6.2831853f / static_cast<float>(k);
    const float jitter = std::max(0.0f, slot - 0.3f);
    const float rx = in.uniform(0.5f, 1.8f), ry = in.uniform(0.5f, 1.8f);
    const float phase = in.uniform(0, 6.2831853f);
    for (int i = 0; i < k; ++i) {
      const float t = phase + static_cast<float>(i) * slot + in.uniform(0, jitter);
      s.points.push_back(c + rot * Vec<2>(rx * std::cos(t), ry * std::sin(t)));
      s.faces.push_back({i, (i + 1) % k});
    }
  } else {
    Mat<3> m = rot;
    for (int j = 0; j < 3; ++j) m.col(j) *= in.uniform(0.5f, 1.6f);
    std::vector<Vec<3>> base;
    test::unit_polytope_3d(in.byte() % 3, base, s.faces);
    for (const auto& p : base) s.points.push_back(c + m * p);
  }
  s.hull_count = static_cast<int>(s.points.size());
  test::add_interior_points<Dim>(s, in.range(0, 3), [&in] { return in.uniform(0, 1); });
}

// A shape of about unit size near the origin, then scaled by k and moved by o.
template <int Dim>
ShapeInput<Dim> shape(Input& in, Scalar k, const Vec<Dim>& o) {
  ShapeInput<Dim> s;
  // Cylinders (3D) take the polytope byte values from 200 up, so that the inputs of the corpus
  // written before cylinders mostly decode as they did.
  const std::uint8_t kind_byte = in.byte();
  s.kind = static_cast<ShapeKind>(kind_byte % 5);
  if (Dim == 3 && s.kind == ShapeKind::polytope && kind_byte >= 200) s.kind = ShapeKind::cylinder;
  switch (s.kind) {
    case ShapeKind::box:
    case ShapeKind::oriented_box:
      s.center = fuzz::uniform_vec<Dim>(in, -0.5f, 0.5f);
      s.full = fuzz::uniform_vec<Dim>(in, 0.4f, 3.0f);
      if (s.kind == ShapeKind::oriented_box) s.rotation = fuzz::rotation<Dim>(in);
      break;
    case ShapeKind::sphere:
      s.center = fuzz::uniform_vec<Dim>(in, -0.5f, 0.5f);
      s.radius = in.uniform(0.3f, 1.5f);
      break;
    case ShapeKind::capsule:
      s.a = fuzz::uniform_vec<Dim>(in, -1.5f, 1.5f);
      s.b = in.byte() % 8 == 0 ? s.a : fuzz::uniform_vec<Dim>(in, -1.5f, 1.5f);
      s.radius = in.uniform(0.2f, 1.0f);
      break;
    case ShapeKind::polytope:
      polytope<Dim>(in, s);
      break;
    case ShapeKind::cylinder:
      s.center = fuzz::uniform_vec<Dim>(in, -0.5f, 0.5f);
      s.axis = unit_vec<Dim>(in);
      s.height = in.uniform(0.1f, 3.0f);
      s.radius = in.uniform(0.1f, 1.2f);
      break;
  }
  // Where the shapes of one world are: spread over [-3, 3] so that several can meet.
  const Vec<Dim> at = fuzz::uniform_vec<Dim>(in, -3, 3);
  s.center = o + k * (s.center + at);
  s.full *= k;
  s.radius *= k;
  s.height *= k;
  s.a = o + k * (s.a + at);
  s.b = o + k * (s.b + at);
  for (auto& p : s.points) p = o + k * (p + at);
  return s;
}

// A point on a feature of the shape (a corner, a face centre, a surface point), or near it.
template <int Dim>
Vec<Dim> feature_point(Input& in, const ShapeInput<Dim>& s, const Robot<Dim>& robot) {
  Vec<Dim> p = s.center;
  switch (s.kind) {
    case ShapeKind::box:
    case ShapeKind::oriented_box: {
      Vec<Dim> q;
      for (int i = 0; i < Dim; ++i) {
        const int side = in.byte() % 3;  // -1, 0, +1 times the half extent
        q[i] = static_cast<Scalar>(side - 1) * s.full[i] / 2;
      }
      if (robot.kind == RobotKind::box && s.kind == ShapeKind::box && in.flag()) {
        // Where the robot box touches the obstacle box (Minkowski sum corner / face).
        for (int i = 0; i < Dim; ++i) {
          q[i] += q[i] > 0 ? robot.half_extents[i] : (q[i] < 0 ? -robot.half_extents[i] : 0);
        }
      }
      p = s.center + s.rotation * q;
      break;
    }
    case ShapeKind::sphere:
    case ShapeKind::capsule: {
      const Vec<Dim> axis_point = s.kind == ShapeKind::sphere ? s.center : in.flag() ? s.a : s.b;
      Scalar r = s.radius;
      if (robot.kind == RobotKind::sphere) r += robot.radius;
      p = axis_point + r * unit_vec<Dim>(in);
      break;
    }
    case ShapeKind::polytope:
      p = s.points[static_cast<std::size_t>(in.range(0, static_cast<int>(s.points.size()) - 1))];
      break;
    case ShapeKind::cylinder: {
      // A cap centre, a rim point, a point on the side or the centre (grown by a sphere robot).
      Vec<Dim> across = unit_vec<Dim>(in);
      across -= across.dot(s.axis) * s.axis;
      if (across.norm() > Scalar(1e-3)) across.normalize();
      const Scalar grow = robot.kind == RobotKind::sphere ? robot.radius : Scalar(0);
      const int along = in.byte() % 3;  // -1, 0, +1 times the half height
      const Scalar z = static_cast<Scalar>(along - 1) * (s.height / 2 + (along != 1 ? grow : 0));
      const Scalar rho = in.flag() ? s.radius + grow : Scalar(0);
      p = s.center + z * s.axis + rho * across;
      break;
    }
  }
  return p;
}

// IBRRT_FUZZ_VERBOSE=1: the decoded case, for turning a finding into a reproducer.
template <int Dim>
void describe(const Robot<Dim>& robot, const std::vector<ShapeInput<Dim>>& shapes,
              const std::vector<Twin<Dim>>& twins, const Vec<Dim>& a, const Vec<Dim>& b,
              double band) {
  static const char* const kKinds[] = {"box",     "oriented_box", "sphere",
                                       "capsule", "polytope",     "cylinder"};
  std::fprintf(stderr, "%dD robot kind %d radius %.9g\n", Dim, static_cast<int>(robot.kind),
               static_cast<double>(robot.radius));
  print_vec<Dim>("  robot half extents", robot.half_extents);
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const ShapeInput<Dim>& s = shapes[i];
    std::fprintf(stderr, "obstacle %zu: %s radius %.9g\n", i, kKinds[static_cast<int>(s.kind)],
                 static_cast<double>(s.radius));
    print_vec<Dim>("  center", s.center);
    print_vec<Dim>("  full", s.full);
    print_vec<Dim>("  a", s.a);
    if (s.kind == ShapeKind::cylinder) {
      print_vec<Dim>("  axis", s.axis);
      std::fprintf(stderr, "  height %.9g\n", static_cast<double>(s.height));
    }
    print_vec<Dim>("  b", s.b);
    for (int r = 0; r < Dim; ++r) print_vec<Dim>("  rotation row", s.rotation.row(r).transpose());
    for (const auto& p : s.points) print_vec<Dim>("  point", p);
    std::fprintf(stderr, "  twin clearance at a %.9g, at b %.9g\n",
                 test::clearance<Dim>(robot, twins[i], test::to_d<Dim>(a)),
                 test::clearance<Dim>(robot, twins[i], test::to_d<Dim>(b)));
  }
  print_vec<Dim>("segment a", a);
  print_vec<Dim>("segment b", b);
  std::fprintf(stderr, "band %.9g\n", band);
}

template <int Dim>
void run(Input& in) {
  const Scalar k_exp = in.power_of_two(-4, 5);
  const Scalar k = k_exp * in.uniform(1, 2);
  const Vec<Dim> o =
      in.byte() % 4 == 0 ? Vec<Dim>(fuzz::uniform_vec<Dim>(in, -256, 256)) : Vec<Dim>::Zero();
  Robot<Dim> robot = Robot<Dim>::point();
  switch (in.byte() % 3) {
    case 1:
      robot = Robot<Dim>::sphere(in.uniform(0.1f, 0.8f) * k);
      break;
    case 2:
      robot = Robot<Dim>::box(fuzz::uniform_vec<Dim>(in, 0.2f, 1.5f) * k);
      break;
    default:
      break;
  }
  const int count = in.range(1, kMaxObstacles);
  std::vector<ShapeInput<Dim>> shapes;
  std::vector<Twin<Dim>> twins;
  for (int i = 0; i < count; ++i) {
    shapes.push_back(shape<Dim>(in, k, o));
    twins.push_back(test::make_twin<Dim>(shapes.back()));
  }

  alignas(kStorageAlignment) static std::byte
      storage[World<Dim>::bytes_required(kMaxObstacles, kMaxVertices)];
  World<Dim> world;
  const Aabb<Dim> bounds{Vec<Dim>(o - Vec<Dim>::Constant(10 * k)),
                         Vec<Dim>(o + Vec<Dim>::Constant(10 * k))};
  FUZZ_CHECK(world.init(bounds, robot, storage, sizeof(storage), kMaxObstacles, kMaxVertices) ==
                 Status::ok,
             "World::init");
  for (const auto& s : shapes) {
    const Status st = test::add_shape<Dim>(world, s);
    FUZZ_CHECK(st == Status::ok, "add %d: %s", static_cast<int>(s.kind), to_string(st));
  }
  FUZZ_CHECK(world.finalize() == Status::ok, "finalize");

  // The segment: random, zero length, or with an end on a feature of an obstacle.
  Vec<Dim> a = o + k * fuzz::uniform_vec<Dim>(in, -5, 5);
  const int mode = in.byte() % 4;
  if (mode == 1) {
    a = feature_point<Dim>(in, shapes[static_cast<std::size_t>(in.range(0, count - 1))], robot);
  }
  Vec<Dim> b = a;
  if (mode != 2) {
    const Scalar len = in.uniform(0, 6) * k;
    b = a + len * unit_vec<Dim>(in);
  }
  if (mode == 3) {
    b = feature_point<Dim>(in, shapes[static_cast<std::size_t>(in.range(0, count - 1))], robot);
  }
  for (int i = 0; i < Dim; ++i) {  // keep the ends in bounds (bounds are a separate question)
    a[i] = std::clamp(a[i], bounds.lo[i], bounds.hi[i]);
    b[i] = std::clamp(b[i], bounds.lo[i], bounds.hi[i]);
  }

  // The band: touching within it is not compared. World::kContactMargin (1e-5) and the rounding
  // of float coordinates of magnitude |o| + 10 k are well inside it.
  const double band =
      1e-3 * static_cast<double>(k) + 1e-5 * static_cast<double>(o.cwiseAbs().maxCoeff());
  // The twin's premise: every point the World got lies in its polytope's hull. Interior points
  // are pulled 20% of the way to the mean, far more than rounding moves them. The comparisons
  // below would survive a World polytope larger than the twin's by half the band (a "free" state
  // is more than the band away from the twin's shapes).
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    for (std::size_t j = static_cast<std::size_t>(shapes[i].hull_count);
         j < shapes[i].points.size(); ++j) {
      const double g =
          test::polytope_signed_distance<Dim>(twins[i], test::to_d<Dim>(shapes[i].points[j]));
      FUZZ_CHECK(g < band / 2, "obstacle %zu: interior point %zu is %g outside the twin's hull", i,
                 j, g);
    }
  }

  const Verdict state_a = test::classify_state<Dim>(robot, twins, a, band);
  const Verdict state_b = test::classify_state<Dim>(robot, twins, b, band);
  const Verdict motion = test::classify_motion<Dim>(robot, twins, a, b, band, 20000);

  if (std::getenv("IBRRT_FUZZ_VERBOSE") != nullptr) describe<Dim>(robot, shapes, twins, a, b, band);

  bool all_boxes = robot.kind == RobotKind::point;
  for (const auto& s : shapes) all_boxes = all_boxes && s.kind == ShapeKind::box;

  for (int force = 0; force < 2; ++force) {
    world.set_force_ccd(force != 0);
    detail::NarrowphaseOptions options;
    options.ccd_max_iterations = world.ccd_max_iterations();
    options.force_ccd = force != 0;
    const bool free_a = world.state_free(a);
    const bool free_b = world.state_free(b);
    const bool free_ab = world.motion_free(a, b);
    const bool free_ba = world.motion_free(b, a);
    const char* path = force ? "libccd" : "analytic";

    FUZZ_CHECK(state_a == Verdict::unsure || free_a == (state_a == Verdict::free),
               "%s: state_free(a) = %d, the twin says %s", path, free_a, test::name(state_a));
    FUZZ_CHECK(state_b == Verdict::unsure || free_b == (state_b == Verdict::free),
               "%s: state_free(b) = %d, the twin says %s", path, free_b, test::name(state_b));
    FUZZ_CHECK(motion == Verdict::unsure || free_ab == (motion == Verdict::free),
               "%s: motion_free(a, b) = %d, the twin says %s", path, free_ab, test::name(motion));
    FUZZ_CHECK(motion == Verdict::unsure || free_ba == (motion == Verdict::free),
               "%s: motion_free(b, a) = %d, the twin says %s", path, free_ba, test::name(motion));

    FUZZ_CHECK(free_ab == detail::motion_free_brute_force<Dim>(world, a, b, options),
               "%s: BVH and brute force differ on a -> b", path);
    FUZZ_CHECK(free_a == detail::motion_free_brute_force<Dim>(world, a, a, options),
               "%s: BVH and brute force differ on the state a", path);

    if (all_boxes && force == 0) {
      auto inside = [&](const Vec<Dim>& x) {
        for (const auto& s : shapes) {
          const Vec<Dim> lo = s.center - s.full / 2, hi = s.center + s.full / 2;
          if ((x.array() >= lo.array()).all() && (x.array() <= hi.array()).all()) return true;
        }
        return false;
      };
      // The World stores the box as centre and half extents; compare with the same rounding.
      FUZZ_CHECK(free_a == !inside(a), "state_free(a) = %d, closed-box containment says %d", free_a,
                 !inside(a));
      FUZZ_CHECK(free_b == !inside(b), "state_free(b) = %d, closed-box containment says %d", free_b,
                 !inside(b));
      FUZZ_CHECK(free_a || !free_ab, "a motion from a blocked state is free");
      FUZZ_CHECK(free_b || !free_ab, "a motion to a blocked state is free");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  if (in.flag()) {
    run<3>(in);
  } else {
    run<2>(in);
  }
  return 0;
}
