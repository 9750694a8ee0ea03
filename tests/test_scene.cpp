// The v1 scene format (ports/host/scene/scene.cpp): every error of the format's list is reported as
// FILE:LINE with the right line, write_scene round-trips through parse_scene, every shape
// syntax parses to the values it names, and every builtin scene loads and builds.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "scene/builtin_scenes.hpp"
#include "scene/scene.hpp"
#include "scene/world_builder.hpp"

using namespace ibrrt::host;

namespace {

// A valid 2D scene (lines 1-6); the tests append lines to it.
const std::string kHead =
    "ibrrt-scene 1\n"         // 1
    "dim 2\n"                 // 2
    "bounds -10 -10 10 10\n"  // 3
    "robot point\n"           // 4
    "start -8 -8\n"           // 5
    "goal 8 8\n";             // 6

struct Parsed {
  bool ok = false;
  SceneDesc scene;
  SceneLines lines;
  SceneError err;
};

Parsed parse(const std::string& text, const std::string& name = "t.scene") {
  Parsed p;
  p.ok = parse_scene(text, name, p.scene, p.lines, p.err);
  return p;
}

// Parses text, expects an error on `line` whose message contains `word`.
void expect_error(const std::string& text, int line, const std::string& word) {
  const Parsed p = parse(text);
  INFO("text:\n" << text);
  REQUIRE_FALSE(p.ok);
  INFO("message: " << p.err.to_string());
  CHECK(p.err.file == "t.scene");
  CHECK(p.err.line == line);
  CHECK(p.err.message.find(word) != std::string::npos);
  CHECK(p.err.to_string().rfind("t.scene:" + std::to_string(line) + ": ", 0) == 0);
}

// Parses (must succeed), then builds the world; expects that to fail on `line` with `word`.
void expect_world_error(const std::string& text, int line, const std::string& word) {
  const Parsed p = parse(text);
  REQUIRE_MESSAGE(p.ok, p.err.to_string());
  SceneError err;
  REQUIRE_FALSE(check_scene(p.scene, p.lines, err));
  INFO("message: " << err.to_string());
  CHECK(err.line == line);
  CHECK(err.message.find(word) != std::string::npos);
}

}  // namespace

TEST_CASE("a valid scene parses and builds") {
  const Parsed p = parse(kHead + "box 0 0 2 2\n");
  REQUIRE_MESSAGE(p.ok, p.err.to_string());
  CHECK(p.scene.dim == 2);
  CHECK(p.scene.name == "t.scene");
  CHECK(p.scene.obstacles.size() == 1);
  CHECK(p.scene.obstacles[0].line == 7);
  CHECK(p.lines.start == 5);
  CHECK(p.lines.goal == 6);
  SceneError err;
  CHECK_MESSAGE(check_scene(p.scene, p.lines, err), err.to_string());
}

TEST_CASE("header errors") {
  expect_error("dim 2\n", 1, "header");
  expect_error("\n# a comment first is fine\nbounds 0 0 1 1\n", 3, "header");
  expect_error("", 1, "header");
  expect_error("ibrrt-scene 2\n", 1, "version");
  expect_error("ibrrt-scene\n", 1, "version");
  expect_error("ibrrt-scene 1 extra\n", 1, "extra");
  expect_error(kHead + "ibrrt-scene 1\n", 7, "duplicate");
  CHECK(parse("# comment before the header\n" + kHead).ok);
}

TEST_CASE("missing or bad dim") {
  expect_error("ibrrt-scene 1\nbounds 0 0 1 1\n", 2, "dim");
  expect_error("ibrrt-scene 1\n# only a comment\n", 2, "dim");
  expect_error("ibrrt-scene 1\ndim 4\n", 2, "dim");
  expect_error("ibrrt-scene 1\ndim\n", 2, "dim");
  expect_error("ibrrt-scene 1\ndim 2\ndim 2\n", 3, "duplicate");
}

TEST_CASE("missing scene-wide lines are reported at the last line") {
  expect_error("ibrrt-scene 1\ndim 2\nstart 0 0\ngoal 1 1\n", 4, "bounds");
  expect_error("ibrrt-scene 1\ndim 2\nbounds 0 0 2 2\ngoal 1 1\n", 4, "start");
  expect_error("ibrrt-scene 1\ndim 2\nbounds 0 0 2 2\nstart 1 1", 4, "goal");
  expect_error(kHead + "start 0 0\n", 7, "duplicate");
}

