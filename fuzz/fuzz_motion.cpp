// ibrrt fuzz — the motion test (World::motion_free / state_free) on random shapes against
// independent answers.
//
// The input picks the dimension, a robot, 1 to 4 obstacles of any kind (polytopes with a known
// hull: polygons in convex position, tetrahedra, parallelepipeds, octahedra, plus interior
// points; cylinders in 3D), a scale (2^-4 to 2^5) and an offset (up to 256 units) applied to
// everything, and a segment (random, zero length, or ending on an obstacle's feature). Checks, on
// the analytic path and with every test forced to libccd:
//  - state and motion against the twin (twin.hpp: clearance marched along the segment, which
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
#include "twin.hpp"

namespace {

using namespace ibrrt;
using fuzz::Input;
using fuzz::Twin;
using fuzz::Vd;
using fuzz::Verdict;

constexpr int kMaxObstacles = 4;
constexpr int kMaxVertices = 64;

// One obstacle as given to the World (Scalar values), and its twin (built from those values).
template <int Dim>
struct Shape {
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
  std::vector<std::array<int, Dim>> faces;
};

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
void polytope(Input& in, Shape<Dim>& s) {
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
    const int type = in.byte() % 3;
    if (type == 0) {  // tetrahedron
      base = {Vec<3>(1, 1, 1), Vec<3>(1, -1, -1), Vec<3>(-1, 1, -1), Vec<3>(-1, -1, 1)};
      s.faces = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
    } else if (type == 1) {  // parallelepiped: vertex index = x + 2 y + 4 z
      for (int i = 0; i < 8; ++i) {
        base.push_back(Vec<3>(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f));
      }
      for (int axis = 0; axis < 3; ++axis) {
        const int u = 1 << ((axis + 1) % 3);
        const int v = 1 << ((axis + 2) % 3);
        for (int side = 0; side < 2; ++side) {
          const int o = side ? 1 << axis : 0;
          const int q[4] = {o, o + u, o + u + v, o + v};
          s.faces.push_back({q[0], q[1], q[2]});
          s.faces.push_back({q[0], q[2], q[3]});
        }
      }
    } else {  // octahedron: +x, -x, +y, -y, +z, -z
      for (int i = 0; i < 3; ++i) {
        Vec<3> e = Vec<3>::Zero();
        e[i] = 1;
        base.push_back(e);
        base.push_back(-e);
      }
      for (int sx = 0; sx < 2; ++sx) {
        for (int sy = 0; sy < 2; ++sy) {
          for (int sz = 0; sz < 2; ++sz) s.faces.push_back({sx, 2 + sy, 4 + sz});
        }
      }
    }
    for (const auto& p : base) s.points.push_back(c + m * p);
  }
  s.hull_count = static_cast<int>(s.points.size());
  // Interior points: a convex combination of the hull, pulled towards the mean. The twin knows
  // only the hull, so these must lie inside it: the weights are normalised by their sum however
  // small it is (all zero: the mean). Dividing by max(sum, 1e-3) instead scaled a combination
  // with weights summing below 1e-3 towards the origin, outside the hull at times, so the World
  // got a larger polytope than the twin (regress-twin-interior-outside-*).
  Vec<Dim> mean = Vec<Dim>::Zero();
  for (const auto& p : s.points) mean += p;
  mean /= static_cast<Scalar>(s.hull_count);
  const int extra = in.range(0, 3);
  for (int e = 0; e < extra; ++e) {
    Vec<Dim> sum = Vec<Dim>::Zero();
    Scalar weight = 0;
    for (int i = 0; i < s.hull_count; ++i) {
      const Scalar w = in.uniform(0, 1);
      sum += w * s.points[static_cast<std::size_t>(i)];
      weight += w;
    }
    const Vec<Dim> combination = weight > Scalar(0) ? Vec<Dim>(sum / weight) : mean;
    s.points.push_back(mean + Scalar(0.8) * (combination - mean));
  }
}

