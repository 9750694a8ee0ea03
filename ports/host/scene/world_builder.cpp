#include "scene/world_builder.hpp"

#include <cmath>
#include <cstdio>
#include <memory>

namespace ibrrt::host {

void AlignedBuffer::resize(std::size_t bytes) {
  raw_.assign(bytes + kStorageAlignment, std::byte{0});
  void* p = raw_.data();
  std::size_t space = raw_.size();
  std::align(kStorageAlignment, bytes, p, space);
  offset_ = static_cast<std::size_t>(static_cast<std::byte*>(p) - raw_.data());
  size_ = bytes;
}

template <int Dim>
Status HostWorld<Dim>::init(const Aabb<Dim>& bounds, const Robot<Dim>& robot,
                            std::int32_t max_obstacles, std::int32_t max_vertices) {
  storage_.resize(World<Dim>::bytes_required(max_obstacles, max_vertices));
  return World<Dim>::init(bounds, robot, storage_.data(), storage_.size(), max_obstacles,
                          max_vertices);
}

namespace {

const char* shape_keyword(ShapeDesc::Kind kind, int dim) {
  switch (kind) {
    case ShapeDesc::Kind::box:
      return "box";
    case ShapeDesc::Kind::oriented_box:
      return "obox";
    case ShapeDesc::Kind::sphere:
      return "sphere";
    case ShapeDesc::Kind::capsule:
      return "capsule";
    case ShapeDesc::Kind::polytope:
      return dim == 2 ? "polygon" : "polyhedron";
    case ShapeDesc::Kind::cylinder:
      return "cylinder";
  }
  return "shape";
}

std::string point_text(const double* p, int dim) {
  std::string s = "(";
  for (int i = 0; i < dim; ++i) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%s%g", i ? ", " : "", p[i]);
    s += buf;
  }
  return s + ")";
}

template <int Dim>
Status add_shape(World<Dim>& world, const ShapeDesc& s) {
  switch (s.kind) {
    case ShapeDesc::Kind::box:
      return world.add_box(to_vec<Dim>(s.center), to_vec<Dim>(s.size));
    case ShapeDesc::Kind::oriented_box: {
      Mat<Dim> r;
      for (int i = 0; i < Dim; ++i) {
        for (int j = 0; j < Dim; ++j) r(i, j) = static_cast<Scalar>(s.rotation[i * 3 + j]);
      }
      return world.add_oriented_box(to_vec<Dim>(s.center), to_vec<Dim>(s.size), r);
    }
    case ShapeDesc::Kind::sphere:
      return world.add_sphere(to_vec<Dim>(s.center), static_cast<Scalar>(s.radius));
    case ShapeDesc::Kind::capsule:
      return world.add_capsule(to_vec<Dim>(s.a), to_vec<Dim>(s.b), static_cast<Scalar>(s.radius));
    case ShapeDesc::Kind::cylinder:
      if constexpr (Dim == 3) {
        // Axis and height from the cap centres in double, so that the World's float centre,
        // unit axis and height are each one rounding from the file's numbers.
        const double d[3] = {s.b[0] - s.a[0], s.b[1] - s.a[1], s.b[2] - s.a[2]};
        const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        const double axis[3] = {d[0] / len, d[1] / len, d[2] / len};
        return world.add_cylinder(to_vec<3>(s.center), to_vec<3>(axis), static_cast<Scalar>(len),
                                  static_cast<Scalar>(s.radius));
      }
      return Status::invalid_argument;  // the parser refuses a 2D cylinder
    case ShapeDesc::Kind::polytope: {
      std::vector<Vec<Dim>> points(s.vertices.size() / Dim);
      for (std::size_t i = 0; i < points.size(); ++i) points[i] = to_vec<Dim>(&s.vertices[i * Dim]);
      return world.add_polytope(points.data(), static_cast<std::int32_t>(points.size()));
    }
  }
  return Status::invalid_argument;
}

}  // namespace

template <int Dim>
bool build_world(const SceneDesc& scene, const SceneLines& lines, HostWorld<Dim>& world,
                 SceneError& err) {
  auto fail = [&](int line, std::string message) {
    err = SceneError{scene.name, line, std::move(message)};
    return false;
  };
  if (scene.dim != Dim) return fail(lines.dim, "scene is not " + std::to_string(Dim) + "D");
  if (scene.obstacles.size() > static_cast<std::size_t>(kMaxSceneObstacles)) {
    return fail(
        0, "too many obstacles (the host capacity is " + std::to_string(kMaxSceneObstacles) + ")");
  }
  std::size_t vertex_count = 0;
  for (const ShapeDesc& s : scene.obstacles) {
    if (s.kind == ShapeDesc::Kind::polytope) vertex_count += s.vertices.size() / Dim;
  }
  if (vertex_count > static_cast<std::size_t>(kMaxSceneVertices)) {
    return fail(0, "too many polytope vertices (the host capacity is " +
                       std::to_string(kMaxSceneVertices) + ")");
  }

  Aabb<Dim> bounds{to_vec<Dim>(scene.lo), to_vec<Dim>(scene.hi)};
  Robot<Dim> robot;
  switch (scene.robot) {
    case SceneDesc::RobotKind::point:
      robot = Robot<Dim>::point();
      break;
    case SceneDesc::RobotKind::sphere:
      robot = Robot<Dim>::sphere(static_cast<Scalar>(scene.robot_radius));
      break;
    case SceneDesc::RobotKind::box:
      robot = Robot<Dim>::box(to_vec<Dim>(scene.robot_size));
      break;
  }
  Status s = world.init(bounds, robot, static_cast<std::int32_t>(scene.obstacles.size()),
                        static_cast<std::int32_t>(vertex_count));
  if (s != Status::ok) {
    return fail(lines.bounds,
                std::string("the world rejects the bounds or robot (") + to_string(s) + ")");
  }
  for (const ShapeDesc& shape : scene.obstacles) {
    s = add_shape(world, shape);
    if (s != Status::ok) {
      return fail(shape.line, std::string(shape_keyword(shape.kind, Dim)) +
                                  ": rejected by the world (" + to_string(s) + ")");
    }
  }
  s = world.finalize();
  if (s != Status::ok) return fail(0, std::string("world finalize failed: ") + to_string(s));

  if (!world.state_free(to_vec<Dim>(scene.start))) {
    return fail(lines.start, "start " + point_text(scene.start, Dim) + " is in collision");
  }
  if (!world.state_free(to_vec<Dim>(scene.goal))) {
    return fail(lines.goal, "goal " + point_text(scene.goal, Dim) + " is in collision");
  }
  return true;
}

bool check_scene(const SceneDesc& scene, const SceneLines& lines, SceneError& err) {
  if (scene.dim == 2) {
    HostWorld<2> world;
    return build_world(scene, lines, world, err);
  }
  if (scene.dim == 3) {
    HostWorld<3> world;
    return build_world(scene, lines, world, err);
  }
  err = SceneError{scene.name, lines.dim, "dim must be 2 or 3"};
  return false;
}

template class HostWorld<2>;
template class HostWorld<3>;
template bool build_world<2>(const SceneDesc&, const SceneLines&, HostWorld<2>&, SceneError&);
template bool build_world<3>(const SceneDesc&, const SceneLines&, HostWorld<3>&, SceneError&);

}  // namespace ibrrt::host