TEST_CASE("unknown keyword") {
  expect_error(kHead + "cube 0 0 1\n", 7, "unknown keyword");
  expect_error(kHead + "\n\nBOX 0 0 1 1\n", 9, "unknown keyword");
  expect_error(kHead + "robot wheel\n", 7, "duplicate");
  expect_error("ibrrt-scene 1\ndim 2\nrobot wheel\n", 3, "unknown kind");
}

TEST_CASE("missing field") {
  expect_error(kHead + "box 0 0 1\n", 7, "missing SY");
  expect_error(kHead + "sphere 0 0\n", 7, "missing R");
  expect_error(kHead + "capsule 0 0 1 1\n", 7, "missing R");
  expect_error(kHead + "obox 0 0 1 1\n", 7, "missing ANGLE_DEG");
  expect_error(kHead + "polygon 3 0 0 1 0 1\n", 7, "missing Y3");
  expect_error(kHead + "polygon\n", 7, "missing N");
  expect_error("ibrrt-scene 1\ndim 3\nbounds 0 0 0 1 1\n", 3, "missing HIZ");
  expect_error("ibrrt-scene 1\ndim 2\nbounds 0 0 1 1\nstart 0\n", 4, "missing Y");
  expect_error("ibrrt-scene 1\ndim 3\nrobot box 1 1\n", 3, "missing SZ");
  expect_error("ibrrt-scene 1\ndim 2\nrobot sphere\n", 3, "missing R");
}

TEST_CASE("extra field") {
  expect_error(kHead + "box 0 0 1 1 1\n", 7, "extra field '1'");
  expect_error(kHead + "sphere 0 0 1 2\n", 7, "extra");
  expect_error(kHead + "polygon 3 0 0 1 0 1 1 5\n", 7, "extra");
  expect_error("ibrrt-scene 1\ndim 2\nbounds 0 0 1 1 1\n", 3, "extra");
  expect_error("ibrrt-scene 1\ndim 2\nrobot point 1\n", 3, "extra");
  expect_error("ibrrt-scene 1\ndim 2 3\n", 2, "extra");
  // A comment is not a field.
  CHECK(parse(kHead + "box 0 0 1 1 # 5\n").ok);
}

TEST_CASE("numbers that are not numbers or not finite") {
  expect_error(kHead + "box 0 0 abc 1\n", 7, "not a number");
  expect_error(kHead + "box 0 0 1x 1\n", 7, "not a number");
  expect_error(kHead + "box inf 0 1 1\n", 7, "not a finite number");
  expect_error(kHead + "box 0 nan 1 1\n", 7, "not a finite number");
  expect_error(kHead + "box 0 0 1e999 1\n", 7, "not a finite number");
  expect_error(kHead + "box 0 0 -inf 1\n", 7, "not a finite number");
  expect_error("ibrrt-scene 1\ndim 2\nbounds 0 0 inf 1\n", 3, "finite");
  expect_error("ibrrt-scene 1\ndim 2\nstart nan 0\n", 3, "finite");
  expect_error(kHead + "polygon 3.5 0 0 1 0 1 1\n", 7, "whole number");
  // Leading '+' and exponents are numbers.
  CHECK(parse(kHead + "box +1 -1e0 1.5E0 2\n").ok);
}

TEST_CASE("non-positive sizes") {
  expect_error(kHead + "box 0 0 0 1\n", 7, "SX must be positive");
  expect_error(kHead + "box 0 0 1 -2\n", 7, "SY must be positive");
  expect_error(kHead + "sphere 0 0 0\n", 7, "R must be positive");
  expect_error(kHead + "capsule 0 0 1 1 -1\n", 7, "R must be positive");
  expect_error(kHead + "obox 0 0 1 0 30\n", 7, "SY must be positive");
  expect_error("ibrrt-scene 1\ndim 2\nrobot sphere 0\n", 3, "positive");
  expect_error("ibrrt-scene 1\ndim 2\nrobot box 1 0\n", 3, "positive");
  expect_error("ibrrt-scene 1\ndim 2\nbounds 0 0 0 1\n", 3, "less than");
  expect_error("ibrrt-scene 1\ndim 2\nbounds 0 2 1 1\n", 3, "less than");
}

