// ibrrt fuzz — the scene parser (ports/host parse_scene) and building the world from its result.
//
// Checks, for any text: the parser either fails with a message and a line inside the text, or
// returns a scene that keeps the format's promises (dim 2 or 3, finite numbers, LO < HI, positive
// sizes, start and goal in bounds); write_scene of that scene parses back to the same scene
// (rotations up to rounding); build_world either fails with a message at a line of the text or
// gives a finalized world in which start and goal are free and the broadphase agrees with a
// brute-force loop over the obstacles.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input.hpp"
#include "ibrrt/detail/collision.hpp"
#include "scene/scene.hpp"
#include "scene/world_builder.hpp"

namespace {

using ibrrt::host::SceneDesc;
using ibrrt::host::SceneError;
using ibrrt::host::SceneLines;
using ibrrt::host::ShapeDesc;

using ibrrt::fuzz::all_finite;
using ibrrt::fuzz::count_lines;

bool same(const double* a, const double* b, int n, double tol = 0) {
  for (int i = 0; i < n; ++i) {
    if (!(std::abs(a[i] - b[i]) <= tol)) return false;
  }
  return true;
}

void check_promises(const SceneDesc& s) {
  const int d = s.dim;
  FUZZ_CHECK(d == 2 || d == 3, "dim %d", d);
  FUZZ_CHECK(all_finite(s.lo, d) && all_finite(s.hi, d), "bounds not finite");
  for (int i = 0; i < d; ++i) {
    FUZZ_CHECK(s.lo[i] < s.hi[i], "axis %d: lo %g >= hi %g", i, s.lo[i], s.hi[i]);
    FUZZ_CHECK(s.start[i] >= s.lo[i] && s.start[i] <= s.hi[i], "start outside the bounds");
    FUZZ_CHECK(s.goal[i] >= s.lo[i] && s.goal[i] <= s.hi[i], "goal outside the bounds");
  }
  if (s.robot == SceneDesc::RobotKind::sphere) FUZZ_CHECK(s.robot_radius > 0, "robot radius");
  if (s.robot == SceneDesc::RobotKind::box) {
    for (int i = 0; i < d; ++i) FUZZ_CHECK(s.robot_size[i] > 0, "robot size");
  }
  for (const ShapeDesc& o : s.obstacles) {
    switch (o.kind) {
      case ShapeDesc::Kind::box:
      case ShapeDesc::Kind::oriented_box:
        FUZZ_CHECK(all_finite(o.center, d), "box centre");
        for (int i = 0; i < d; ++i) FUZZ_CHECK(o.size[i] > 0 && std::isfinite(o.size[i]), "size");
        FUZZ_CHECK(all_finite(o.rotation, 9), "rotation");
        break;
      case ShapeDesc::Kind::sphere:
      case ShapeDesc::Kind::capsule:
      case ShapeDesc::Kind::cylinder:
        FUZZ_CHECK(o.kind != ShapeDesc::Kind::cylinder || d == 3, "a 2D cylinder");
        FUZZ_CHECK(o.radius > 0 && std::isfinite(o.radius), "radius");
        FUZZ_CHECK(all_finite(o.center, d) && all_finite(o.a, d) && all_finite(o.b, d),
                   "centre or ends");
        break;
      case ShapeDesc::Kind::polytope:
        FUZZ_CHECK(o.vertices.size() % static_cast<std::size_t>(d) == 0, "vertex list");
        FUZZ_CHECK(o.vertices.size() >= static_cast<std::size_t>(d * (d + 1)), "too few points");
        FUZZ_CHECK(all_finite(o.vertices.data(), static_cast<int>(o.vertices.size())), "vertex");
        break;
    }
  }
}

// write_scene then parse_scene gives the scene back: numbers exactly (shortest round-trip
// formatting), rotations up to the rounding of their angle / quaternion form.
void check_round_trip(const SceneDesc& s) {
  const std::string text = ibrrt::host::write_scene(s);
  SceneDesc t;
  SceneError err;
  const bool ok = ibrrt::host::parse_scene(text, s.name, t, err);
  FUZZ_CHECK(ok, "write_scene output does not parse: %s\n%s", err.to_string().c_str(),
             text.c_str());
  const int d = s.dim;
  FUZZ_CHECK(t.dim == d && same(s.lo, t.lo, d) && same(s.hi, t.hi, d), "bounds round trip");
  FUZZ_CHECK(t.robot == s.robot, "robot kind round trip");
  if (s.robot == SceneDesc::RobotKind::sphere) {
    FUZZ_CHECK(t.robot_radius == s.robot_radius, "robot radius round trip");
  }
  if (s.robot == SceneDesc::RobotKind::box) {
    FUZZ_CHECK(same(s.robot_size, t.robot_size, d), "robot size round trip");
  }
  FUZZ_CHECK(same(s.start, t.start, d) && same(s.goal, t.goal, d), "start/goal round trip");
  FUZZ_CHECK(t.comments.size() == s.comments.size(), "comment count round trip: %zu, then %zu",
             s.comments.size(), t.comments.size());
  for (std::size_t i = 0; i < s.comments.size(); ++i) {
    FUZZ_CHECK(t.comments[i] == s.comments[i],
               "comment %zu round trip: '%s' (%zu bytes), then '%s' (%zu bytes)", i,
               s.comments[i].c_str(), s.comments[i].size(), t.comments[i].c_str(),
               t.comments[i].size());
  }
  FUZZ_CHECK(t.optimum == s.optimum, "optimum round trip: %g vs %g", s.optimum, t.optimum);
  FUZZ_CHECK(t.obstacles.size() == s.obstacles.size(), "obstacle count round trip");
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const ShapeDesc& a = s.obstacles[i];
    const ShapeDesc& b = t.obstacles[i];
    FUZZ_CHECK(a.kind == b.kind, "obstacle %zu kind round trip", i);
    switch (a.kind) {
      case ShapeDesc::Kind::oriented_box:
        FUZZ_CHECK(same(a.rotation, b.rotation, 9, 1e-9), "obstacle %zu rotation round trip", i);
        [[fallthrough]];
      case ShapeDesc::Kind::box:
        FUZZ_CHECK(same(a.center, b.center, d) && same(a.size, b.size, d),
                   "obstacle %zu box round trip", i);
        break;
      case ShapeDesc::Kind::sphere:
        FUZZ_CHECK(same(a.center, b.center, d) && a.radius == b.radius, "sphere %zu", i);
        break;
      case ShapeDesc::Kind::capsule:
      case ShapeDesc::Kind::cylinder:
        FUZZ_CHECK(same(a.a, b.a, d) && same(a.b, b.b, d) && a.radius == b.radius,
                   "capsule or cylinder %zu", i);
        break;
      case ShapeDesc::Kind::polytope:
        FUZZ_CHECK(a.vertices == b.vertices, "polytope %zu round trip", i);
        break;
    }
  }
}

