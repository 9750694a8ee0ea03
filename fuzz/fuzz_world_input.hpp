// ibrrt fuzz — decoding a World (bounds, robot, obstacles) from fuzz bytes, shared by the
// planner and motion targets. Sizes are relative to a scale that spans orders of magnitude, so
// tiny and huge scenes are both reached; `hostile` inputs pass raw bit patterns (NaN, infinities,
// zero and negative sizes) that the World must reject with a status.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>

#include <Eigen/Geometry>

#include "fuzz_input.hpp"
#include "ibrrt/world.hpp"

namespace ibrrt::fuzz {

template <int Dim>
Vec<Dim> uniform_vec(Input& in, float lo, float hi) {
  Vec<Dim> v;
  for (int i = 0; i < Dim; ++i) v[i] = in.uniform(lo, hi);
  return v;
}

template <int Dim>
Vec<Dim> raw_vec(Input& in) {
  Vec<Dim> v;
  for (int i = 0; i < Dim; ++i) v[i] = in.raw_float();
  return v;
}

// Every value below is read in one statement of its own (or one argument), so that the bytes
// decode alike whatever order a compiler evaluates operands and arguments in.

// A point of the box [lo, hi]; each coordinate may be exactly on a face.
template <int Dim>
Vec<Dim> point_in(Input& in, const Aabb<Dim>& b) {
  Vec<Dim> v;
  for (int i = 0; i < Dim; ++i) {
    switch (in.byte() % 8) {
      case 0:
        v[i] = b.lo[i];
        break;
      case 1:
        v[i] = b.hi[i];
        break;
      default:
        v[i] = in.uniform(b.lo[i], b.hi[i]);
        break;
    }
  }
  return v;
}

// An orthonormal rotation: in 2D from an angle, in 3D from a quaternion (normalised, so its
// rounding leaves the columns orthonormal to float precision, as World::add_oriented_box asks).
template <int Dim>
Mat<Dim> rotation(Input& in) {
  if constexpr (Dim == 2) {
    const float th = in.uniform(0.0f, 6.2831853f);
    Mat<2> r;
    r << std::cos(th), -std::sin(th), std::sin(th), std::cos(th);
    return r;
  } else {
    Eigen::Vector4f q;
    for (int i = 0; i < 4; ++i) q[i] = in.uniform(-1, 1);
    if (q.norm() < 1e-3f) q = Eigen::Vector4f(0, 0, 0, 1);
    q.normalize();
    return Eigen::Quaternionf(q[3], q[0], q[1], q[2]).toRotationMatrix();
  }
}

template <int Dim>
Robot<Dim> robot(Input& in, float scale, bool hostile) {
  switch (in.byte() % 3) {
    case 1:
      return Robot<Dim>::sphere(hostile ? in.raw_float() : in.uniform(0.001f, 0.2f) * scale);
    case 2:
      return Robot<Dim>::box(hostile ? raw_vec<Dim>(in)
                                     : Vec<Dim>(uniform_vec<Dim>(in, 0.001f, 0.3f) * scale));
    default:
      return Robot<Dim>::point();
  }
}

// One obstacle somewhere around the bounds b (any kind; polytopes from up to 8 points, which may
// be degenerate; in 3D cylinders, whose axis may be off unit length). Returns the World's status.
// Cylinders take the polytope byte values from 200 up, so that the inputs of the corpora
// written before them mostly decode as they did.
template <int Dim>
Status add_obstacle(Input& in, World<Dim>& w, const Aabb<Dim>& b, float scale, bool hostile) {
  const Vec<Dim> c = point_in<Dim>(in, b);
  const float s = in.uniform(0.001f, 0.5f) * scale;
  const std::uint8_t kind = in.byte();
  if constexpr (Dim == 3) {
    if (kind % 5 == 4 && kind >= 200) {
      Vec<3> axis = uniform_vec<3>(in, -1, 1);
      // Mostly unit (the World asks |axis| = 1 to 1e-4); else as drawn, which it must refuse.
      if (in.byte() % 4 != 0 && axis.norm() > 1e-3f) axis.normalize();
      const float height = hostile ? in.raw_float() : in.uniform(0.01f, 1) * s;
      const float radius = hostile ? in.raw_float() : in.uniform(0.01f, 1) * s;
      return w.add_cylinder(hostile ? raw_vec<3>(in) : c, axis, height, radius);
    }
  }
  switch (kind % 5) {
    case 0: {
      const Vec<Dim> centre = hostile ? raw_vec<Dim>(in) : c;
      const Vec<Dim> size =
          hostile ? raw_vec<Dim>(in) : Vec<Dim>(uniform_vec<Dim>(in, 0.01f, 1) * s);
      return w.add_box(centre, size);
    }
    case 1: {
      const Vec<Dim> size = uniform_vec<Dim>(in, 0.01f, 1) * s;
      return w.add_oriented_box(c, size, rotation<Dim>(in));
    }
    case 2:
      return w.add_sphere(c, hostile ? in.raw_float() : in.uniform(0.01f, 1) * s);
    case 3: {
      const Vec<Dim> end = c + uniform_vec<Dim>(in, -1, 1) * s;
      return w.add_capsule(c, end, hostile ? in.raw_float() : in.uniform(0.01f, 1) * s);
    }
    default: {
      Vec<Dim> points[8];
      const int n = in.range(Dim + 1, 8);
      for (int i = 0; i < n; ++i) {
        points[i] = hostile ? raw_vec<Dim>(in) : Vec<Dim>(c + uniform_vec<Dim>(in, -1, 1) * s);
      }
      return w.add_polytope(points, n);
    }
  }
}

// `LABEL (x, y[, z])` on stderr, every digit a float has (for turning a finding into a test).
template <int Dim>
void print_vec(const char* label, const Vec<Dim>& v) {
  std::fprintf(stderr, "%s (", label);
  for (int i = 0; i < Dim; ++i)
    std::fprintf(stderr, "%s%.9g", i ? ", " : "", static_cast<double>(v[i]));
  std::fprintf(stderr, ")\n");
}

}  // namespace ibrrt::fuzz