TEST_CASE("polytope counts and dimensions") {
  expect_error(kHead + "polygon 2 0 0 1 1\n", 7, "N must be in");
  expect_error(kHead + "polygon 2000 0 0\n", 7, "N must be in");
  expect_error(kHead + "polyhedron 4 0 0 0 1 0 0 0 1 0 0 0 1\n", 7, "3D only");
  expect_error("ibrrt-scene 1\ndim 3\npolygon 3 0 0 1 0 1 1\n", 3, "2D only");
  expect_error("ibrrt-scene 1\ndim 3\nobox 0 0 0 1 1 1 0 0 0 0\n", 3, "zero length");
}

TEST_CASE("start or goal outside the bounds") {
  expect_error("ibrrt-scene 1\ndim 2\nbounds -10 -10 10 10\nstart -11 0\ngoal 1 1\n", 4,
               "start (-11, 0) is outside the bounds");
  expect_error("ibrrt-scene 1\ndim 2\nbounds -10 -10 10 10\nstart 0 0\ngoal 1 10.5\n", 5,
               "goal (1, 10.5) is outside");
  // Order of lines does not matter: start before bounds still reports the start's line.
  expect_error("ibrrt-scene 1\ndim 3\nstart 0 0 20\ngoal 0 0 0\nbounds -1 -1 -1 1 1 1\n", 3,
               "outside");
  // The bounds are closed.
  CHECK(parse("ibrrt-scene 1\ndim 2\nbounds 0 0 1 1\nstart 0 0\ngoal 1 1\n").ok);
}

TEST_CASE("start or goal in collision (found when building the world)") {
  expect_world_error(kHead + "box -8 -8 1 1\n", 5, "start (-8, -8) is in collision");
  expect_world_error(kHead + "sphere 8 7 1.5\n", 6, "goal (8, 8) is in collision");
  // Closed obstacles: touching is a collision.
  expect_world_error(kHead + "box -7 -8 2 2\n", 5, "collision");
  // A robot with extent collides where a point would not.
  const std::string disc =
      "ibrrt-scene 1\ndim 2\nbounds -10 -10 10 10\nrobot sphere 1.5\nstart -8 -8\ngoal 8 8\n"
      "box -6 -8 1 1\n";
  expect_world_error(disc, 5, "collision");
  const std::string point_robot = kHead + "box -6 -8 1 1\n";
  const Parsed p = parse(point_robot);
  REQUIRE(p.ok);
  SceneError err;
  CHECK_MESSAGE(check_scene(p.scene, p.lines, err), err.to_string());
}

TEST_CASE("more obstacles than the host capacity") {
  std::string text = kHead;
  text.reserve(text.size() + 20 * (kMaxSceneObstacles + 1));
  for (int i = 0; i <= kMaxSceneObstacles; ++i) text += "box 0 0 1 1\n";
  expect_error(text, 6 + kMaxSceneObstacles + 1, "too many obstacles");
  // Exactly the capacity is accepted.
  text.resize(text.size() - std::string("box 0 0 1 1\n").size());
  const Parsed p = parse(text);
  CHECK_MESSAGE(p.ok, p.err.to_string());
  CHECK(p.scene.obstacles.size() == static_cast<std::size_t>(kMaxSceneObstacles));
}

// fuzz_scene (regress-scene-obox-huge-angle): ANGLE_DEG * pi overflowed for angles near the
// double range, and the rotation came out NaN. The angle is reduced modulo 360 first.
TEST_CASE("obox angles of any size give the rotation of the angle modulo 360") {
  for (const char* angle : {"1e308", "-1e308", "1.7976931348623157e308", "450", "-270"}) {
    INFO(angle);
    const Parsed p = parse(kHead + "obox 1 2 3 4 " + angle + "\n");
    REQUIRE_MESSAGE(p.ok, p.err.to_string());
    const double deg = std::fmod(std::strtod(angle, nullptr), 360.0) * (std::numbers::pi / 180.0);
    const double* r = p.scene.obstacles[0].rotation;
    for (int i = 0; i < 9; ++i) CHECK(std::isfinite(r[i]));
    CHECK(r[0] == doctest::Approx(std::cos(deg)));
    CHECK(r[3] == doctest::Approx(std::sin(deg)));
  }
}

