// The MotionBenchMaker importer (ports/host mbm.hpp): the YAML subset parser, the collision
// objects of the five scenes in data/benchmarks/motion_bench_maker (counts, shapes, a rotated
// corner computed independently, start and goal free, the queries not straight lines), the
// scenes in ports/host/scenes/mbm-*.scene being what the importer writes, every refused input
// with its FILE:LINE message, and `ibrrt import mbm` / `ibrrt plan` end to end.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "import/mbm.hpp"
#include "scene/scene.hpp"
#include "scene/world_builder.hpp"
#include "support/cli.hpp"

using namespace ibrrt::host;
using namespace ibrrt::test;

namespace {

const std::string kMbmDir = std::string(IBRRT_DATA_DIR) + "/benchmarks/motion_bench_maker/";

YamlNode yaml(const std::string& text) {
  YamlNode root;
  SceneError err;
  REQUIRE_MESSAGE(parse_yaml_subset(text, "t.yaml", root, err), err.to_string());
  return root;
}

std::string yaml_error(const std::string& text) {
  YamlNode root;
  SceneError err;
  CHECK_FALSE(parse_yaml_subset(text, "t.yaml", root, err));
  return err.to_string();
}

SceneDesc import(const std::string& scene) {
  SceneDesc out;
  SceneError err;
  MbmOptions options;
  REQUIRE_MESSAGE(import_mbm(kMbmDir + scene + ".yaml", options, out, err), err.to_string());
  return out;
}

std::string mbm_error(const std::string& text, const std::string& name = "scene_box.yaml") {
  SceneDesc out;
  SceneError err;
  CHECK_FALSE(parse_mbm(text, name, MbmOptions{}, out, err));
  return err.to_string();
}

int count(const SceneDesc& s, ShapeDesc::Kind k) {
  int n = 0;
  for (const ShapeDesc& o : s.obstacles) n += o.kind == k;
  return n;
}

// One collision object of one box primitive, with the given lines for dimensions and pose.
std::string one_object(const std::string& type, const std::string& dims,
                       const std::string& position, const std::string& orientation) {
  return "world:\n"
         "  collision_objects:\n"
         "    - header:\n"
         "        frame_id: base_link\n"
         "      id: thing\n"
         "      primitives:\n"
         "        - type: " +
         type +
         "\n"
         "          dimensions: " +
         dims +
         "\n"
         "      primitive_poses:\n"
         "        - position: " +
         position +
         "\n"
         "          orientation: " +
         orientation + "\n";
}

}  // namespace

TEST_CASE("the YAML subset: block mappings and sequences, flow sequences, scalars, comments") {
  const YamlNode root = yaml(
      "---  # a document marker, then a comment\n"
      "a: 1\n"
      "b:\n"
      "  c: 'quoted # not a comment'\n"
      "  d: [1, -2.5 , x]   # trailing comment\n"
      "e:\n"
      "- first\n"
      "- k: v\n"
      "  l: [ ]\n"
      "-\n"
      "  - nested\n"
      "f:\n"
      "    - g: 1\n"
      "      h:\n"
      "        i: \"two words\"\n"
      "\n"
      "# a comment line\n"
      "j: url:with:colons\n");
  REQUIRE(root.kind == YamlNode::Kind::mapping);
  REQUIRE(root.keys.size() == 5);
  CHECK(root.find("a")->value == "1");
  const YamlNode& b = *root.find("b");
  CHECK(b.find("c")->value == "quoted # not a comment");
  const YamlNode& d = *b.find("d");
  REQUIRE(d.kind == YamlNode::Kind::sequence);
  CHECK(d.flow);
  REQUIRE(d.items.size() == 3);
  CHECK(d.items[1].value == "-2.5");
  CHECK(d.items[2].value == "x");
  CHECK(d.line == 5);
  const YamlNode& e = *root.find("e");  // items at the key's own indentation
  REQUIRE(e.items.size() == 3);
  CHECK(e.items[0].value == "first");
  CHECK(e.items[1].find("k")->value == "v");
  CHECK(e.items[1].find("l")->items.empty());
  REQUIRE(e.items[2].kind == YamlNode::Kind::sequence);
  CHECK(e.items[2].items[0].value == "nested");
  const YamlNode& f = *root.find("f");
  REQUIRE(f.items.size() == 1);
  CHECK(f.items[0].find("g")->value == "1");
  CHECK(f.items[0].find("h")->find("i")->value == "two words");
  CHECK(f.items[0].find("h")->line == 15);
  CHECK(root.find("j")->value == "url:with:colons");
  CHECK(yaml("a: 1\r\nb: 2\r\n").find("b")->value == "2");  // CRLF
}