// A shape of about unit size near the origin, then scaled by k and moved by o.
template <int Dim>
Shape<Dim> shape(Input& in, Scalar k, const Vec<Dim>& o) {
  Shape<Dim> s;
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

template <int Dim>
Twin<Dim> make_twin(const Shape<Dim>& s) {
  Twin<Dim> t;
  t.kind = s.kind;
  t.c = fuzz::to_d<Dim>(s.center);
  t.r = static_cast<double>(s.radius);
  t.a = fuzz::to_d<Dim>(s.a);
  t.b = fuzz::to_d<Dim>(s.b);
  if (s.kind == ShapeKind::box || s.kind == ShapeKind::oriented_box) {
    t.h = fuzz::to_d<Dim>(s.full) / 2.0;
    if (s.kind == ShapeKind::oriented_box) t.rot = s.rotation.template cast<double>();
    fuzz::finish_box_twin<Dim>(t);
  }
  if constexpr (Dim == 3) {
    if (s.kind == ShapeKind::cylinder) {
      return fuzz::make_cylinder_twin(t.c, fuzz::to_d<3>(s.axis), static_cast<double>(s.height),
                                      t.r);
    }
  }
  if (s.kind == ShapeKind::polytope) {
    for (int i = 0; i < s.hull_count; ++i) {
      t.verts.push_back(fuzz::to_d<Dim>(s.points[static_cast<std::size_t>(i)]));
    }
    t.faces = s.faces;
    fuzz::finish_polytope_twin<Dim>(t);
  }
  return t;
}

template <int Dim>
Status add(World<Dim>& w, const Shape<Dim>& s) {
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

// A point on a feature of the shape (a corner, a face centre, a surface point), or near it.
template <int Dim>
Vec<Dim> feature_point(Input& in, const Shape<Dim>& s, const Robot<Dim>& robot) {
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

template <int Dim>
void print_vec(const char* label, const Vec<Dim>& v) {
  std::fprintf(stderr, "%s (", label);
  for (int i = 0; i < Dim; ++i)
    std::fprintf(stderr, "%s%.9g", i ? ", " : "", static_cast<double>(v[i]));
  std::fprintf(stderr, ")\n");
}

// IBRRT_FUZZ_VERBOSE=1: the decoded case, for turning a finding into a reproducer.
template <int Dim>
void describe(const Robot<Dim>& robot, const std::vector<Shape<Dim>>& shapes,
              const std::vector<Twin<Dim>>& twins, const Vec<Dim>& a, const Vec<Dim>& b,
              double band) {
  static const char* const kKinds[] = {"box",     "oriented_box", "sphere",
                                       "capsule", "polytope",     "cylinder"};
  std::fprintf(stderr, "%dD robot kind %d radius %.9g\n", Dim, static_cast<int>(robot.kind),
               static_cast<double>(robot.radius));
  print_vec<Dim>("  robot half extents", robot.half_extents);
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const Shape<Dim>& s = shapes[i];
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
                 fuzz::clearance<Dim>(robot, twins[i], fuzz::to_d<Dim>(a)),
                 fuzz::clearance<Dim>(robot, twins[i], fuzz::to_d<Dim>(b)));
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
  std::vector<Shape<Dim>> shapes;
  std::vector<Twin<Dim>> twins;
  for (int i = 0; i < count; ++i) {
    shapes.push_back(shape<Dim>(in, k, o));
    twins.push_back(make_twin<Dim>(shapes.back()));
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
    const Status st = add<Dim>(world, s);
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
          fuzz::polytope_signed_distance<Dim>(twins[i], fuzz::to_d<Dim>(shapes[i].points[j]));
      FUZZ_CHECK(g < band / 2, "obstacle %zu: interior point %zu is %g outside the twin's hull", i,
                 j, g);
    }
  }

  const Verdict state_a = fuzz::classify_state<Dim>(robot, twins, a, band);
  const Verdict state_b = fuzz::classify_state<Dim>(robot, twins, b, band);
  const Verdict motion = fuzz::classify_motion<Dim>(robot, twins, a, b, band, 20000);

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
               "%s: state_free(a) = %d, the twin says %s", path, free_a, fuzz::name(state_a));
    FUZZ_CHECK(state_b == Verdict::unsure || free_b == (state_b == Verdict::free),
               "%s: state_free(b) = %d, the twin says %s", path, free_b, fuzz::name(state_b));
    FUZZ_CHECK(motion == Verdict::unsure || free_ab == (motion == Verdict::free),
               "%s: motion_free(a, b) = %d, the twin says %s", path, free_ab, fuzz::name(motion));
    FUZZ_CHECK(motion == Verdict::unsure || free_ba == (motion == Verdict::free),
               "%s: motion_free(b, a) = %d, the twin says %s", path, free_ba, fuzz::name(motion));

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