TEST_CASE("every shape syntax parses to the values it names") {
  const std::string text2 = kHead +
                            "box 1 2 3 4\n"
                            "obox 1 2 3 4 90\n"
                            "sphere -1 -2 0.5\n"
                            "capsule 0 0 2 4 0.25\n"
                            "polygon 3 0 0 1 0 0 1\n";
  const Parsed p = parse(text2);
  REQUIRE_MESSAGE(p.ok, p.err.to_string());
  REQUIRE(p.scene.obstacles.size() == 5);
  const auto& o = p.scene.obstacles;
  CHECK(o[0].kind == ShapeDesc::Kind::box);
  CHECK(o[0].center[0] == 1);
  CHECK(o[0].center[1] == 2);
  CHECK(o[0].size[0] == 3);
  CHECK(o[0].size[1] == 4);
  CHECK(o[1].kind == ShapeDesc::Kind::oriented_box);
  // 90 degrees: the box's x axis is the world's y axis.
  CHECK(o[1].rotation[0] == doctest::Approx(0).epsilon(1e-12));
  CHECK(o[1].rotation[1] == doctest::Approx(-1));
  CHECK(o[1].rotation[3] == doctest::Approx(1));
  CHECK(o[1].rotation[4] == doctest::Approx(0).epsilon(1e-12));
  CHECK(o[2].kind == ShapeDesc::Kind::sphere);
  CHECK(o[2].radius == 0.5);
  CHECK(o[3].kind == ShapeDesc::Kind::capsule);
  CHECK(o[3].b[1] == 4);
  CHECK(o[3].center[0] == 1);
  CHECK(o[3].center[1] == 2);
  CHECK(o[3].radius == 0.25);
  CHECK(o[4].kind == ShapeDesc::Kind::polytope);
  CHECK(o[4].vertices == std::vector<double>{0, 0, 1, 0, 0, 1});
  for (std::size_t i = 0; i < o.size(); ++i) CHECK(o[i].line == static_cast<int>(7 + i));

  const std::string text3 =
      "ibrrt-scene 1\ndim 3\nbounds 0 0 0 10 10 10\nrobot box 1 2 3\nstart 1 1 1\ngoal 9 9 9\n"
      "box 5 5 5 1 1 1\n"
      // 90 degrees about z, written unnormalised: (0, 0, 1, 1).
      "obox 5 5 2 2 1 1 0 0 1 1\n"
      "sphere 2 8 5 1\n"
      "capsule 1 5 5 4 5 5 0.5\n"
      "polyhedron 4 6 6 6 7 6 6 6 7 6 6 6 7\n";
  const Parsed q = parse(text3);
  REQUIRE_MESSAGE(q.ok, q.err.to_string());
  CHECK(q.scene.dim == 3);
  CHECK(q.scene.robot == SceneDesc::RobotKind::box);
  CHECK(q.scene.robot_size[2] == 3);
  REQUIRE(q.scene.obstacles.size() == 5);
  const double* r = q.scene.obstacles[1].rotation;
  const double want[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};
  for (int i = 0; i < 9; ++i) CHECK(r[i] == doctest::Approx(want[i]).epsilon(1e-12));
  CHECK(q.scene.obstacles[4].vertices.size() == 12);

  SceneError err;
  CHECK_MESSAGE(check_scene(p.scene, p.lines, err), err.to_string());
  CHECK_MESSAGE(check_scene(q.scene, q.lines, err), err.to_string());
}

TEST_CASE("comments are kept, and '# optimum' is read") {
  const Parsed p = parse("# first\n" + kHead + "# optimum 12.5\nbox 0 0 1 1 # trailing\n");
  REQUIRE(p.ok);
  CHECK(p.scene.optimum == 12.5);
  REQUIRE(p.scene.comments.size() == 3);
  CHECK(p.scene.comments[0] == "first");
  CHECK(p.scene.comments[1] == "optimum 12.5");
  CHECK(p.scene.comments[2] == "trailing");
  CHECK(parse(kHead).scene.optimum == -1);
  // CRLF line ends are fine.
  CHECK(parse("ibrrt-scene 1\r\ndim 2\r\nbounds 0 0 1 1\r\nstart 0 0\r\ngoal 1 1\r\n").ok);
}