TEST_CASE("the YAML subset refuses what it does not read, at the line") {
  CHECK(yaml_error("a:\n\tb: 1\n") == "t.yaml:2: a tab in the indentation");
  CHECK(yaml_error("a: 1\na: 2\n") == "t.yaml:2: duplicate key 'a' (first on line 1)");
  CHECK(yaml_error("a: {x: 1}\n") == "t.yaml:1: flow mappings ('{...}') are not supported");
  CHECK(yaml_error("a: [1, 2\n") ==
        "t.yaml:1: an unterminated flow sequence (a ']' must end the line)");
  CHECK(yaml_error("a: [1, [2]]\n") == "t.yaml:1: nested flow collections are not supported");
  CHECK(yaml_error("a: [1, , 2]\n") == "t.yaml:1: an empty element in a flow sequence");
  CHECK(yaml_error("a: &x 1\n") ==
        "t.yaml:1: anchors, aliases and tags ('&', '*', '!') are not supported");
  CHECK(yaml_error("a: |\n  text\n") == "t.yaml:1: block scalars ('|' and '>') are not supported");
  CHECK(yaml_error("a: 1\n  b: 2\n") == "t.yaml:2: unexpected indentation");
  CHECK(yaml_error("a:\n  b: 1\n c: 2\n") == "t.yaml:3: unexpected indentation");
  CHECK(yaml_error("  a: 1\nb: 2\n") ==
        "t.yaml:2: unexpected indentation (this line is outside the document's top level)");
  CHECK(yaml_error("a: 1\n- b\n") ==
        "t.yaml:2: a sequence item ('- ') where a 'key: value' was expected");
  CHECK(yaml_error("a: 1\njust text\n") ==
        "t.yaml:2: expected 'key: value' or 'key:', not 'just text'");
  CHECK(yaml_error("a: b: c\n") == "t.yaml:1: a mapping cannot start after a key on the same line");
  CHECK(yaml_error("a: 'open\n") == "t.yaml:1: an unterminated quoted scalar");
  CHECK(yaml_error("a: 1\n---\nb: 2\n") ==
        "t.yaml:2: a second YAML document ('---') is not supported");
  CHECK(yaml_error("# only a comment\n\n") == "t.yaml:1: the file has no YAML content");
}

TEST_CASE("the five MotionBenchMaker scenes: counts and kinds of obstacles, exactly") {
  struct Expect {
    const char* name;
    int box, obox, cylinder;
  };
  for (const Expect& e : {Expect{"scene_bookshelf_small", 4, 0, 3},
                          Expect{"scene_bookshelf_tall", 6, 0, 9}, Expect{"scene_box", 5, 1, 1},
                          Expect{"scene_cage", 8, 0, 0}, Expect{"scene_table", 10, 0, 2}}) {
    INFO(e.name);
    const SceneDesc s = import(e.name);
    CHECK(s.dim == 3);
    CHECK(s.obstacles.size() == static_cast<std::size_t>(e.box + e.obox + e.cylinder));
    CHECK(count(s, ShapeDesc::Kind::box) == e.box);
    CHECK(count(s, ShapeDesc::Kind::oriented_box) == e.obox);
    CHECK(count(s, ShapeDesc::Kind::cylinder) == e.cylinder);
    CHECK(s.robot == SceneDesc::RobotKind::sphere);
    CHECK(s.robot_radius == kMbmRobotRadius);
    // Bounds: every obstacle's box with at least the margin to spare (the rounding only adds).
    for (const ShapeDesc& o : s.obstacles) {
      for (int i = 0; i < 3; ++i) {
        double reach = o.radius;
        if (o.kind == ShapeDesc::Kind::box || o.kind == ShapeDesc::Kind::oriented_box) {
          reach = 0;
          for (int j = 0; j < 3; ++j) reach += std::fabs(o.rotation[i * 3 + j]) * o.size[j] / 2;
        } else {
          reach = std::fabs(o.b[i] - o.a[i]) / 2 + o.radius;  // >= the exact reach
        }
        CHECK(o.center[i] - reach >= s.lo[i] + kMbmMargin - 1e-9);
        CHECK(o.center[i] + reach <= s.hi[i] - kMbmMargin + 1e-9);
      }
    }
    // Start and goal are free for the sphere robot, and the straight line between them is not:
    // the query asks for a way round.
    HostWorld<3> world;
    SceneError err;
    REQUIRE_MESSAGE(build_world<3>(s, SceneLines{}, world, err), err.to_string());
    CHECK(world.state_free(to_vec<3>(s.start)));
    CHECK(world.state_free(to_vec<3>(s.goal)));
    CHECK_FALSE(world.motion_free(to_vec<3>(s.start), to_vec<3>(s.goal)));
    // And round-trips through the v1 text.
    SceneDesc back;
    REQUIRE_MESSAGE(parse_scene(write_scene(s), "back.scene", back, err), err.to_string());
    CHECK(back.obstacles.size() == s.obstacles.size());
  }
}

