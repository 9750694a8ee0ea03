// ibrrt cortex-m port — the built-in scenes the firmware plans on, as constant tables (a
// microcontroller has no scene files and no parser). They are the host tool's `builtin:NAME`
// scenes (ports/host/scene/builtin_scenes.cpp) number for number; the test suite checks that they
// still are (ibrrt_cm_host --check-scenes) and that the host tool plans the same path.
#pragma once

#include <cstdint>
#include <iterator>

#include "ibrrt/world.hpp"

namespace ibrrt::cm {

struct SceneShape {
  ShapeKind kind;  // box or sphere
  float center[3];
  float size[3];  // box: full side lengths
  float radius;   // sphere
};

struct SceneTable {
  const char* name;
  int dim;
  float lo[3], hi[3];
  RobotKind robot;  // point or sphere
  float robot_radius;
  float start[3], goal[3];
  const SceneShape* shapes;
  std::int32_t shape_count;
  float optimum;  // exact optimum where known, else 0
};

inline constexpr SceneShape kClutteredAShapes[] = {
    {ShapeKind::box, {31, -67.5f, 0}, {2, 27, 0}, 0},
    {ShapeKind::box, {10, -80, 0}, {43, 2, 0}, 0},
    {ShapeKind::box, {10, -55, 0}, {43, 2, 0}, 0},
    {ShapeKind::box, {20, -65, 0}, {3, 10, 0}, 0},
    {ShapeKind::box, {20, -75, 0}, {3, 10, 0}, 0},
    {ShapeKind::box, {10, -60, 0}, {3, 10, 0}, 0},
    {ShapeKind::box, {10, -70, 0}, {3, 10, 0}, 0},
    {ShapeKind::box, {0, -65, 0}, {3, 10, 0}, 0},
    {ShapeKind::box, {0, -75, 0}, {3, 10, 0}, 0},
    {ShapeKind::box, {-10, -60, 0}, {3, 10, 0}, 0},
    {ShapeKind::box, {-10, -70, 0}, {3, 10, 0}, 0},
};

// The paper's 2D-Cluttered (A): eleven boxes, point robot, optimum 92.4647.
inline constexpr SceneTable kClutteredA = {
    .name = "cluttered-a",
    .dim = 2,
    .lo = {-100, -100, 0},
    .hi = {100, 100, 0},
    .robot = RobotKind::point,
    .robot_radius = 0,
    .start = {-15, -60, 0},
    .goal = {25, -75, 0},
    .shapes = kClutteredAShapes,
    .shape_count = static_cast<std::int32_t>(std::size(kClutteredAShapes)),
    .optimum = 92.4647f,
};

inline constexpr SceneShape kBarriers3dShapes[] = {
    // wall at x = -15, hole y, z in [12.5, 27.5]
    {ShapeKind::box, {-15, -18.75f, 0}, {2, 62.5f, 100}, 0},
    {ShapeKind::box, {-15, 38.75f, 0}, {2, 22.5f, 100}, 0},
    {ShapeKind::box, {-15, 20, -18.75f}, {2, 15, 62.5f}, 0},
    {ShapeKind::box, {-15, 20, 38.75f}, {2, 15, 22.5f}, 0},
    // wall at x = 15, hole y, z in [-27.5, -12.5]
    {ShapeKind::box, {15, -38.75f, 0}, {2, 22.5f, 100}, 0},
    {ShapeKind::box, {15, 18.75f, 0}, {2, 62.5f, 100}, 0},
    {ShapeKind::box, {15, -20, -38.75f}, {2, 15, 22.5f}, 0},
    {ShapeKind::box, {15, -20, 18.75f}, {2, 15, 62.5f}, 0},
    {ShapeKind::sphere, {0, 0, 0}, {0, 0, 0}, 8},
};

// Two walls with holes at opposite corners and a ball between them; sphere robot (radius 1).
inline constexpr SceneTable kBarriers3d = {
    .name = "barriers-3d",
    .dim = 3,
    .lo = {-50, -50, -50},
    .hi = {50, 50, 50},
    .robot = RobotKind::sphere,
    .robot_radius = 1,
    .start = {-40, 0, 0},
    .goal = {40, 0, 0},
    .shapes = kBarriers3dShapes,
    .shape_count = static_cast<std::int32_t>(std::size(kBarriers3dShapes)),
    .optimum = 0,
};

template <int Dim>
Vec<Dim> to_vec(const float* p) {
  Vec<Dim> v;
  for (int i = 0; i < Dim; ++i) v[i] = p[i];
  return v;
}

// Fills and finalizes world (initialised here) with the scene. Dim must equal scene.dim.
template <int Dim, std::int32_t MaxObstacles>
Status build_world(const SceneTable& scene, StaticWorld<Dim, MaxObstacles>& world) {
  if (scene.dim != Dim || scene.shape_count > MaxObstacles) return Status::invalid_argument;
  const Robot<Dim> robot = scene.robot == RobotKind::sphere ? Robot<Dim>::sphere(scene.robot_radius)
                                                            : Robot<Dim>::point();
  Status s = world.init(Aabb<Dim>{to_vec<Dim>(scene.lo), to_vec<Dim>(scene.hi)}, robot);
  for (std::int32_t i = 0; i < scene.shape_count && s == Status::ok; ++i) {
    const SceneShape& shape = scene.shapes[i];
    s = shape.kind == ShapeKind::sphere
            ? world.add_sphere(to_vec<Dim>(shape.center), shape.radius)
            : world.add_box(to_vec<Dim>(shape.center), to_vec<Dim>(shape.size));
  }
  return s == Status::ok ? world.finalize() : s;
}

}  // namespace ibrrt::cm