template <int Dim>
void check_world(const SceneDesc& s, const SceneLines& lines, int text_lines) {
  ibrrt::host::HostWorld<Dim> world;
  SceneError err;
  if (!ibrrt::host::build_world<Dim>(s, lines, world, err)) {
    FUZZ_CHECK(!err.message.empty(), "build_world failed without a message");
    FUZZ_CHECK(err.line >= 0 && err.line <= text_lines, "build_world error line %d of %d", err.line,
               text_lines);
    return;
  }
  FUZZ_CHECK(world.finalized(), "build_world succeeded with an unfinalized world");
  FUZZ_CHECK(world.obstacle_count() == static_cast<std::int32_t>(s.obstacles.size()),
             "obstacle count %d vs %zu", world.obstacle_count(), s.obstacles.size());
  const auto start = ibrrt::host::to_vec<Dim>(s.start);
  const auto goal = ibrrt::host::to_vec<Dim>(s.goal);
  FUZZ_CHECK(world.state_free(start) && world.state_free(goal), "start or goal not free");
  FUZZ_CHECK(world.motion_free(start, start), "motion start -> start not free");
  // The broadphase answers exactly like a loop over every obstacle, on both narrowphase paths.
  for (int force = 0; force < 2; ++force) {
    ibrrt::detail::NarrowphaseOptions options;
    options.ccd_max_iterations = world.ccd_max_iterations();
    options.force_ccd = force != 0;
    world.set_force_ccd(force != 0);
    const bool bvh = world.motion_free(start, goal);
    const bool brute = ibrrt::detail::motion_free_brute_force<Dim>(world, start, goal, options);
    FUZZ_CHECK(bvh == brute, "force_ccd %d: BVH says %d, brute force %d", force, bvh, brute);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (1u << 16)) return 0;  // the parser is linear; long inputs only slow the search
  const std::string text(reinterpret_cast<const char*>(data), size);
  SceneDesc scene;
  SceneLines lines;
  SceneError err;
  const int text_lines = count_lines(text);
  if (!ibrrt::host::parse_scene(text, "fuzz", scene, lines, err)) {
    FUZZ_CHECK(!err.message.empty(), "parse failed without a message");
    FUZZ_CHECK(err.line >= 1 && err.line <= text_lines, "error line %d of %d", err.line,
               text_lines);
    return 0;
  }
  check_promises(scene);
  check_round_trip(scene);
  if (scene.dim == 2) {
    check_world<2>(scene, lines, text_lines);
  } else {
    check_world<3>(scene, lines, text_lines);
  }
  return 0;
}