TEST_CASE("the box scene's tilted lid and can, transformed as MoveIt does") {
  const SceneDesc s = import("scene_box");
  // side_cap: [0.7, 0.7, 0.04] at (0.9, 0, 1.35), quaternion (0, 0.383, 0, 0.924) (not quite
  // unit: normalised). Its corner (+x, +y, +z) in the world, by Eigen's quaternion.
  const ShapeDesc* lid = nullptr;
  for (const ShapeDesc& o : s.obstacles) {
    if (o.kind == ShapeDesc::Kind::oriented_box) lid = &o;
  }
  REQUIRE(lid != nullptr);
  const Eigen::Quaterniond q = Eigen::Quaterniond(0.924, 0, 0.383, 0).normalized();
  const Eigen::Vector3d want =
      Eigen::Vector3d(0.9, 0, 1.35) + q * Eigen::Vector3d(0.35, 0.35, 0.02);
  Eigen::Vector3d got(lid->center[0], lid->center[1], lid->center[2]);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) got[i] += lid->rotation[i * 3 + j] * lid->size[j] / 2;
  }
  CHECK((got - want).norm() < 1e-12);
  // About 45 degrees about y: the corner sits well off the untilted one (1.25, 0.35, 1.37).
  CHECK((want - Eigen::Vector3d(1.25, 0.35, 1.37)).norm() > 0.1);
  // Can1: cylinder [0.14, 0.03] at (0.8, 0, 0.55), axis z: caps at z 0.48 and 0.62.
  const ShapeDesc& can = s.obstacles[0];
  REQUIRE(can.kind == ShapeDesc::Kind::cylinder);
  CHECK(can.radius == 0.03);
  CHECK(can.a[0] == 0.8);
  CHECK(can.a[2] == doctest::Approx(0.48).epsilon(1e-12));
  CHECK(can.b[2] == doctest::Approx(0.62).epsilon(1e-12));
}

TEST_CASE("a rotated cylinder, an object pose and the pose as a mapping") {
  // A cylinder turned 90 degrees about x: its axis is -y... (R e_z = (0, -1, 0)).
  const double h = std::sqrt(0.5);
  std::string text = one_object("cylinder", "[0.4, 0.1]", "[1, 2, 3]",
                                "[" + std::to_string(h) + ", 0, 0, " + std::to_string(h) + "]");
  SceneDesc s;
  SceneError err;
  MbmOptions options;
  options.have_start = options.have_goal = true;
  options.start[0] = -1;
  options.goal[0] = 3;
  REQUIRE_MESSAGE(parse_mbm(text, "other.yaml", options, s, err), err.to_string());
  REQUIRE(s.obstacles.size() == 1);
  const ShapeDesc& c = s.obstacles[0];
  CHECK(c.kind == ShapeDesc::Kind::cylinder);
  CHECK(c.a[1] == doctest::Approx(2.2).epsilon(1e-6));
  CHECK(c.b[1] == doctest::Approx(1.8).epsilon(1e-6));
  CHECK(c.a[0] == doctest::Approx(1));
  CHECK(c.a[2] == doctest::Approx(3));
  // An object pose in front of the primitive's, and positions as {x, y, z} mappings.
  text =
      "world:\n"
      "  collision_objects:\n"
      "  - id: moved\n"
      "    pose:\n"
      "      position: [1, 0, 0]\n"
      "      orientation: [0, 0, 0, 1]\n"
      "    primitives:\n"
      "    - type: box\n"
      "      dimensions: [1, 1, 1]\n"
      "    - type: sphere\n"
      "      dimensions: [0.5]\n"
      "    primitive_poses:\n"
      "    - position:\n"
      "        x: 0\n"
      "        y: 2\n"
      "        z: 0\n"
      "      orientation: [0, 0, 0, 1]\n"
      "    - position: [0, -2, 0]\n"
      "      orientation: [0, 0, 0, 1]\n";
  REQUIRE_MESSAGE(parse_mbm(text, "other.yaml", options, s, err), err.to_string());
  REQUIRE(s.obstacles.size() == 2);
  CHECK(s.obstacles[0].kind == ShapeDesc::Kind::box);
  CHECK(s.obstacles[0].center[0] == 1);
  CHECK(s.obstacles[0].center[1] == 2);
  CHECK(s.obstacles[1].kind == ShapeDesc::Kind::sphere);
  CHECK(s.obstacles[1].center[1] == -2);
}

