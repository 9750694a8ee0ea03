// Scenes built in code for the lib/ tests (no file I/O): the paper's 2D-Cluttered (A), a 3D
// scene of walls with holes, and an infeasible scene.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "ibrrt/world.hpp"

namespace ibrrt::test {

// Planner storage on the host heap (tests only), zeroed and aligned to kStorageAlignment.
struct Storage {
  std::vector<std::byte> bytes;
  void* aligned(std::size_t n) {
    bytes.assign(n + kStorageAlignment, std::byte{0});
    auto p = reinterpret_cast<std::uintptr_t>(bytes.data());
    p = (p + kStorageAlignment - 1) / kStorageAlignment * kStorageAlignment;
    return reinterpret_cast<void*>(p);
  }
};

struct BoxSpec {
  double c[3];
  double s[3];
};

// 2D-Cluttered (A) as the authors' code defines it. Exact optimum (visibility graph): 92.4647.
inline constexpr double kClutteredAOptimum = 92.4647;
inline constexpr std::array<BoxSpec, 11> kClutteredABoxes = {{
    {{31, -67.5, 0}, {2, 27, 0}},
    {{10, -80, 0}, {43, 2, 0}},
    {{10, -55, 0}, {43, 2, 0}},
    {{20, -65, 0}, {3, 10, 0}},
    {{20, -75, 0}, {3, 10, 0}},
    {{10, -60, 0}, {3, 10, 0}},
    {{10, -70, 0}, {3, 10, 0}},
    {{0, -65, 0}, {3, 10, 0}},
    {{0, -75, 0}, {3, 10, 0}},
    {{-10, -60, 0}, {3, 10, 0}},
    {{-10, -70, 0}, {3, 10, 0}},
}};

template <int Dim>
Vec<Dim> v(double x, double y, double z = 0) {
  Vec<Dim> r;
  r[0] = static_cast<Scalar>(x);
  r[1] = static_cast<Scalar>(y);
  if constexpr (Dim == 3) r[2] = static_cast<Scalar>(z);
  return r;
}

template <int Dim>
bool add_boxes(World<Dim>& w, const BoxSpec* boxes, std::int32_t count) {
  for (std::int32_t i = 0; i < count; ++i) {
    const BoxSpec& b = boxes[i];
    if (w.add_box(v<Dim>(b.c[0], b.c[1], b.c[2]), v<Dim>(b.s[0], b.s[1], b.s[2])) != Status::ok) {
      return false;
    }
  }
  return true;
}

struct Query2 {
  Vec<2> start, goal;
};

inline StaticWorld<2, 64>& cluttered_a(Query2& q) {
  static StaticWorld<2, 64> w;
  static bool built = false;
  if (!built) {
    Aabb<2> b{v<2>(-100, -100), v<2>(100, 100)};
    (void)w.init(b, Robot<2>::point());
    (void)add_boxes<2>(w, kClutteredABoxes.data(), 11);
    (void)w.finalize();
    built = true;
  }
  q.start = v<2>(-15, -60);
  q.goal = v<2>(25, -75);
  return w;
}

// A closed ring of boxes around the goal: no path exists.
inline StaticWorld<2, 8>& enclosed_goal(Query2& q) {
  static StaticWorld<2, 8> w;
  static bool built = false;
  if (!built) {
    (void)w.init(Aabb<2>{v<2>(0, 0), v<2>(100, 100)}, Robot<2>::point());
    const BoxSpec ring[4] = {{{70, 60, 0}, {22, 2, 0}},
                             {{70, 80, 0}, {22, 2, 0}},
                             {{60, 70, 0}, {2, 22, 0}},
                             {{80, 70, 0}, {2, 22, 0}}};
    (void)add_boxes<2>(w, ring, 4);
    (void)w.finalize();
    built = true;
  }
  q.start = v<2>(10, 10);
  q.goal = v<2>(70, 70);
  return w;
}

struct Query3 {
  Vec<3> start, goal;
};

// Three walls across x, each with one square hole at a different place: bounds [0,100]^3.
inline StaticWorld<3, 64>& walls_3d(Query3& q) {
  static StaticWorld<3, 64> w;
  static bool built = false;
  if (!built) {
    (void)w.init(Aabb<3>{v<3>(0, 0, 0), v<3>(100, 100, 100)}, Robot<3>::point());
    const double xs[3] = {25, 50, 75};
    const double holes[3][2] = {{20, 20}, {80, 70}, {30, 80}};  // hole centres (y, z), 16 wide
    for (int i = 0; i < 3; ++i) {
      const double hy = holes[i][0], hz = holes[i][1], h = 8;
      // Four slabs around the hole, overlapping at the corners.
      const BoxSpec slabs[4] = {
          {{xs[i], (hy - h) / 2, 50}, {2, hy - h, 100}},
          {{xs[i], (hy + h + 100) / 2, 50}, {2, 100 - hy - h, 100}},
          {{xs[i], hy, (hz - h) / 2}, {2, 2 * h, hz - h}},
          {{xs[i], hy, (hz + h + 100) / 2}, {2, 2 * h, 100 - hz - h}},
      };
      (void)add_boxes<3>(w, slabs, 4);
    }
    (void)w.finalize();
    built = true;
  }
  q.start = v<3>(5, 50, 50);
  q.goal = v<3>(95, 50, 50);
  return w;
}

// Independent check of a point robot's segment against closed axis-aligned boxes (Liang-Barsky
// in double, written apart from lib/'s collision code).
template <int Dim>
bool segment_hits_box(const Vec<Dim>& a, const Vec<Dim>& b, const Vec<Dim>& lo,
                      const Vec<Dim>& hi) {
  double t0 = 0, t1 = 1;
  for (int i = 0; i < Dim; ++i) {
    const double p = double(a[i]), d = double(b[i]) - double(a[i]);
    if (d == 0) {
      if (p < double(lo[i]) || p > double(hi[i])) return false;
      continue;
    }
    double ta = (double(lo[i]) - p) / d, tb = (double(hi[i]) - p) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = ta > t0 ? ta : t0;
    t1 = tb < t1 ? tb : t1;
    if (t0 > t1) return false;
  }
  return true;
}

template <int Dim>
bool segment_free_independent(const World<Dim>& w, const Vec<Dim>& a, const Vec<Dim>& b) {
  for (std::int32_t i = 0; i < w.obstacle_count(); ++i) {
    const Obstacle<Dim>& o = w.obstacle(i);
    if (o.kind != ShapeKind::box) return false;  // only box worlds are checked this way
    if (segment_hits_box<Dim>(a, b, o.center - o.half_extents, o.center + o.half_extents)) {
      return false;
    }
  }
  for (int i = 0; i < Dim; ++i) {
    if (a[i] < w.bounds().lo[i] || a[i] > w.bounds().hi[i]) return false;
    if (b[i] < w.bounds().lo[i] || b[i] > w.bounds().hi[i]) return false;
  }
  return true;
}

}  // namespace ibrrt::test