namespace {

void check_same(const SceneDesc& a, const SceneDesc& b) {
  CHECK(a.dim == b.dim);
  for (int i = 0; i < 3; ++i) {
    CHECK(a.lo[i] == b.lo[i]);
    CHECK(a.hi[i] == b.hi[i]);
    CHECK(a.start[i] == b.start[i]);
    CHECK(a.goal[i] == b.goal[i]);
    CHECK(a.robot_size[i] == b.robot_size[i]);
  }
  CHECK(a.robot == b.robot);
  CHECK(a.robot_radius == b.robot_radius);
  CHECK(a.optimum == b.optimum);
  CHECK(a.comments == b.comments);
  REQUIRE(a.obstacles.size() == b.obstacles.size());
  for (std::size_t k = 0; k < a.obstacles.size(); ++k) {
    const ShapeDesc& x = a.obstacles[k];
    const ShapeDesc& y = b.obstacles[k];
    CHECK(x.kind == y.kind);
    CHECK(x.radius == y.radius);
    CHECK(x.vertices == y.vertices);
    for (int i = 0; i < 3; ++i) {
      CHECK(x.center[i] == doctest::Approx(y.center[i]).epsilon(1e-15));
      CHECK(x.size[i] == y.size[i]);
      CHECK(x.a[i] == y.a[i]);
      CHECK(x.b[i] == y.b[i]);
    }
    // Rotations go through an angle or a quaternion: equal to rounding.
    for (int i = 0; i < 9; ++i) CHECK(std::abs(x.rotation[i] - y.rotation[i]) < 1e-12);
  }
}

}  // namespace

TEST_CASE("write_scene round-trips through parse_scene") {
  const std::string texts[] = {
      "# a comment\n# optimum 3.25\n" + kHead +
          "box 1 2 3 4\nobox 1.1 2.2 3.3 4.4 -37.5\nsphere -1 -2 0.1\ncapsule 0 0 2 4 0.25\n"
          "polygon 4 0 0 1 0 1 1 0 1\n",
      "ibrrt-scene 1\ndim 3\nbounds -1 -2 -3 1 2 3\nrobot sphere 0.125\nstart 0 0 0\n"
      "goal 0.5 0.5 0.5\nbox 0.1 0.2 0.3 0.01 0.02 0.03\n"
      "obox 0 1 0 0.3 0.2 0.1 0.1 0.7 -0.2 0.5\nobox 0 1 0 0.3 0.2 0.1 1 0 0 0\n"
      "obox 0 1 0 0.3 0.2 0.1 0 1 0 0\nobox 0 1 0 0.3 0.2 0.1 0 0 1 0\n"
      "sphere 0 0 1 0.7\ncapsule 0 0 0 1 1 1 0.3\n"
      "polyhedron 4 0 0 0 1 0 0 0 1 0 0 0 1\n",
      "ibrrt-scene 1\ndim 2\nbounds 0 0 1e6 1e-3\nrobot box 0.1 1e-4\nstart 1 0\ngoal 3 1e-3\n",
  };
  for (const std::string& text : texts) {
    const Parsed a = parse(text, "a");
    REQUIRE_MESSAGE(a.ok, a.err.to_string());
    const std::string written = write_scene(a.scene);
    INFO("written:\n" << written);
    const Parsed b = parse(written, "a");
    REQUIRE_MESSAGE(b.ok, b.err.to_string());
    check_same(a.scene, b.scene);
  }
  // A scene built in code with an optimum and no comments gets a "# optimum" line.
  SceneDesc s = parse(kHead, "x").scene;
  s.optimum = 7.5;
  const Parsed c = parse(write_scene(s));
  REQUIRE(c.ok);
  CHECK(c.scene.optimum == 7.5);
}