TEST_CASE("bad MotionBenchMaker input gets FILE:LINE: what is wrong") {
  const std::string ok_q = "[0, 0, 0, 1]";
  CHECK(mbm_error(one_object("cone", "[0.1, 0.2]", "[1, 0, 1]", ok_q)) ==
        "scene_box.yaml:7: collision object 1 ('thing') primitive 1: unknown shape type 'cone' "
        "(box, cylinder and sphere are read; a cone has no exact support function here)");
  CHECK(mbm_error(one_object("box", "[0.1, 0.2]", "[1, 0, 1]", ok_q)) ==
        "scene_box.yaml:8: collision object 1 ('thing') primitive 1 box dimensions [x, y, z] "
        "needs 3 numbers, not 2");
  CHECK(mbm_error(one_object("cylinder", "[0.1, 0.2, 0.3]", "[1, 0, 1]", ok_q)) ==
        "scene_box.yaml:8: collision object 1 ('thing') primitive 1 cylinder dimensions "
        "[height, radius] needs 2 numbers, not 3");
  CHECK(mbm_error(one_object("box", "[0.1, -0.2, 0.3]", "[1, 0, 1]", ok_q)) ==
        "scene_box.yaml:8: collision object 1 ('thing') primitive 1 box dimensions must be "
        "positive");
  CHECK(mbm_error(one_object("box", "[0.1, 0.2, 0.3]", "[1, 0]", ok_q)) ==
        "scene_box.yaml:10: collision object 1 ('thing') primitive 1 pose position needs 3 "
        "numbers, not 2");
  CHECK(mbm_error(one_object("box", "[0.1, 0.2, 0.3]", "[1, 0, 1]", "[0, 0, 0.5, 1]")) ==
        "scene_box.yaml:11: collision object 1 ('thing') primitive 1 pose orientation: the "
        "quaternion [x, y, z, w] has length 1.11803, not 1 (to 1e-3)");
  CHECK(mbm_error(one_object("box", "[0.1, 0.2, 0.3]", "[1, 0, 1]", "[0, 0, 0, 0]")) ==
        "scene_box.yaml:11: collision object 1 ('thing') primitive 1 pose orientation: the "
        "quaternion [x, y, z, w] has length 0, not 1 (to 1e-3)");
  CHECK(mbm_error(one_object("box", "[0.1, 0.2, 0.3]", "[1, zero, 1]", ok_q)) ==
        "scene_box.yaml:10: collision object 1 ('thing') primitive 1 pose position: 'zero' is "
        "not a number");
  CHECK(mbm_error(one_object("box", "[0.1, 0.2, 1e999]", "[1, 0, 1]", ok_q)) ==
        "scene_box.yaml:8: collision object 1 ('thing') primitive 1 box dimensions [x, y, z]: "
        "'1e999' is not a finite number");
  CHECK(mbm_error("world:\n  collision_objects:\n\t- x\n") ==
        "scene_box.yaml:3: a tab in the indentation");
  CHECK(mbm_error("scene: 1\n") == "scene_box.yaml:1: the file: missing 'world'");
  CHECK(mbm_error("world:\n  collision_objects: []\n") ==
        "scene_box.yaml:2: world: collision_objects must be a non-empty list");
  std::string text = one_object("box", "[0.1, 0.2, 0.3]", "[1, 0, 1]", ok_q);
  CHECK(mbm_error(text + "        - position: [0, 0, 0]\n          orientation: [0, 0, 0, 1]\n") ==
        "scene_box.yaml:10: collision object 1 ('thing'): 1 primitives but 2 primitive_poses");
  CHECK(mbm_error(text + "      meshes: []\n") ==
        "scene_box.yaml:12: collision object 1 ('thing'): 'meshes' are not supported (only box, "
        "cylinder and sphere primitives)");
  const std::string second =
      "    - header:\n        frame_id: world\n      primitives:\n        - type: box\n"
      "          dimensions: [1, 1, 1]\n      primitive_poses:\n"
      "        - position: [5, 5, 5]\n          orientation: [0, 0, 0, 1]\n";
  CHECK(mbm_error(text + second) ==
        "scene_box.yaml:12: collision object 2: frame_id 'world' differs from 'base_link' (line "
        "3); the file gives no transform between frames");
  // Start or goal in collision (a box over the default start of scene_box, (0.2, 0, 0.8)).
  CHECK(mbm_error(one_object("box", "[0.1, 0.1, 0.1]", "[0.2, 0, 0.8]", ok_q)) ==
        "scene_box.yaml:0: the imported scene is unusable: start (0.2, 0, 0.8) is in collision");
  // No documented query for another file and no --start/--goal.
  CHECK(mbm_error(text, "mine.yaml") ==
        "mine.yaml:0: no documented start and goal for 'mine': give --start X Y Z and --goal X Y "
        "Z");
}

