// ibrrt — World tests.
//
// Against the twin (tests/support/twin.hpp, shared with the fuzzers): an independent,
// distance-based "robot at p against shape" clearance in double precision (closest points,
// signed distances, a complete separating-axis test), never calling the code under test. Every
// clearance g(p) is 1-Lipschitz in p and sign-safe: g > 0 means the robot at p is at least g away
// from the shape, g < 0 that it overlaps it by at least -g. A motion is classified by marching
// along the segment (the step is g - band / 2 while g > band, band / 2 inside the band), so
// "free" is proved for every point of the segment, not only the samples; cases within the band
// of touching are "unsure" and not compared.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "ibrrt/detail/collision.hpp"
#include "ibrrt/detail/rng.hpp"
#include "ibrrt/world.hpp"
#include "support/twin.hpp"

namespace {

using ibrrt::Aabb;
using ibrrt::CollisionStats;
using ibrrt::Obstacle;
using ibrrt::Robot;
using ibrrt::RobotKind;
using ibrrt::ShapeKind;
using ibrrt::Status;
using ibrrt::World;
using ibrrt::detail::Pcg32;
using ibrrt::test::add_interior_points;
using ibrrt::test::add_shape;
using ibrrt::test::make_twin;
using ibrrt::test::point_box_distance;
using ibrrt::test::point_segment_distance;
using ibrrt::test::ShapeInput;
using ibrrt::test::Twin;
using ibrrt::test::unit_polytope_3d;
using ibrrt::test::Verdict;

template <int Dim>
using Vf = ibrrt::Vec<Dim>;
template <int Dim>
using Mf = ibrrt::Mat<Dim>;
template <int Dim>
using Vd = Eigen::Matrix<double, Dim, 1>;
template <int Dim>
using Md = Eigen::Matrix<double, Dim, Dim>;

constexpr double kBand = 1e-3;  // cases closer than this to touching are not compared
constexpr RobotKind kRobots[] = {RobotKind::point, RobotKind::sphere, RobotKind::box};
constexpr ShapeKind kShapes[] = {ShapeKind::box, ShapeKind::oriented_box, ShapeKind::sphere,
                                 ShapeKind::capsule, ShapeKind::polytope};

const char* name(RobotKind k) {
  switch (k) {
    case RobotKind::point:
      return "point";
    case RobotKind::sphere:
      return "sphere";
    case RobotKind::box:
      return "box";
  }
  return "?";
}

const char* name(ShapeKind k) {
  switch (k) {
    case ShapeKind::box:
      return "box";
    case ShapeKind::oriented_box:
      return "oriented_box";
    case ShapeKind::sphere:
      return "sphere";
    case ShapeKind::capsule:
      return "capsule";
    case ShapeKind::polytope:
      return "polytope";
    case ShapeKind::cylinder:
      return "cylinder";
  }
  return "?";
}

template <int Dim>
Vd<Dim> to_d(const Vf<Dim>& v) {
  return v.template cast<double>();
}

template <int Dim>
std::string str(const Vf<Dim>& v) {
  std::string s = "(";
  char buf[32];
  for (int i = 0; i < Dim; ++i) {
    std::snprintf(buf, sizeof buf, "%s%.9g", i ? ", " : "", static_cast<double>(v[i]));
    s += buf;
  }
  return s + ")";
}

// Storage aligned to kStorageAlignment, from the heap (the test may allocate; lib/ may not).
struct alignas(ibrrt::kStorageAlignment) Block {
  std::byte bytes[ibrrt::kStorageAlignment];
};
struct Buffer {
  explicit Buffer(std::size_t bytes) : blocks(bytes / sizeof(Block) + 1) {}
  void* data() { return blocks.data(); }
  std::size_t size() const { return blocks.size() * sizeof(Block); }
  std::vector<Block> blocks;
};

// ---------------------------------------------------------------------------------------------
// Random inputs

template <int Dim>
Vf<Dim> uniform_vec(Pcg32& rng, float lo, float hi) {
  Vf<Dim> v;
  for (int i = 0; i < Dim; ++i) v[i] = rng.uniform(lo, hi);
  return v;
}

template <int Dim>
Vf<Dim> unit_vec(Pcg32& rng) {
  for (;;) {
    const Vf<Dim> v = uniform_vec<Dim>(rng, -1.0f, 1.0f);
    const float n = v.norm();
    if (n > 0.1f && n <= 1.0f) return v / n;
  }
}

template <int Dim>
Mf<Dim> random_rotation(Pcg32& rng) {
  if constexpr (Dim == 2) {
    const float th = rng.uniform(0.0f, 6.2831853f);
    Mf<2> r;
    r << std::cos(th), -std::sin(th), std::sin(th), std::cos(th);
    return r;
  } else {
    for (;;) {
      const Eigen::Vector4f q = uniform_vec<4>(rng, -1.0f, 1.0f);
      if (q.norm() < 0.2f || q.norm() > 1.0f) continue;
      return Eigen::Quaternionf(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    }
  }
}

template <int Dim>
void random_polytope(Pcg32& rng, float scale, ShapeInput<Dim>& s) {
  const Vf<Dim> c = uniform_vec<Dim>(rng, -0.5f, 0.5f) * scale;
  const Mf<Dim> rot = random_rotation<Dim>(rng);
  if constexpr (Dim == 2) {
    const int k = 3 + static_cast<int>(rng.next_u32() % 5);
    std::vector<float> angle(static_cast<std::size_t>(k));
    for (;;) {  // angles in convex position on an ellipse, not too close together
      for (auto& t : angle) t = rng.uniform(0.0f, 6.2831853f);
      std::sort(angle.begin(), angle.end());
      float gap = angle.front() + 6.2831853f - angle.back();
      for (std::size_t i = 1; i < angle.size(); ++i) gap = std::min(gap, angle[i] - angle[i - 1]);
      if (gap > 0.3f) break;
    }
    const float rx = rng.uniform(0.5f, 1.8f) * scale;
    const float ry = rng.uniform(0.5f, 1.8f) * scale;
    for (int i = 0; i < k; ++i) {
      const float t = angle[static_cast<std::size_t>(i)];
      s.points.push_back(c + rot * Vf<2>(rx * std::cos(t), ry * std::sin(t)));
      s.faces.push_back({i, (i + 1) % k});
    }
  } else {
    Mf<3> m = rot;
    for (int j = 0; j < 3; ++j) m.col(j) *= rng.uniform(0.5f, 1.6f) * scale;
    std::vector<Vf<3>> base;
    unit_polytope_3d(static_cast<int>(rng.next_u32() % 3), base, s.faces);
    for (const auto& p : base) s.points.push_back(c + m * p);
  }
  s.hull_count = static_cast<int>(s.points.size());
  add_interior_points<Dim>(s, static_cast<int>(rng.next_u32() % 4),
                           [&rng] { return rng.uniform(0.0f, 1.0f); });
}

template <int Dim>
ShapeInput<Dim> random_shape(Pcg32& rng, ShapeKind kind, float scale) {
  ShapeInput<Dim> s;
  s.kind = kind;
  switch (kind) {
    case ShapeKind::box:
      s.center = uniform_vec<Dim>(rng, -0.5f, 0.5f) * scale;
      s.full = uniform_vec<Dim>(rng, 0.4f, 3.0f) * scale;
      break;
    case ShapeKind::oriented_box:
      s.center = uniform_vec<Dim>(rng, -0.5f, 0.5f) * scale;
      s.full = uniform_vec<Dim>(rng, 0.4f, 3.0f) * scale;
      s.rotation = random_rotation<Dim>(rng);
      break;
    case ShapeKind::sphere:
      s.center = uniform_vec<Dim>(rng, -0.5f, 0.5f) * scale;
      s.radius = rng.uniform(0.3f, 1.5f) * scale;
      break;
    case ShapeKind::capsule:
      s.a = uniform_vec<Dim>(rng, -1.5f, 1.5f) * scale;
      s.b = uniform_vec<Dim>(rng, -1.5f, 1.5f) * scale;
      s.radius = rng.uniform(0.2f, 1.0f) * scale;
      break;
    case ShapeKind::polytope:
      random_polytope<Dim>(rng, scale, s);
      break;
    case ShapeKind::cylinder:  // 3D only: the cylinder tests below build their own
      break;
  }
  return s;
}

template <int Dim>
void translate(ShapeInput<Dim>& s, const Vf<Dim>& by) {
  s.center += by;
  s.a += by;
  s.b += by;
  for (auto& p : s.points) p += by;
}

template <int Dim>
Robot<Dim> random_robot(Pcg32& rng, RobotKind kind) {
  switch (kind) {
    case RobotKind::point:
      break;
    case RobotKind::sphere:
      return Robot<Dim>::sphere(rng.uniform(0.1f, 0.8f));
    case RobotKind::box:
      return Robot<Dim>::box(uniform_vec<Dim>(rng, 0.2f, 1.5f));
  }
  return Robot<Dim>::point();
}

// ---------------------------------------------------------------------------------------------
// The twin (tests/support/twin.hpp), for one shape

// Clearance evaluations per segment before the twin gives up ("unsure"): more than any segment
// of these scenes needs (its length over band / 2).
constexpr int kMaxMarchSteps = 1'000'000;

template <int Dim>
Verdict classify_state(const Robot<Dim>& robot, const Twin<Dim>& t, const Vf<Dim>& x) {
  return ibrrt::test::classify_state<Dim>(robot, std::vector<Twin<Dim>>{t}, x, kBand);
}

template <int Dim>
Verdict classify_motion(const Robot<Dim>& robot, const Twin<Dim>& t, const Vf<Dim>& a,
                        const Vf<Dim>& b) {
  return ibrrt::test::classify_motion<Dim>(robot, std::vector<Twin<Dim>>{t}, a, b, kBand,
                                           kMaxMarchSteps);
}

// ---------------------------------------------------------------------------------------------
// Every pair against the twin

template <int Dim>
using PairWorld = ibrrt::StaticWorld<Dim, 1, 16>;

template <int Dim>
Aabb<Dim> box_bounds(float half) {
  return {Vf<Dim>::Constant(-half), Vf<Dim>::Constant(half)};
}

struct Tally {
  int compared = 0;
  int robust = 0;
  int mismatches = 0;
  std::string first;
};

template <int Dim>
void check_every_pair(int cases) {
  for (const RobotKind rk : kRobots) {
    for (const ShapeKind sk : kShapes) {
      Pcg32 rng(1234, 100 * static_cast<std::uint64_t>(rk) + static_cast<std::uint64_t>(sk));
      Tally tally;
      std::uint32_t ccd_calls[2] = {0, 0};
      for (int n = 0; n < cases; ++n) {
        const Robot<Dim> robot = random_robot<Dim>(rng, rk);
        const ShapeInput<Dim> shape = random_shape<Dim>(rng, sk, 1.0f);
        const Twin<Dim> twin = make_twin<Dim>(shape);
        PairWorld<Dim> world;
        REQUIRE(world.init(box_bounds<Dim>(10), robot) == Status::ok);
        REQUIRE(add_shape<Dim>(world, shape) == Status::ok);
        REQUIRE(world.finalize() == Status::ok);
        const Vf<Dim> a = uniform_vec<Dim>(rng, -4, 4);
        const float len = n % 8 == 0 ? 0.0f : rng.uniform(0, 5);
        const Vf<Dim> b = a + len * unit_vec<Dim>(rng);
        const Verdict state = classify_state<Dim>(robot, twin, a);
        const Verdict motion = classify_motion<Dim>(robot, twin, a, b);
        tally.compared += 2;
        tally.robust += (state != Verdict::unsure) + (motion != Verdict::unsure);
        for (int force = 0; force < 2; ++force) {
          world.set_force_ccd(force != 0);
          CollisionStats stats;
          const bool got_state = world.state_free(a, &stats);
          const bool got_motion = world.motion_free(a, b, &stats);
          ccd_calls[force] += stats.ccd_calls;
          const bool bad_state = state != Verdict::unsure && got_state != (state == Verdict::free);
          const bool bad_motion =
              motion != Verdict::unsure && got_motion != (motion == Verdict::free);
          if (bad_state || bad_motion) {
            if (tally.mismatches++ == 0) {
              tally.first = std::string(force ? "libccd" : "analytic") + " case " +
                            std::to_string(n) + ": a = " + str<Dim>(a) + " b = " + str<Dim>(b) +
                            " twin state " + name(state) + " motion " + name(motion) +
                            ", world state_free " + std::to_string(got_state) + " motion_free " +
                            std::to_string(got_motion);
            }
          }
        }
      }
      const std::string what =
          std::to_string(Dim) + "D robot " + name(rk) + " vs " + name(sk) + ": " + tally.first;
      INFO(what);
      CHECK(tally.mismatches == 0);
      CHECK(tally.robust >= tally.compared * 9 / 10);  // most cases are decided
      if (ibrrt::detail::has_analytic_path(rk, sk)) {
        CHECK(ccd_calls[0] == 0);  // the fast path really was analytic
      }
      CHECK(ccd_calls[1] > 0);  // and the forced one really went to libccd
    }
  }
}

TEST_CASE("every robot/obstacle pair agrees with the brute-force twin, 2D") {
  check_every_pair<2>(400);
}

TEST_CASE("every robot/obstacle pair agrees with the brute-force twin, 3D") {
  check_every_pair<3>(400);
}

// The narrowphase functions themselves: analytic against libccd, on cases outside the band.
template <int Dim>
void check_analytic_against_ccd(int cases) {
  for (const RobotKind rk : kRobots) {
    for (const ShapeKind sk : kShapes) {
      if (!ibrrt::detail::has_analytic_path(rk, sk)) continue;
      Pcg32 rng(99, 10 * static_cast<std::uint64_t>(rk) + static_cast<std::uint64_t>(sk));
      int decided = 0;
      int disagree = 0;
      int hits = 0;
      std::string first;
      for (int n = 0; n < cases; ++n) {
        const Robot<Dim> robot = random_robot<Dim>(rng, rk);
        const ShapeInput<Dim> shape = random_shape<Dim>(rng, sk, 1.0f);
        PairWorld<Dim> world;
        REQUIRE(world.init(box_bounds<Dim>(10), robot) == Status::ok);
        REQUIRE(add_shape<Dim>(world, shape) == Status::ok);
        REQUIRE(world.finalize() == Status::ok);
        const Vf<Dim> a = uniform_vec<Dim>(rng, -2.5f, 2.5f);
        const Vf<Dim> b = a + rng.uniform(0, 4) * unit_vec<Dim>(rng);
        if (classify_motion<Dim>(robot, make_twin<Dim>(shape), a, b) == Verdict::unsure) continue;
        ++decided;
        const Obstacle<Dim>& o = world.obstacle(0);
        const bool analytic = ibrrt::detail::robot_hits_analytic<Dim>(robot, o, a, b);
        const bool ccd =
            ibrrt::detail::robot_hits_ccd<Dim>(robot, o, world.vertex_pool(), a, b, 100, nullptr);
        hits += analytic;
        if (analytic != ccd && disagree++ == 0) {
          first = "a = " + str<Dim>(a) + " b = " + str<Dim>(b) + " analytic " +
                  std::to_string(analytic) + " libccd " + std::to_string(ccd);
        }
      }
      const std::string what = std::to_string(Dim) + "D robot " + name(rk) + " vs " + name(sk) +
                               ": hits " + std::to_string(hits) + " of " + std::to_string(decided) +
                               "; " + first;
      INFO(what);
      CHECK(disagree == 0);
      CHECK(decided >= cases * 9 / 10);
      CHECK(hits > decided / 20);  // both outcomes are exercised
      CHECK(hits < decided * 19 / 20);
    }
  }
}

TEST_CASE("analytic fast paths agree with libccd outside the margin band") {
  check_analytic_against_ccd<2>(1500);
  check_analytic_against_ccd<3>(1500);
}

// Pieces of the analytic path against the twin's formulas, on their own.
template <class F>
double convex_minimum(F f) {  // ternary search on [0, 1]
  double lo = 0, hi = 1;
  for (int k = 0; k < 200; ++k) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (f(m1) <= f(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  return std::min({f(lo), f(0.0), f(1.0)});
}

template <int Dim>
void check_distances(int cases) {
  Pcg32 rng(7, Dim);
  for (int n = 0; n < cases; ++n) {
    const Vf<Dim> a = uniform_vec<Dim>(rng, -3, 3);
    const Vf<Dim> b = n % 5 == 0 ? a : uniform_vec<Dim>(rng, -3, 3);
    const Vf<Dim> lo = uniform_vec<Dim>(rng, -1, 0);
    const Vf<Dim> hi = lo + uniform_vec<Dim>(rng, 0.1f, 2);
    const Vf<Dim> p = uniform_vec<Dim>(rng, -3, 3);
    // Near-parallel segments are the hard case for the closed form.
    const Vf<Dim> q =
        n % 7 == 0 ? p
        : n % 3 == 0
            ? Vf<Dim>(p + (b - a) * rng.uniform(-2, 2) + uniform_vec<Dim>(rng, -1e-3f, 1e-3f))
            : uniform_vec<Dim>(rng, -3, 3);
    const Vd<Dim> ad = to_d<Dim>(a), bd = to_d<Dim>(b);
    const double box_want = convex_minimum([&](double t) {
      return point_box_distance<Dim>(ad + t * (bd - ad), to_d<Dim>(lo), to_d<Dim>(hi));
    });
    const double seg_want = convex_minimum([&](double t) {
      return point_segment_distance<Dim>(ad + t * (bd - ad), to_d<Dim>(p), to_d<Dim>(q));
    });
    const double box_got =
        std::sqrt(static_cast<double>(ibrrt::detail::segment_box_distance_sq<Dim>(a, b, lo, hi)));
    const double seg_got =
        std::sqrt(static_cast<double>(ibrrt::detail::segment_segment_distance_sq<Dim>(a, b, p, q)));
    INFO("case ", n);
    CHECK(std::fabs(box_got - box_want) <= 1e-5);
    CHECK(std::fabs(seg_got - seg_want) <= 1e-5);
  }
}

TEST_CASE("segment-box and segment-segment distances match an independent minimisation") {
  check_distances<2>(1500);
  check_distances<3>(1500);
}

// ---------------------------------------------------------------------------------------------
// Closed semantics

// The posts of 2D-Cluttered (A): (0,-65; 3,10) and (0,-75; 3,10) share the edge y = -70.
template <int Dim>
void add_cluttered_a(World<Dim>& w) {
  const float boxes[11][4] = {{31, -67.5f, 2, 27}, {10, -80, 43, 2}, {10, -55, 43, 2},
                              {20, -65, 3, 10},    {20, -75, 3, 10}, {10, -60, 3, 10},
                              {10, -70, 3, 10},    {0, -65, 3, 10},  {0, -75, 3, 10},
                              {-10, -60, 3, 10},   {-10, -70, 3, 10}};
  for (const auto& box : boxes) {
    Vf<Dim> c = Vf<Dim>::Zero();
    Vf<Dim> size = Vf<Dim>::Constant(10);
    c[0] = box[0];
    c[1] = box[1];
    size[0] = box[2];
    size[1] = box[3];
    REQUIRE(w.add_box(c, size) == Status::ok);
  }
}

TEST_CASE("closed obstacles: seams, faces and corners collide, 1e-3 away does not") {
  for (const RobotKind rk : kRobots) {
    // Each robot reaches 1 from its centre in x (sphere radius 1, box 2 x 2).
    const Robot<2> robot = rk == RobotKind::point    ? Robot<2>::point()
                           : rk == RobotKind::sphere ? Robot<2>::sphere(1)
                                                     : Robot<2>::box(Vf<2>(2, 2));
    const float reach = rk == RobotKind::point ? 0.0f : 1.0f;
    ibrrt::StaticWorld<2, 16> w;
    REQUIRE(w.init(box_bounds<2>(100), robot) == Status::ok);
    add_cluttered_a<2>(w);
    REQUIRE(w.finalize() == Status::ok);
    for (int force = 0; force < 2; ++force) {
      w.set_force_ccd(force != 0);
      const std::string what =
          std::string("robot ") + name(rk) + (force ? " (libccd)" : " (analytic)");
      INFO(what);
      // The seam between the two posts, and the shared edge itself.
      CHECK_FALSE(w.state_free(Vf<2>(0, -70)));
      CHECK_FALSE(w.motion_free(Vf<2>(-5, -70), Vf<2>(5, -70)));
      CHECK_FALSE(w.motion_free(Vf<2>(-1.5f, -70), Vf<2>(1.5f, -70)));
      // Along the posts' right faces (x = 1.5), across the seam: touching is a collision.
      CHECK_FALSE(w.motion_free(Vf<2>(1.5f + reach, -79), Vf<2>(1.5f + reach, -61)));
      CHECK_FALSE(w.motion_free(Vf<2>(1.5f + reach, -66), Vf<2>(1.5f + reach, -74)));
      CHECK(w.motion_free(Vf<2>(1.501f + reach, -69), Vf<2>(1.501f + reach, -61)));
      // Ending on the face / ending 1e-3 short of it.
      CHECK_FALSE(w.motion_free(Vf<2>(5, -65), Vf<2>(1.5f + reach, -65)));
      CHECK(w.motion_free(Vf<2>(5, -65), Vf<2>(1.501f + reach, -65)));
      CHECK_FALSE(w.state_free(Vf<2>(1.5f + reach, -65)));
      CHECK(w.state_free(Vf<2>(1.501f + reach, -65)));
    }
  }
  // A point grazing only the corner (1.5, -60) of the upper post.
  ibrrt::StaticWorld<2, 16> w;
  REQUIRE(w.init(box_bounds<2>(100), Robot<2>::point()) == Status::ok);
  add_cluttered_a<2>(w);
  REQUIRE(w.finalize() == Status::ok);
  CHECK_FALSE(w.motion_free(Vf<2>(0.5f, -59), Vf<2>(2.5f, -61)));
  CHECK(w.motion_free(Vf<2>(0.5f, -58.99f), Vf<2>(2.5f, -60.99f)));
}

TEST_CASE("closed obstacles in 3D and for round shapes") {
  for (const RobotKind rk : kRobots) {
    const Robot<3> robot = rk == RobotKind::point    ? Robot<3>::point()
                           : rk == RobotKind::sphere ? Robot<3>::sphere(1)
                                                     : Robot<3>::box(Vf<3>(2, 2, 2));
    const float reach = rk == RobotKind::point ? 0.0f : 1.0f;
    ibrrt::StaticWorld<3, 8> w;
    REQUIRE(w.init(box_bounds<3>(20), robot) == Status::ok);
    // Two cubes sharing the face x = 0, a sphere and a capsule well apart.
    REQUIRE(w.add_box(Vf<3>(-1, 0, 0), Vf<3>(2, 2, 2)) == Status::ok);
    REQUIRE(w.add_box(Vf<3>(1, 0, 0), Vf<3>(2, 2, 2)) == Status::ok);
    REQUIRE(w.add_sphere(Vf<3>(0, 10, 0), 2) == Status::ok);
    REQUIRE(w.add_capsule(Vf<3>(-3, -10, 0), Vf<3>(3, -10, 0), 1) == Status::ok);
    REQUIRE(w.finalize() == Status::ok);
    for (int force = 0; force < 2; ++force) {
      w.set_force_ccd(force != 0);
      const std::string what =
          std::string("robot ") + name(rk) + (force ? " (libccd)" : " (analytic)");
      INFO(what);
      const float top = 1 + reach;  // the robot's centre when it rests on the face z = 1
      CHECK_FALSE(w.motion_free(Vf<3>(-1.5f, 0, top), Vf<3>(1.5f, 0, top)));  // across the seam
      CHECK_FALSE(w.motion_free(Vf<3>(0, -0.5f, top), Vf<3>(0, 0.5f, top)));  // along it
      CHECK(w.motion_free(Vf<3>(-1.5f, 0, top + 1e-3f), Vf<3>(1.5f, 0, top + 1e-3f)));
      // Tangent to the sphere (centre (0, 10, 0), radius 2) and to the capsule (radius 1): for a
      // box robot the tangent point is its bottom face's centre, so the reach is the same.
      CHECK_FALSE(w.motion_free(Vf<3>(-4, 10, 2 + reach), Vf<3>(4, 10, 2 + reach)));
      CHECK(w.motion_free(Vf<3>(-4, 10, 2.001f + reach), Vf<3>(4, 10, 2.001f + reach)));
      CHECK_FALSE(w.motion_free(Vf<3>(-6, -10, 1 + reach), Vf<3>(6, -10, 1 + reach)));
      CHECK(w.motion_free(Vf<3>(-6, -10, 1.001f + reach), Vf<3>(6, -10, 1.001f + reach)));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The broadphase against a loop over every obstacle

template <int Dim>
void check_bvh(int obstacles, float half, int queries) {
  const std::int32_t max_vertices = obstacles * 16;
  for (const RobotKind rk : kRobots) {
    Pcg32 rng(2024, static_cast<std::uint64_t>(rk));
    const Robot<Dim> robot = random_robot<Dim>(rng, rk);
    Buffer buffer(World<Dim>::bytes_required(obstacles, max_vertices));
    World<Dim> w;
    REQUIRE(w.init(box_bounds<Dim>(half), robot, buffer.data(), buffer.size(), obstacles,
                   max_vertices) == Status::ok);
    for (int n = 0; n < obstacles; ++n) {
      const std::uint32_t pick = rng.next_u32() % 10;
      const ShapeKind kind = pick < 5 ? ShapeKind::box : kShapes[pick - 5];
      ShapeInput<Dim> s = random_shape<Dim>(rng, kind, rng.uniform(0.3f, 1.0f));
      translate<Dim>(s, uniform_vec<Dim>(rng, -half, half));
      REQUIRE(add_shape<Dim>(w, s) == Status::ok);
    }
    REQUIRE(w.finalize() == Status::ok);
    int mismatches = 0;
    int free_count = 0;
    std::uint64_t visited = 0;
    std::string first;
    for (int q = 0; q < queries; ++q) {
      const bool forced = q % 5 == 4;
      w.set_force_ccd(forced);
      ibrrt::detail::NarrowphaseOptions options;
      options.force_ccd = forced;
      const Vf<Dim> a = uniform_vec<Dim>(rng, -half, half);
      const float len = q % 10 == 0 ? 0.0f : rng.uniform(0, half / 4);
      const Vf<Dim> b = (a + len * unit_vec<Dim>(rng))
                            .cwiseMax(Vf<Dim>::Constant(-half))
                            .cwiseMin(Vf<Dim>::Constant(half));
      CollisionStats stats;
      const bool got = w.motion_free(a, b, &stats);
      const bool want = ibrrt::detail::motion_free_brute_force<Dim>(w, a, b, options);
      visited += stats.broadphase_nodes;
      free_count += want;
      if (got != want && mismatches++ == 0) {
        first = "a = " + str<Dim>(a) + " b = " + str<Dim>(b) + " bvh " + std::to_string(got);
      }
      if (len == 0.0f) CHECK(w.state_free(a) == want);
    }
    const std::string what = std::to_string(Dim) + "D robot " + name(rk) + ": " + first;
    INFO(what);
    CHECK(mismatches == 0);
    CHECK(free_count > queries / 10);  // both outcomes are exercised
    CHECK(free_count < queries * 9 / 10);
    // The tree prunes: far fewer nodes than the 2n - 1 of the whole tree per query.
    CHECK(visited <
          static_cast<std::uint64_t>(queries) * static_cast<std::uint64_t>(obstacles) / 8);
    char line[160];
    std::snprintf(line, sizeof line,
                  "%dD, %d obstacles, robot %s: %.1f nodes per query, %.1f%% free", Dim, obstacles,
                  name(rk), static_cast<double>(visited) / queries, 100.0 * free_count / queries);
    // As a pointer: doctest would stringify a char array by its full size, uninitialised tail
    // included (valgrind memcheck, scripts/valgrind.sh).
    MESSAGE(static_cast<const char*>(line));
  }
}

// World::motion_clear(a, b, m) is motion_free for the robot grown by m (a point becomes a ball
// of radius m, a ball's radius and a box's half extents grow by m): on a second world holding the
// same obstacles with that robot, through the tree and by the brute-force loop, for every
// obstacle kind. (The path optimiser's test; test_path_opt.cpp holds it to a distance.)
template <int Dim>
void check_motion_clear(int obstacles, float half, int queries) {
  const std::int32_t max_vertices = obstacles * 16;
  for (const RobotKind rk : kRobots) {
    int clear = 0, narrower = 0, asked = 0;
    for (const float m : {1e-3f, 0.05f, 0.7f}) {
      Pcg32 rng(77, static_cast<std::uint64_t>(rk));
      const Robot<Dim> robot = random_robot<Dim>(rng, rk);
      Robot<Dim> grown = rk == RobotKind::point ? Robot<Dim>::sphere(m) : robot;
      if (rk == RobotKind::sphere) grown.radius = robot.radius + m;
      if (rk == RobotKind::box) grown.half_extents = robot.half_extents + Vf<Dim>::Constant(m);
      Buffer buffer(World<Dim>::bytes_required(obstacles, max_vertices));
      Buffer grown_buffer(World<Dim>::bytes_required(obstacles, max_vertices));
      World<Dim> w, g;
      REQUIRE(w.init(box_bounds<Dim>(half), robot, buffer.data(), buffer.size(), obstacles,
                     max_vertices) == Status::ok);
      REQUIRE(g.init(box_bounds<Dim>(half), grown, grown_buffer.data(), grown_buffer.size(),
                     obstacles, max_vertices) == Status::ok);
      for (int n = 0; n < obstacles; ++n) {
        const std::uint32_t pick = rng.next_u32() % 10;
        const ShapeKind kind = pick < 5 ? ShapeKind::box : kShapes[pick - 5];
        ShapeInput<Dim> s = random_shape<Dim>(rng, kind, rng.uniform(0.3f, 1.0f));
        translate<Dim>(s, uniform_vec<Dim>(rng, -half, half));
        REQUIRE(add_shape<Dim>(w, s) == Status::ok);
        REQUIRE(add_shape<Dim>(g, s) == Status::ok);
      }
      REQUIRE(w.finalize() == Status::ok);
      REQUIRE(g.finalize() == Status::ok);
      int mismatches = 0;
      std::string first;
      for (int q = 0; q < queries; ++q) {
        const Vf<Dim> a = uniform_vec<Dim>(rng, -half, half);
        const float len = q % 10 == 0 ? 0.0f : rng.uniform(0, half / 4);
        const Vf<Dim> b = (a + len * unit_vec<Dim>(rng))
                              .cwiseMax(Vf<Dim>::Constant(-half))
                              .cwiseMin(Vf<Dim>::Constant(half));
        const bool got = w.motion_clear(a, b, m);
        const bool want = ibrrt::detail::motion_free_brute_force<Dim>(g, a, b, {});
        clear += want;
        ++asked;
        narrower += w.motion_free(a, b) && !got;  // free, but not by the margin
        if (got != want || g.motion_free(a, b) != want) {
          if (mismatches++ == 0) {
            first = "a = " + str<Dim>(a) + " b = " + str<Dim>(b) + " clear " + std::to_string(got);
          }
        }
        CHECK((!got || w.motion_free(a, b)));  // clear implies free
        CHECK(w.motion_clear(a, b, 0) == w.motion_free(a, b));
      }
      const std::string what = std::to_string(Dim) + "D robot " + name(rk) + " margin " +
                               std::to_string(m) + ": " + first;
      INFO(what);
      CHECK(mismatches == 0);
    }
    const std::string who = std::to_string(Dim) + "D robot " + name(rk);
    INFO(who);
    CHECK(clear > asked / 10);  // both outcomes are exercised
    CHECK(clear < asked * 9 / 10);
    CHECK(narrower > asked / 100);  // and the margin is what decided some queries
  }
}

TEST_CASE("motion_clear is motion_free of the grown robot, for every obstacle kind") {
  check_motion_clear<2>(400, 40, 2000);
  check_motion_clear<3>(800, 10, 2000);
}

TEST_CASE("BVH answers exactly like a brute-force loop over thousands of obstacles") {
  check_bvh<2>(3000, 100, 600);
  check_bvh<3>(3000, 25, 600);
}

// Segments that end exactly on a (robot-grown) box face: touching, so a collision. The inner
// nodes' slab test uses reciprocals, which round t = 1 up to 1 + ulp for some end points; the
// nodes' padding must absorb that.
template <int Dim>
void check_touching_end_points(const Robot<Dim>& robot) {
  constexpr int kBoxes = 200;
  ibrrt::StaticWorld<Dim, kBoxes> w;
  REQUIRE(w.init(box_bounds<Dim>(50), robot) == Status::ok);
  Pcg32 rng(31, static_cast<std::uint64_t>(robot.kind));
  for (int i = 0; i < kBoxes; ++i) {
    REQUIRE(w.add_box(uniform_vec<Dim>(rng, -40, 40), uniform_vec<Dim>(rng, 0.5f, 6)) ==
            Status::ok);
  }
  REQUIRE(w.finalize() == Status::ok);
  const Vf<Dim> half = ibrrt::detail::robot_half_extents(robot);
  int missed = 0;
  int disagree = 0;
  int grazing_hits = 0;
  for (int q = 0; q < 20000; ++q) {
    const Obstacle<Dim>& o = w.obstacle(static_cast<std::int32_t>(rng.next_u32() % kBoxes));
    const Vf<Dim> lo = o.aabb.lo - half;
    const Vf<Dim> hi = o.aabb.hi + half;
    const int axis = static_cast<int>(rng.next_u32() % Dim);
    const bool upper = rng.next_u32() % 2 != 0;
    Vf<Dim> b;
    for (int i = 0; i < Dim; ++i) b[i] = rng.uniform(lo[i], hi[i]);
    b[axis] = upper ? hi[axis] : lo[axis];
    Vf<Dim> a = b + rng.uniform(0.1f, 30) * unit_vec<Dim>(rng);
    a[axis] = upper ? std::max(a[axis], b[axis]) : std::min(a[axis], b[axis]);
    a = a.cwiseMax(Vf<Dim>::Constant(-50)).cwiseMin(Vf<Dim>::Constant(50));
    missed += w.motion_free(a, b);
    missed += w.motion_free(b, a);
    // Grazing a corner: decided by rounding, but the tree must decide it as the loop does.
    Vf<Dim> corner;
    Vf<Dim> d;
    for (int i = 0; i < Dim; ++i) {
      const bool up = rng.next_u32() % 2 != 0;
      corner[i] = up ? hi[i] : lo[i];
      d[i] = (up ? 1.0f : -1.0f) * rng.uniform(0.5f, 20);
    }
    d[axis] = -d[axis];  // in along one axis, out along the others: touches the corner only
    const float s = rng.uniform(0.1f, 0.9f);
    const Vf<Dim> from =
        (corner - s * d).cwiseMax(Vf<Dim>::Constant(-50)).cwiseMin(Vf<Dim>::Constant(50));
    const Vf<Dim> to =
        (corner + (1 - s) * d).cwiseMax(Vf<Dim>::Constant(-50)).cwiseMin(Vf<Dim>::Constant(50));
    const bool want = ibrrt::detail::motion_free_brute_force<Dim>(w, from, to, {});
    disagree += w.motion_free(from, to) != want;
    grazing_hits += !want;
  }
  CHECK(missed == 0);
  CHECK(disagree == 0);
  MESSAGE(grazing_hits, " of 20000 corner-grazing segments hit");
}

TEST_CASE("segments ending exactly on a face collide through the broadphase") {
  check_touching_end_points<2>(Robot<2>::point());
  check_touching_end_points<2>(Robot<2>::box(Vf<2>(1.5f, 0.75f)));
  check_touching_end_points<3>(Robot<3>::point());
  check_touching_end_points<3>(Robot<3>::box(Vf<3>(1.5f, 0.75f, 3)));
}

TEST_CASE("BVH of one, two and three obstacles, and of none") {
  for (int count = 0; count <= 3; ++count) {
    ibrrt::StaticWorld<2, 3> w;
    REQUIRE(w.init(box_bounds<2>(10), Robot<2>::point()) == Status::ok);
    for (int i = 0; i < count; ++i) {
      REQUIRE(w.add_box(Vf<2>(static_cast<float>(3 * i - 3), 0), Vf<2>(1, 1)) == Status::ok);
    }
    REQUIRE(w.finalize() == Status::ok);
    CHECK(w.motion_free(Vf<2>(-9, 5), Vf<2>(9, 5)));
    CHECK(w.motion_free(Vf<2>(-9, 0), Vf<2>(9, 0)) == (count == 0));
    for (int i = 0; i < count; ++i)
      CHECK_FALSE(w.state_free(Vf<2>(static_cast<float>(3 * i - 3), 0.5f)));
  }
}

// ---------------------------------------------------------------------------------------------
// Bounds, stats, libccd's iteration cap

TEST_CASE("bounds constrain the reference point, closed") {
  ibrrt::StaticWorld<2, 1> w;
  REQUIRE(w.init(box_bounds<2>(10), Robot<2>::sphere(3)) == Status::ok);
  REQUIRE(w.finalize() == Status::ok);
  CHECK(w.in_bounds(Vf<2>(10, -10)));
  CHECK_FALSE(w.in_bounds(Vf<2>(10.001f, 0)));
  CHECK_FALSE(w.in_bounds(Vf<2>(std::nanf(""), 0)));
  CHECK(w.state_free(Vf<2>(10, 10)));  // the robot sticks out of the bounds: allowed
  CHECK(w.motion_free(Vf<2>(-10, -10), Vf<2>(10, 10)));
  CHECK_FALSE(w.motion_free(Vf<2>(0, 0), Vf<2>(11, 0)));
  CHECK_FALSE(w.motion_free(Vf<2>(0, 0), Vf<2>(0, std::numeric_limits<float>::infinity())));
  CHECK(w.bounds_measure() == doctest::Approx(400));
}

TEST_CASE("stats count queries, broadphase nodes, narrowphase tests and libccd calls") {
  ibrrt::StaticWorld<3, 4, 8> w;
  REQUIRE(w.init(box_bounds<3>(10), Robot<3>::point()) == Status::ok);
  REQUIRE(w.add_box(Vf<3>(0, 0, 0), Vf<3>(1, 1, 1)) == Status::ok);
  const Vf<3> tetra[4] = {Vf<3>(4, 0, 0), Vf<3>(5, 0, 0), Vf<3>(4, 1, 0), Vf<3>(4, 0, 1)};
  REQUIRE(w.add_polytope(tetra, 4) == Status::ok);
  REQUIRE(w.finalize() == Status::ok);
  CollisionStats stats;
  CHECK_FALSE(w.motion_free(Vf<3>(-3, 0, 0), Vf<3>(3, 0, 0), &stats));  // hits the box
  CHECK(stats.queries == 1);
  CHECK(stats.broadphase_nodes >= 2);
  CHECK(stats.narrowphase >= 1);
  CHECK(stats.ccd_calls == 0);
  CHECK_FALSE(w.state_free(Vf<3>(4.2f, 0.2f, 0.2f), &stats));  // inside the tetrahedron
  CHECK(stats.queries == 2);
  CHECK(stats.ccd_calls == 1);
  CHECK(w.state_free(Vf<3>(4.6f, 0.6f, 0.6f), &stats));  // in its box, outside the hull
  CHECK(stats.ccd_calls == 2);
  CHECK(w.state_free(Vf<3>(-8, 8, 8), &stats));  // far from everything: no narrowphase
  CHECK(stats.ccd_calls == 2);
  CHECK(stats.queries == 4);
}

TEST_CASE("libccd-decided obstacles are grown by kContactMargin, through the tree too") {
  // The triangle's left edge is x = 0, which is also its bounding box's face: a segment just
  // outside that box but within the margin must reach libccd.
  ibrrt::StaticWorld<2, 2, 8> w;
  REQUIRE(w.init(box_bounds<2>(10), Robot<2>::point()) == Status::ok);
  const Vf<2> tri[3] = {Vf<2>(0, 0), Vf<2>(2, 0), Vf<2>(0, 2)};
  REQUIRE(w.add_polytope(tri, 3) == Status::ok);
  REQUIRE(w.add_box(Vf<2>(6, 6), Vf<2>(1, 1)) == Status::ok);  // so that the root is inner
  REQUIRE(w.finalize() == Status::ok);
  const float within = -0.5f * World<2>::kContactMargin;
  const float beyond = -3.0f * World<2>::kContactMargin;
  CHECK_FALSE(w.motion_free(Vf<2>(within, -1), Vf<2>(within, 3)));
  CHECK_FALSE(
      ibrrt::detail::motion_free_brute_force<2>(w, Vf<2>(within, -1), Vf<2>(within, 3), {}));
  CHECK_FALSE(w.state_free(Vf<2>(within, 1)));
  CHECK(w.motion_free(Vf<2>(beyond, -1), Vf<2>(beyond, 3)));
  CHECK(w.state_free(Vf<2>(beyond, 1)));
}

TEST_CASE("a libccd test that exhausts its iteration cap reports a collision") {
  ibrrt::StaticWorld<2, 1, 8> w;
  REQUIRE(w.init(box_bounds<2>(10), Robot<2>::point()) == Status::ok);
  const Vf<2> tri[3] = {Vf<2>(0, 0), Vf<2>(2, 0), Vf<2>(0, 2)};
  REQUIRE(w.add_polytope(tri, 3) == Status::ok);
  REQUIRE(w.finalize() == Status::ok);
  CHECK(w.ccd_max_iterations() == 100);
  const Vf<2> x(1.5f, 1.5f);  // in the triangle's box, outside the triangle
  CHECK(w.state_free(x));
  // The World takes caps >= 1 before finalize() only (tests/test_misuse.cpp); the narrowphase
  // itself shows the rule with a cap of 0, which no libccd test survives.
  ibrrt::detail::NarrowphaseOptions options;
  options.ccd_max_iterations = 0;
  CHECK_FALSE(ibrrt::detail::motion_free_brute_force<2>(w, x, x, options));
  options.ccd_max_iterations = 100;
  CHECK(ibrrt::detail::motion_free_brute_force<2>(w, x, x, options));
}

// fuzz/corpus/motion/regress-ccd-gjk-line-exit: the origin of the Minkowski difference lay
// 1.6e-8 from the line through GJK's first two support points, libccd's doSimplex2 found the
// next direction too short and __ccdGJK said "not found", for a motion ending deep in the box.
// "Not found" now counts only with a separating direction.
TEST_CASE("libccd's give-up exit is not taken for a separation") {
  const Robot<3> robot = Robot<3>::sphere(0.0769131184f);
  static Obstacle<3> o;  // (static: GCC 12 at -O1 warns a local one may be used uninitialised)
  o.kind = ShapeKind::box;
  o.center = Vf<3>(0.84424448f, 0.84424448f, 0.84424448f);
  o.half_extents = Vf<3>(0.723638117f, 0.723638117f, 0.216518357f) / 2.0f;
  o.aabb = {o.center - o.half_extents, o.center + o.half_extents};
  const Vf<3> a(1.20606351f, 1.20606351f, 1.20606351f);
  const Vf<3> b(0.482425421f, 0.482425421f, 0.735985279f);  // the box's lower corner
  CHECK(ibrrt::detail::robot_hits_analytic<3>(robot, o, a, b));
  CHECK(ibrrt::detail::robot_hits_ccd<3>(robot, o, nullptr, a, b, 100, nullptr));
  CHECK(ibrrt::detail::robot_hits_ccd<3>(robot, o, nullptr, b, a, 100, nullptr));
  // Beside the box's vertical edge, 0.022 clear of it (the bounding boxes overlap, so GJK runs):
  // libccd still proves the separation.
  const Vf<3> p(1.276f, 1.276f, 0.6f), q(1.276f, 1.276f, 1.0f);
  CHECK_FALSE(ibrrt::detail::robot_hits_ccd<3>(robot, o, nullptr, p, q, 100, nullptr));
}

// fuzz/corpus/scene/regress-scene-capsule-huge-*, regress-scene-ccd-huge-*: obstacles with one end
// 1e10 to 1e25 units out, against motions in a world 100 units across.
TEST_CASE("obstacles reaching far out are decided at the scale of the motion") {
  ibrrt::StaticWorld<2, 2, 8> w;
  REQUIRE(w.init({Vf<2>(0, 0), Vf<2>(100, 100)}, Robot<2>::point()) == Status::ok);
  // |q1 - q0|^2 overflows a float: the point on the axis was reported free.
  REQUIRE(w.add_capsule(Vf<2>(51, 8e25f), Vf<2>(91, 65), 90) == Status::ok);
  // The closest point from the far end was thousands of units off: a hit 500 units away.
  REQUIRE(w.add_capsule(Vf<2>(5.8e10f, 1), Vf<2>(521, 65), 90) == Status::ok);
  REQUIRE(w.finalize() == Status::ok);
  for (int force = 0; force < 2; ++force) {
    w.set_force_ccd(force != 0);
    ibrrt::detail::NarrowphaseOptions options;
    options.force_ccd = force != 0;
    CHECK_FALSE(w.state_free(Vf<2>(91, 85)));
    CHECK_FALSE(
        ibrrt::detail::motion_free_brute_force<2>(w, Vf<2>(91, 85), Vf<2>(91, 85), options));
    CHECK(w.state_free(Vf<2>(2, 5)));
    CHECK(ibrrt::detail::motion_free_brute_force<2>(w, Vf<2>(2, 5), Vf<2>(2, 5), options));
  }
  // libccd, scaled by the tetrahedron's 2.2e25 extent, could not see the motion pass 0.125 clear
  // of it; the motion misses its bounding box.
  const Vf<3> pts[4] = {Vf<3>(3, 3, 1), Vf<3>(5, 3, 1), Vf<3>(3, 0, 0), Vf<3>(2.2e25f, 7, 1)};
  ibrrt::StaticWorld<3, 1, 4> v;
  REQUIRE(v.init({Vf<3>(-10, -10, -10), Vf<3>(12, 10, 125)}, Robot<3>::point()) == Status::ok);
  REQUIRE(v.add_polytope(pts, 4) == Status::ok);
  REQUIRE(v.finalize() == Status::ok);
  CHECK_FALSE(ibrrt::detail::robot_hits_ccd<3>(Robot<3>::point(), v.obstacle(0), v.vertex_pool(),
                                               Vf<3>(-4, -8, -4), Vf<3>(7, 8, 4), 100, nullptr));
}

// fuzz_planner (regress-motion-direction-2): a path whose edge IB-RRT* had accepted from one end
// failed the check from the other. The segment ends 1.3e-9 from a box 2.6e-9 across, 500 units
// away, where the two directions' slab tests round apart. motion_free now sweeps from the
// lexicographically smaller end, so both directions are one test.
TEST_CASE("motion_free(a, b) == motion_free(b, a): a segment grazing a tiny box") {
  ibrrt::StaticWorld<3, 3, 8> w;
  REQUIRE(w.init({Vf<3>(-10111.9043f, -3327.80078f, -10057.9033f),
                  Vf<3>(2.5784852e-09f, 2.5784852e-09f, 2.5784852e-09f)},
                 Robot<3>::point()) == Status::ok);
  REQUIRE(w.add_box(Vf<3>(-2.62645506e-29f, 2.58755817e-09f, 2.5784852e-09f),
                    Vf<3>::Constant(2 * 1.2892426e-09f)) == Status::ok);
  const Vf<3> a(-7415.39648f, -2440.38721f, -7375.7959f),
      b(-7671.66064f, -2696.65112f, -7632.06006f);
  REQUIRE(w.add_capsule(a, b, 785.06665f) == Status::ok);
  REQUIRE(w.add_capsule(a, b, 2.85605584e-09f) == Status::ok);
  REQUIRE(w.finalize() == Status::ok);
  const Vf<3> p(-0x1.f5318p+8f, -0x1.128a2p+7f, -0x1.1a324p+9f);
  const Vf<3> q = Vf<3>::Constant(0x1.626262p-29f);
  CHECK(w.motion_free(p, q) == w.motion_free(q, p));
}

// ---------------------------------------------------------------------------------------------
// Bad input

template <int Dim>
void check_bad_init() {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::size_t bytes = World<Dim>::bytes_required(4, 16);
  Buffer buffer(bytes + 64);
  auto* base = static_cast<std::byte*>(buffer.data());
  World<Dim> w;
  const Aabb<Dim> good = box_bounds<Dim>(10);
  auto init = [&](const Aabb<Dim>& bounds, const Robot<Dim>& robot, void* storage, std::size_t size,
                  std::int32_t obstacles, std::int32_t vertices) {
    return w.init(bounds, robot, storage, size, obstacles, vertices);
  };
  // Before any init.
  CHECK_FALSE(w.initialized());
  CHECK(w.add_box(Vf<Dim>::Zero(), Vf<Dim>::Ones()) == Status::not_initialized);
  CHECK(w.finalize() == Status::not_initialized);
  CHECK_FALSE(w.in_bounds(Vf<Dim>::Zero()));

  REQUIRE(init(good, Robot<Dim>::sphere(0.5f), base, bytes, 4, 16) == Status::ok);
  REQUIRE(w.add_box(Vf<Dim>::Zero(), Vf<Dim>::Ones()) == Status::ok);
  auto unchanged = [&] {
    CHECK(w.initialized());
    CHECK_FALSE(w.finalized());
    CHECK(w.obstacle_count() == 1);
    CHECK(w.max_obstacles() == 4);
    CHECK(w.robot().kind == RobotKind::sphere);
    CHECK(w.bounds().hi[0] == 10.0f);
  };

  Aabb<Dim> bad = good;
  bad.lo[0] = nan;
  CHECK(init(bad, Robot<Dim>::point(), base, bytes, 4, 16) == Status::invalid_argument);
  bad = good;
  bad.hi[Dim - 1] = inf;
  CHECK(init(bad, Robot<Dim>::point(), base, bytes, 4, 16) == Status::invalid_argument);
  bad = good;
  bad.hi[0] = bad.lo[0];  // empty
  CHECK(init(bad, Robot<Dim>::point(), base, bytes, 4, 16) == Status::invalid_argument);
  bad = good;
  std::swap(bad.lo[1], bad.hi[1]);
  CHECK(init(bad, Robot<Dim>::point(), base, bytes, 4, 16) == Status::invalid_argument);
  unchanged();

  const Robot<Dim> bad_robots[] = {Robot<Dim>::sphere(0),
                                   Robot<Dim>::sphere(-1),
                                   Robot<Dim>::sphere(nan),
                                   Robot<Dim>::sphere(inf),
                                   Robot<Dim>::box(Vf<Dim>::Zero()),
                                   Robot<Dim>::box(-Vf<Dim>::Ones()),
                                   Robot<Dim>::box(Vf<Dim>::Constant(inf))};
  for (const auto& robot : bad_robots) {
    CHECK(init(good, robot, base, bytes, 4, 16) == Status::invalid_argument);
  }
  Robot<Dim> odd = Robot<Dim>::box(Vf<Dim>::Ones());
  odd.half_extents[0] = 0;
  CHECK(init(good, odd, base, bytes, 4, 16) == Status::invalid_argument);
  odd = Robot<Dim>::point();
  odd.radius = nan;
  CHECK(init(good, odd, base, bytes, 4, 16) == Status::invalid_argument);
  odd = Robot<Dim>::point();
  odd.kind = static_cast<RobotKind>(7);
  CHECK(init(good, odd, base, bytes, 4, 16) == Status::invalid_argument);
  unchanged();

  CHECK(init(good, Robot<Dim>::point(), nullptr, bytes, 4, 16) == Status::storage_too_small);
  CHECK(init(good, Robot<Dim>::point(), base, bytes - 1, 4, 16) == Status::storage_too_small);
  CHECK(init(good, Robot<Dim>::point(), base, 0, 4, 16) == Status::storage_too_small);
  CHECK(init(good, Robot<Dim>::point(), base + 4, bytes, 4, 16) == Status::storage_misaligned);
  CHECK(init(good, Robot<Dim>::point(), base + 8, bytes, 4, 16) == Status::storage_misaligned);
  CHECK(init(good, Robot<Dim>::point(), base, bytes, -1, 16) == Status::invalid_argument);
  CHECK(init(good, Robot<Dim>::point(), base, bytes, 4, -1) == Status::invalid_argument);
  CHECK(World<Dim>::bytes_required(-1, 0) == 0);
  CHECK(World<Dim>::bytes_required(0, -1) == 0);
  CHECK(init(good, Robot<Dim>::point(), base, bytes, std::numeric_limits<std::int32_t>::max(), 0) !=
        Status::ok);
  unchanged();

  // A world without obstacles needs no storage at all.
  World<Dim> empty;
  CHECK(World<Dim>::bytes_required(0, 0) == 0);
  REQUIRE(empty.init(good, Robot<Dim>::point(), nullptr, 0, 0, 0) == Status::ok);
  CHECK(empty.add_box(Vf<Dim>::Zero(), Vf<Dim>::Ones()) == Status::capacity_exceeded);
  REQUIRE(empty.finalize() == Status::ok);
  CHECK(empty.motion_free(Vf<Dim>::Constant(-10), Vf<Dim>::Constant(10)));

  // A failed init leaves a finalized world finalized and answering as before.
  REQUIRE(w.finalize() == Status::ok);
  CHECK_FALSE(w.state_free(Vf<Dim>::Zero()));
  CHECK(init(bad, Robot<Dim>::point(), base, bytes, 4, 16) == Status::invalid_argument);
  CHECK(w.finalized());
  CHECK_FALSE(w.state_free(Vf<Dim>::Zero()));
  CHECK(w.state_free(Vf<Dim>::Constant(5)));
}

TEST_CASE("bad init input gets its status and leaves the world unchanged") {
  check_bad_init<2>();
  check_bad_init<3>();
}

template <int Dim>
void check_bad_add() {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  using W = ibrrt::StaticWorld<Dim, 3, 2 * (Dim + 1)>;
  W w;
  REQUIRE(w.init(box_bounds<Dim>(10), Robot<Dim>::point()) == Status::ok);
  const Vf<Dim> zero = Vf<Dim>::Zero();
  const Vf<Dim> one = Vf<Dim>::Ones();
  Vf<Dim> with_nan = zero;
  with_nan[Dim - 1] = nan;
  Vf<Dim> with_inf = zero;
  with_inf[0] = inf;
  Vf<Dim> flat = one;
  flat[0] = 0;

  CHECK(w.add_box(with_nan, one) == Status::invalid_argument);
  CHECK(w.add_box(with_inf, one) == Status::invalid_argument);
  CHECK(w.add_box(zero, with_nan) == Status::invalid_argument);
  CHECK(w.add_box(zero, flat) == Status::invalid_argument);
  CHECK(w.add_box(zero, -one) == Status::invalid_argument);
  CHECK(w.add_box(zero, Vf<Dim>::Constant(inf)) == Status::invalid_argument);
  CHECK(w.add_box(Vf<Dim>::Constant(3e38f), Vf<Dim>::Constant(3e38f)) == Status::invalid_argument);

  Mf<Dim> scaled = Mf<Dim>::Identity() * 1.1f;
  Mf<Dim> sheared = Mf<Dim>::Identity();
  sheared(0, 1) = 0.5f;
  Mf<Dim> nan_rotation = Mf<Dim>::Identity();
  nan_rotation(1, 1) = nan;
  CHECK(w.add_oriented_box(zero, one, scaled) == Status::invalid_argument);
  CHECK(w.add_oriented_box(zero, one, sheared) == Status::invalid_argument);
  CHECK(w.add_oriented_box(zero, one, nan_rotation) == Status::invalid_argument);
  CHECK(w.add_oriented_box(zero, one, Mf<Dim>::Zero()) == Status::invalid_argument);
  CHECK(w.add_oriented_box(zero, flat, Mf<Dim>::Identity()) == Status::invalid_argument);
  CHECK(w.add_oriented_box(with_nan, one, Mf<Dim>::Identity()) == Status::invalid_argument);

  CHECK(w.add_sphere(zero, 0) == Status::invalid_argument);
  CHECK(w.add_sphere(zero, -1) == Status::invalid_argument);
  CHECK(w.add_sphere(zero, nan) == Status::invalid_argument);
  CHECK(w.add_sphere(zero, inf) == Status::invalid_argument);
  CHECK(w.add_sphere(with_inf, 1) == Status::invalid_argument);

  CHECK(w.add_capsule(with_nan, one, 1) == Status::invalid_argument);
  CHECK(w.add_capsule(zero, with_inf, 1) == Status::invalid_argument);
  CHECK(w.add_capsule(zero, one, 0) == Status::invalid_argument);
  CHECK(w.add_capsule(zero, one, nan) == Status::invalid_argument);

  Vf<Dim> pts[Dim + 1];
  for (int i = 0; i <= Dim; ++i) pts[i] = i == 0 ? zero : Vf<Dim>(Vf<Dim>::Unit(i - 1));
  CHECK(w.add_polytope(nullptr, Dim + 1) == Status::invalid_argument);
  CHECK(w.add_polytope(pts, Dim) == Status::invalid_argument);
  CHECK(w.add_polytope(pts, -1) == Status::invalid_argument);
  Vf<Dim> bad_pts[Dim + 1];
  for (int i = 0; i <= Dim; ++i) bad_pts[i] = pts[i];
  bad_pts[Dim] = with_nan;
  CHECK(w.add_polytope(bad_pts, Dim + 1) == Status::invalid_argument);
  CHECK(w.obstacle_count() == 0);

  // Fill: one polytope (Dim + 1 of the 2 (Dim + 1) vertices), then a second polytope of too many
  // vertices, then boxes until full.
  REQUIRE(w.add_polytope(pts, Dim + 1) == Status::ok);
  Vf<Dim> many[2 * Dim + 2];
  for (int i = 0; i < 2 * Dim + 2; ++i) many[i] = pts[i % (Dim + 1)] + Vf<Dim>::Constant(4);
  CHECK(w.add_polytope(many, Dim + 2) == Status::capacity_exceeded);
  CHECK(w.obstacle_count() == 1);
  REQUIRE(w.add_polytope(many, Dim + 1) == Status::ok);  // the pool was left as it was
  CHECK(w.obstacle(1).first_vertex == Dim + 1);
  CHECK(w.vertex_pool()[Dim + 1] == many[0]);
  REQUIRE(w.add_box(Vf<Dim>::Constant(-5), one) == Status::ok);
  CHECK(w.add_box(zero, one) == Status::capacity_exceeded);
  CHECK(w.add_oriented_box(zero, one, Mf<Dim>::Identity()) == Status::capacity_exceeded);
  CHECK(w.add_sphere(zero, 1) == Status::capacity_exceeded);
  CHECK(w.add_capsule(zero, one, 1) == Status::capacity_exceeded);
  CHECK(w.add_polytope(pts, Dim + 1) == Status::capacity_exceeded);
  CHECK(w.obstacle_count() == 3);

#if defined(NDEBUG) && !defined(IBRRT_VALIDATE)
  // Queries before finalize() are misuse: false (and an assert where asserts are on).
  CHECK_FALSE(w.state_free(Vf<Dim>::Constant(8)));
  CHECK_FALSE(w.motion_free(Vf<Dim>::Constant(8), Vf<Dim>::Constant(9)));
#endif
  REQUIRE(w.finalize() == Status::ok);
  CHECK(w.finalize() == Status::ok);  // idempotent
  CHECK(w.add_box(zero, one) == Status::world_not_finalized);
  CHECK(w.add_oriented_box(zero, one, Mf<Dim>::Identity()) == Status::world_not_finalized);
  CHECK(w.add_sphere(zero, 1) == Status::world_not_finalized);
  CHECK(w.add_capsule(zero, one, 1) == Status::world_not_finalized);
  CHECK(w.add_polytope(pts, Dim + 1) == Status::world_not_finalized);
  CHECK(w.obstacle_count() == 3);

  // The world answers exactly like one built from the successful calls alone.
  W twin;
  REQUIRE(twin.init(box_bounds<Dim>(10), Robot<Dim>::point()) == Status::ok);
  REQUIRE(twin.add_polytope(pts, Dim + 1) == Status::ok);
  REQUIRE(twin.add_polytope(many, Dim + 1) == Status::ok);
  REQUIRE(twin.add_box(Vf<Dim>::Constant(-5), one) == Status::ok);
  REQUIRE(twin.finalize() == Status::ok);
  Pcg32 rng(5);
  int blocked = 0;
  for (int q = 0; q < 500; ++q) {
    const Vf<Dim> a = uniform_vec<Dim>(rng, -10, 10);
    const Vf<Dim> b = uniform_vec<Dim>(rng, -10, 10);
    CHECK(w.motion_free(a, b) == twin.motion_free(a, b));
    blocked += !twin.motion_free(a, b);
  }
  CHECK(blocked > 0);
}

TEST_CASE("bad add input gets its status and leaves the world unchanged") {
  check_bad_add<2>();
  check_bad_add<3>();
}

TEST_CASE("an orthonormal reflection is a valid oriented box rotation") {
  ibrrt::StaticWorld<2, 1> w;
  REQUIRE(w.init(box_bounds<2>(10), Robot<2>::point()) == Status::ok);
  Mf<2> reflect;
  reflect << 1, 0, 0, -1;
  CHECK(w.add_oriented_box(Vf<2>(0, 0), Vf<2>(2, 1), reflect) == Status::ok);
  REQUIRE(w.finalize() == Status::ok);
  CHECK_FALSE(w.state_free(Vf<2>(0.9f, 0.4f)));
  CHECK(w.state_free(Vf<2>(0.9f, 0.6f)));
}

// ---------------------------------------------------------------------------------------------
// Cylinders (3D only), against the cylinder twin of fuzz/twin.hpp (exact signed distance for
// point and sphere robots, inscribed and circumscribed prisms for a box robot)

namespace ft = ibrrt::test;

struct CylinderInput {
  Vf<3> center;
  Vf<3> axis;
  float height;
  float radius;
};

ft::Twin<3> cylinder_twin(const CylinderInput& c) {
  return ft::make_cylinder_twin(to_d<3>(c.center), to_d<3>(c.axis), static_cast<double>(c.height),
                                static_cast<double>(c.radius));
}

TEST_CASE("cylinders agree with the brute-force twin for every robot") {
  for (const RobotKind rk : kRobots) {
    Pcg32 rng(4321, static_cast<std::uint64_t>(rk));
    int compared = 0, robust = 0, mismatches = 0, hits = 0;
    std::uint32_t ccd_calls = 0;
    std::string first;
    for (int n = 0; n < 400; ++n) {
      const Robot<3> robot = random_robot<3>(rng, rk);
      CylinderInput c;
      c.center = uniform_vec<3>(rng, -0.5f, 0.5f);
      c.axis = unit_vec<3>(rng);
      c.height = rng.uniform(0.3f, 3.0f);
      c.radius = rng.uniform(0.2f, 1.2f);
      const std::vector<ft::Twin<3>> twin = {cylinder_twin(c)};
      PairWorld<3> world;
      REQUIRE(world.init(box_bounds<3>(10), robot) == Status::ok);
      REQUIRE(world.add_cylinder(c.center, c.axis, c.height, c.radius) == Status::ok);
      REQUIRE(world.finalize() == Status::ok);
      const Vf<3> a = uniform_vec<3>(rng, -2, 2);
      const float len = n % 8 == 0 ? 0.0f : rng.uniform(0, 5);
      const Vf<3> b = a + len * unit_vec<3>(rng);
      const ft::Verdict state = ft::classify_state<3>(robot, twin, a, kBand);
      const ft::Verdict motion = ft::classify_motion<3>(robot, twin, a, b, kBand, kMaxMarchSteps);
      compared += 2;
      robust += (state != ft::Verdict::unsure) + (motion != ft::Verdict::unsure);
      hits += motion == ft::Verdict::hit;
      CollisionStats stats;
      const bool got_state = world.state_free(a, &stats);
      const bool got_motion = world.motion_free(a, b, &stats);
      ccd_calls += stats.ccd_calls;
      const bool bad_state =
          state != ft::Verdict::unsure && got_state != (state == ft::Verdict::free);
      const bool bad_motion =
          motion != ft::Verdict::unsure && got_motion != (motion == ft::Verdict::free);
      if ((bad_state || bad_motion) && mismatches++ == 0) {
        first = "case " + std::to_string(n) + ": a = " + str<3>(a) + " b = " + str<3>(b) +
                " twin state " + ft::name(state) + " motion " + ft::name(motion) +
                ", world state_free " + std::to_string(got_state) + " motion_free " +
                std::to_string(got_motion);
      }
    }
    const std::string what = std::string("robot ") + name(rk) + " vs cylinder: hits " +
                             std::to_string(hits) + "; " + first;
    INFO(what);
    CHECK(mismatches == 0);
    CHECK(robust >= compared * 9 / 10);
    CHECK(hits > 400 / 20);  // both outcomes are exercised
    CHECK(hits < 400 * 19 / 20);
    CHECK(ccd_calls > 0);  // cylinders go to libccd
    CHECK_FALSE(ibrrt::detail::has_analytic_path(rk, ShapeKind::cylinder));
  }
}

// A frame with the cylinder's axis as its third column, for placing test points.
Mf<3> frame_along(const Vf<3>& axis) {
  const Vf<3> u = axis.normalized();
  const Vf<3> v = u.cross(std::fabs(u[0]) < 0.9f ? Vf<3>::UnitX() : Vf<3>::UnitY()).normalized();
  Mf<3> m;
  m.col(0) = v;
  m.col(1) = u.cross(v);
  m.col(2) = u;
  return m;
}

TEST_CASE("a cylinder is closed and round: rim, caps and the corners of its bounding box") {
  // Centre (1, 2, 3), height 2, radius 1; along z and along a tilted axis.
  const Vf<3> c(1, 2, 3);
  for (const Vf<3>& axis : {Vf<3>(0, 0, 1), Vf<3>(Vf<3>(1, 1, 0.5f).normalized())}) {
    ibrrt::StaticWorld<3, 1> w;
    REQUIRE(w.init(box_bounds<3>(10), Robot<3>::point()) == Status::ok);
    REQUIRE(w.add_cylinder(c, axis, 2, 1) == Status::ok);
    REQUIRE(w.finalize() == Status::ok);
    const Mf<3> m = frame_along(axis);
    // Local (rho cos t, rho sin t, z) in the cylinder's frame.
    auto at = [&](float rho, float t, float z) {
      return Vf<3>(c + m * Vf<3>(rho * std::cos(t), rho * std::sin(t), z));
    };
    INFO("axis " << str<3>(axis));
    for (const float t : {0.0f, 0.7f, 2.5f, 4.0f}) {
      CHECK_FALSE(w.state_free(at(0.999f, t, 0)));       // just inside the side
      CHECK(w.state_free(at(1.001f, t, 0)));             // just outside it
      CHECK_FALSE(w.state_free(at(0.999f, t, 0.999f)));  // inside, by the top rim
      CHECK(w.state_free(at(1.001f, t, 0.999f)));
      CHECK(w.state_free(at(0.999f, t, 1.001f)));     // above the top cap, by the rim
      CHECK(w.state_free(at(1.0008f, t, -1.0008f)));  // beyond the bottom rim, diagonally
    }
    CHECK_FALSE(w.state_free(at(0, 0, 0.999f)));  // caps
    CHECK(w.state_free(at(0, 0, 1.001f)));
    CHECK_FALSE(w.state_free(at(0, 0, -0.999f)));
    CHECK(w.state_free(at(0, 0, -1.001f)));
    // The corner of the cylinder's square cross-section box is outside the cylinder.
    CHECK(w.state_free(at(0.9f * std::sqrt(2.0f), 0.785398f, 0)));
    // The obstacle's bounding box is the exact one: reached at the rims, contains them.
    const ibrrt::Obstacle<3>& o = w.obstacle(0);
    CHECK(o.kind == ShapeKind::cylinder);
    for (int i = 0; i < 3; ++i) {
      const float u = axis[i];
      const float reach = std::fabs(u) + std::sqrt(std::max(0.0f, 1 - u * u));
      CHECK(o.aabb.hi[i] == doctest::Approx(c[i] + reach).epsilon(1e-6));
      CHECK(o.aabb.lo[i] == doctest::Approx(c[i] - reach).epsilon(1e-6));
    }
    for (int k = 0; k < 64; ++k) {
      for (const float z : {-1.0f, 1.0f}) {
        const Vf<3> p = at(1, 6.2831853f * static_cast<float>(k) / 64, z);
        for (int i = 0; i < 3; ++i) {
          CHECK(p[i] >= o.aabb.lo[i] - 1e-6f);
          CHECK(p[i] <= o.aabb.hi[i] + 1e-6f);
        }
      }
    }
  }
}

TEST_CASE("swept point, sphere and box robots pass a cylinder 1e-3 apart, or touch it") {
  // Centre (0, 0, 0), axis z, height 2, radius 1; the motions run along y, beside the side or
  // above the cap, or along a tilted axis.
  for (const RobotKind rk : kRobots) {
    const Robot<3> robot = rk == RobotKind::point    ? Robot<3>::point()
                           : rk == RobotKind::sphere ? Robot<3>::sphere(0.5f)
                                                     : Robot<3>::box(Vf<3>(1, 1, 1));
    const float reach = rk == RobotKind::point ? 0.0f : 0.5f;
    ibrrt::StaticWorld<3, 2> w;
    REQUIRE(w.init(box_bounds<3>(10), robot) == Status::ok);
    REQUIRE(w.add_cylinder(Vf<3>(0, 0, 0), Vf<3>(0, 0, 1), 2, 1) == Status::ok);
    const Vf<3> tilted = Vf<3>(1, 0, 1).normalized();
    REQUIRE(w.add_cylinder(Vf<3>(6, 0, 0), tilted, 2, 1) == Status::ok);
    REQUIRE(w.finalize() == Status::ok);
    INFO("robot " << name(rk));
    const float side = 1 + reach;
    CHECK_FALSE(w.motion_free(Vf<3>(side - 1e-3f, -5, 0), Vf<3>(side - 1e-3f, 5, 0)));
    CHECK(w.motion_free(Vf<3>(side + 1e-3f, -5, 0), Vf<3>(side + 1e-3f, 5, 0)));
    CHECK_FALSE(w.motion_free(Vf<3>(0, -5, side - 1e-3f), Vf<3>(0, 5, side - 1e-3f)));
    CHECK(w.motion_free(Vf<3>(0, -5, side + 1e-3f), Vf<3>(0, 5, side + 1e-3f)));
    // Along the tilted cylinder's side, at its own radius plus the robot's reach (for the box
    // robot: the box's edge direction is y, across the axis, so its reach is its half size).
    const Vf<3> across(0, 1, 0);
    const Vf<3> mid(6, 0, 0);
    CHECK_FALSE(w.motion_free(Vf<3>(mid + (side - 1e-3f) * across - 0.9f * tilted),
                              Vf<3>(mid + (side - 1e-3f) * across + 0.9f * tilted)));
    CHECK(w.motion_free(Vf<3>(mid + (side + 1e-3f) * across - 0.9f * tilted),
                        Vf<3>(mid + (side + 1e-3f) * across + 0.9f * tilted)));
    // Through the cylinder from outside to outside: blocked; start and end are free.
    CHECK(w.state_free(Vf<3>(-3, 0, 0)));
    CHECK(w.state_free(Vf<3>(3, 0.2f, 0.1f)));
    CHECK_FALSE(w.motion_free(Vf<3>(-3, 0, 0), Vf<3>(3, 0.2f, 0.1f)));
  }
}

template <int Dim>
concept offers_cylinder = requires(World<Dim>& w, const Vf<Dim>& v) {
  w.add_cylinder(v, v, 1.0f, 1.0f);
};

TEST_CASE("bad cylinder input gets its status; 2D offers no cylinder") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  ibrrt::StaticWorld<3, 1> w;
  const Vf<3> z = Vf<3>::UnitZ();
  CHECK(w.add_cylinder(Vf<3>::Zero(), z, 1, 1) == Status::not_initialized);
  REQUIRE(w.init(box_bounds<3>(10), Robot<3>::point()) == Status::ok);
  CHECK(w.add_cylinder(Vf<3>(nan, 0, 0), z, 1, 1) == Status::invalid_argument);
  CHECK(w.add_cylinder(Vf<3>(0, inf, 0), z, 1, 1) == Status::invalid_argument);
  CHECK(w.add_cylinder(Vf<3>::Zero(), Vf<3>::Zero(), 1, 1) == Status::invalid_argument);
  CHECK(w.add_cylinder(Vf<3>::Zero(), Vf<3>(0, 0, 1.01f), 1, 1) == Status::invalid_argument);
  CHECK(w.add_cylinder(Vf<3>::Zero(), Vf<3>(0, nan, 1), 1, 1) == Status::invalid_argument);
  CHECK(w.add_cylinder(Vf<3>::Zero(), z, 0, 1) == Status::invalid_argument);
  CHECK(w.add_cylinder(Vf<3>::Zero(), z, -1, 1) == Status::invalid_argument);
  CHECK(w.add_cylinder(Vf<3>::Zero(), z, inf, 1) == Status::invalid_argument);
  CHECK(w.add_cylinder(Vf<3>::Zero(), z, 1, 0) == Status::invalid_argument);
  CHECK(w.add_cylinder(Vf<3>::Zero(), z, 1, nan) == Status::invalid_argument);
  CHECK(w.add_cylinder(Vf<3>::Constant(3e38f), z, 3e38f, 1) == Status::invalid_argument);
  CHECK(w.obstacle_count() == 0);
  // An axis unit to 1e-4 is taken and stored normalised.
  REQUIRE(w.add_cylinder(Vf<3>::Zero(), Vf<3>(0, 0, 1.00005f), 1, 1) == Status::ok);
  CHECK(w.obstacle(0).rotation.col(2).norm() == doctest::Approx(1).epsilon(1e-6));
  CHECK(w.add_cylinder(Vf<3>::Zero(), z, 1, 1) == Status::capacity_exceeded);
  REQUIRE(w.finalize() == Status::ok);
  CHECK(w.add_cylinder(Vf<3>::Zero(), z, 1, 1) == Status::world_not_finalized);
  CHECK(w.obstacle_count() == 1);
  // Seen from the side a cylinder is a box: 2D scenes use add_box and add_oriented_box.
  static_assert(!offers_cylinder<2>);
  static_assert(offers_cylinder<3>);
}

}  // namespace