TEST_CASE("builtin scenes load and build") {
  REQUIRE(builtin_scenes().size() >= 2);
  bool has_3d = false;
  for (const BuiltinScene& b : builtin_scenes()) {
    const std::string name = std::string("builtin:") + b.name;
    SceneDesc s;
    SceneLines lines;
    SceneError err;
    REQUIRE_MESSAGE(load_scene(name, s, lines, err), err.to_string());
    CHECK(s.name == name);
    CHECK_MESSAGE(check_scene(s, lines, err), err.to_string());
    has_3d = has_3d || s.dim == 3;
  }
  CHECK(has_3d);

  SceneDesc a;
  SceneError err;
  REQUIRE(load_scene("builtin:cluttered-a", a, err));
  CHECK(a.dim == 2);
  CHECK(a.optimum == doctest::Approx(92.4647));
  CHECK(a.obstacles.size() == 11);
  CHECK(a.start[0] == -15);
  CHECK(a.start[1] == -60);
  CHECK(a.goal[0] == 25);
  CHECK(a.goal[1] == -75);
  CHECK(a.lo[0] == -100);
  CHECK(a.hi[1] == 100);
  CHECK(a.robot == SceneDesc::RobotKind::point);

  CHECK_FALSE(load_scene("builtin:no-such-scene", a, err));
  CHECK(err.message.find("unknown builtin") != std::string::npos);
  CHECK(err.message.find("builtin:cluttered-a") != std::string::npos);
}

TEST_CASE("load_scene reads files and reports unreadable ones") {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string path = (dir / "ibrrt_test_scene_load.scene").string();
  {
    std::ofstream out(path);
    out << kHead << "box 0 0 1 1\nbox 0 0 1\n";
  }
  SceneDesc s;
  SceneError err;
  CHECK_FALSE(load_scene(path, s, err));
  CHECK(err.to_string() == path + ":8: box: missing SY (expected: box CX CY SX SY)");
  std::filesystem::remove(path);
  CHECK_FALSE(load_scene(path, s, err));
  CHECK(err.file == path);
  CHECK(err.message.find("cannot open") != std::string::npos);
}

TEST_CASE("cylinder: cap centres and radius, 3D only, built exactly, written back") {
  const std::string head3 =
      "ibrrt-scene 1\n"                // 1
      "dim 3\n"                        // 2
      "bounds -10 -10 -10 10 10 10\n"  // 3
      "start -8 -8 -8\n"               // 4
      "goal 8 8 8\n";                  // 5
  const Parsed p = parse(head3 + "cylinder 1 2 3 1 2 5 0.5\n");
  REQUIRE_MESSAGE(p.ok, p.err.to_string());
  REQUIRE(p.scene.obstacles.size() == 1);
  const ShapeDesc& c = p.scene.obstacles[0];
  CHECK(c.kind == ShapeDesc::Kind::cylinder);
  CHECK(c.line == 6);
  CHECK(c.a[2] == 3);
  CHECK(c.b[2] == 5);
  CHECK(c.center[2] == 4);
  CHECK(c.radius == 0.5);
  // Built exactly: a point 0.49 from the axis collides, 0.51 does not, nor one over a cap.
  HostWorld<3> world;
  SceneError err;
  REQUIRE_MESSAGE(build_world<3>(p.scene, p.lines, world, err), err.to_string());
  CHECK_FALSE(world.state_free(ibrrt::Vec<3>(1.49f, 2, 4)));
  CHECK(world.state_free(ibrrt::Vec<3>(1.51f, 2, 4)));
  CHECK(world.state_free(ibrrt::Vec<3>(1, 2, 5.01f)));
  CHECK(world.state_free(ibrrt::Vec<3>(1.4f, 2.4f, 4)));  // inside its box, outside it
  // Round trip.
  const Parsed back = parse(write_scene(p.scene));
  REQUIRE_MESSAGE(back.ok, back.err.to_string());
  CHECK(back.scene.obstacles[0].kind == ShapeDesc::Kind::cylinder);
  CHECK(back.scene.obstacles[0].radius == 0.5);
  CHECK(back.scene.obstacles[0].b[2] == 5);
  // Errors at the line.
  expect_error(kHead + "cylinder 0 0 1 1 0.5\n", 7, "cylinder is 3D only");
  expect_error(head3 + "cylinder 1 2 3 1 2 3 0.5\n", 6, "cap centres A and B coincide");
  expect_error(head3 + "cylinder 1 2 3 1 2 5 0\n", 6, "R must be positive");
  expect_error(head3 + "cylinder 1 2 3 1 2 5\n", 6, "missing R");
  expect_error(head3 + "cylinder 1 2 3 1 2 5 1 9\n", 6, "extra field '9'");
  expect_world_error(head3 + "cylinder -8 -8 -9 -8 -8 -7 0.5\n", 4,
                     "start (-8, -8, -8) is in collision");
}