TEST_CASE("the committed mbm-*.scene files are what the importer writes") {
  for (const char* s : {"bookshelf_small", "bookshelf_tall", "box", "cage", "table"}) {
    INFO(s);
    SceneDesc scene;
    SceneError err;
    MbmOptions options;
    const std::string yaml_path =
        std::string("data/benchmarks/motion_bench_maker/scene_") + s + ".yaml";
    options.command = "ibrrt import mbm " + yaml_path;
    REQUIRE(import_mbm(std::string(IBRRT_SOURCE_DIR) + "/" + yaml_path, options, scene, err));
    const std::string file =
        read_file(std::string(IBRRT_SOURCE_DIR) + "/ports/host/scenes/mbm-" + s + ".scene");
    // The file is the importer's output plus the header lines that say where it comes from.
    CHECK(file.find(write_scene(scene).substr(std::string("ibrrt-scene 1\n").size())) !=
          std::string::npos);
    SceneDesc loaded;
    REQUIRE(load_scene(std::string(IBRRT_SOURCE_DIR) + "/ports/host/scenes/mbm-" + s + ".scene",
                       loaded, err));
    CHECK(loaded.obstacles.size() == scene.obstacles.size());
  }
}

#ifdef IBRRT_CLI

TEST_CASE("ibrrt import mbm: a scene on stdout, exit 2 with FILE:LINE on a broken file") {
  CliRun r = run_cli("import mbm '" + kMbmDir + "scene_cage.yaml'");
  CHECK(r.code == 0);
  SceneDesc s;
  SceneError err;
  CHECK_MESSAGE(parse_scene(r.out, "out.scene", s, err), err.to_string());
  CHECK(s.obstacles.size() == 8);

  const fs::path broken = temp_dir() / "broken.yaml";
  std::ofstream(broken) << one_object("torus", "[1, 2]", "[0, 0, 0]", "[0, 0, 0, 1]");
  r = run_cli("import mbm '" + broken.string() + "' --start 0 0 0 --goal 1 1 1");
  CHECK(r.code == 2);
  CHECK(r.err.rfind(broken.string() + ":7: ", 0) == 0);
  CHECK(r.err.find("unknown shape type 'torus'") != std::string::npos);
  CHECK(r.out.empty());

  r = run_cli("import mbm '" + kMbmDir + "scene_box.yaml' --start 0.8 0 0.55 --goal 0.2 0 0.8");
  CHECK(r.code == 2);
  CHECK(r.err.find("start (0.8, 0, 0.55) is in collision") != std::string::npos);
  r = run_cli("import mbm '" + kMbmDir + "scene_box.yaml' --start 0.8 0");
  CHECK(r.code == 2);
  CHECK(r.err.find("--start needs three numbers X Y Z") != std::string::npos);
  r = run_cli("import ppm x.ppm --start 1 2 3");
  CHECK(r.code == 2);
  CHECK(r.err.find("--start and --goal are for mbm") != std::string::npos);
}

TEST_CASE("ibrrt plan solves an imported MotionBenchMaker scene") {
  const CliRun r = run_cli("plan '" + std::string(IBRRT_SOURCE_DIR) +
                           "/ports/host/scenes/mbm-box.scene' --iterations 3000 --json");
  CHECK(r.code == 0);
  CHECK(r.out.find("\"status\":\"solved\"") != std::string::npos);
}

#endif
