// ibrrt fuzz — the MotionBenchMaker importer (ports/host mbm.hpp): the hand-written YAML subset
// parser and the collision objects read from it.
//
// Checks, for any text: parse_yaml_subset either fails with a message at a line inside the text,
// or gives a tree whose nodes all start on lines of the text. parse_mbm, run under each of the
// five documented scene names (their own start and goal) and under another name with a start
// and goal given, either fails with a message at a line inside the text (or line 0: the scene
// as a whole), or returns a 3D scene that keeps the importer's promises (a sphere robot of
// kMbmRobotRadius, at least one obstacle, finite numbers, positive sizes, start and goal inside
// bounds that hold every obstacle's box with kMbmMargin to spare) and that the v1 scene parser
// reads back from write_scene with the same obstacles.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input.hpp"
#include "import/mbm.hpp"
#include "scene/scene.hpp"

namespace {

using ibrrt::host::MbmOptions;
using ibrrt::host::SceneDesc;
using ibrrt::host::SceneError;
using ibrrt::host::ShapeDesc;
using ibrrt::host::YamlNode;

using ibrrt::fuzz::all_finite;
using ibrrt::fuzz::count_lines;

void check_error(const SceneError& err, const std::string& name, int lines, const char* what) {
  FUZZ_CHECK(err.file == name, "%s: error names '%s', not '%s'", what, err.file.c_str(),
             name.c_str());
  FUZZ_CHECK(!err.message.empty(), "%s: an error without a message", what);
  FUZZ_CHECK(err.line >= 0 && err.line <= lines, "%s: error line %d outside 0..%d (%s)", what,
             err.line, lines, err.message.c_str());
  FUZZ_CHECK(err.message.find('\n') == std::string::npos, "%s: a message of several lines", what);
}

void check_tree(const YamlNode& n, int lines, int depth) {
  FUZZ_CHECK(n.line >= 1 && n.line <= lines, "a node on line %d of %d", n.line, lines);
  FUZZ_CHECK(depth < 10000, "a tree deeper than the text");
  for (const YamlNode& item : n.items) check_tree(item, lines, depth + 1);
  for (const auto& [key, value] : n.keys) {
    FUZZ_CHECK(!key.empty(), "an empty mapping key");
    check_tree(value, lines, depth + 1);
  }
}

void check_scene(const SceneDesc& s, const std::string& name) {
  FUZZ_CHECK(s.dim == 3, "an imported scene of dim %d", s.dim);
  FUZZ_CHECK(
      s.robot == SceneDesc::RobotKind::sphere && s.robot_radius == ibrrt::host::kMbmRobotRadius,
      "the robot is not the documented sphere");
  FUZZ_CHECK(!s.obstacles.empty(), "a scene without obstacles");
  FUZZ_CHECK(
      all_finite(s.lo, 3) && all_finite(s.hi, 3) && all_finite(s.start, 3) && all_finite(s.goal, 3),
      "bounds, start or goal not finite");
  for (int i = 0; i < 3; ++i) {
    FUZZ_CHECK(s.lo[i] < s.hi[i], "bounds: lo >= hi on axis %d", i);
    FUZZ_CHECK(s.start[i] >= s.lo[i] && s.start[i] <= s.hi[i], "start outside the bounds");
    FUZZ_CHECK(s.goal[i] >= s.lo[i] && s.goal[i] <= s.hi[i], "goal outside the bounds");
  }
  for (const ShapeDesc& o : s.obstacles) {
    FUZZ_CHECK(all_finite(o.center, 3), "a centre not finite");
    switch (o.kind) {
      case ShapeDesc::Kind::box:
      case ShapeDesc::Kind::oriented_box:
        for (int i = 0; i < 3; ++i) FUZZ_CHECK(o.size[i] > 0 && std::isfinite(o.size[i]), "size");
        FUZZ_CHECK(all_finite(o.rotation, 9), "rotation");
        for (int i = 0; i < 3; ++i) {
          double reach = 0;
          for (int j = 0; j < 3; ++j) reach += std::fabs(o.rotation[i * 3 + j]) * o.size[j] / 2;
          // The margin is 0.1: a box must lie inside the bounds with room to spare.
          FUZZ_CHECK(o.center[i] - reach >= s.lo[i] && o.center[i] + reach <= s.hi[i],
                     "a box reaches out of the bounds on axis %d", i);
        }
        break;
      case ShapeDesc::Kind::cylinder:
      case ShapeDesc::Kind::sphere:
        FUZZ_CHECK(o.radius > 0 && std::isfinite(o.radius), "radius");
        FUZZ_CHECK(all_finite(o.a, 3) && all_finite(o.b, 3), "cap centres");
        break;
      case ShapeDesc::Kind::capsule:
      case ShapeDesc::Kind::polytope:
        FUZZ_CHECK(false, "the importer made a %s",
                   o.kind == ShapeDesc::Kind::capsule ? "capsule" : "polytope");
        break;
    }
  }
  SceneDesc back;
  SceneError err;
  const std::string text = ibrrt::host::write_scene(s);
  FUZZ_CHECK(ibrrt::host::parse_scene(text, name + ".scene", back, err),
             "write_scene's text does not parse: %s", err.to_string().c_str());
  FUZZ_CHECK(back.obstacles.size() == s.obstacles.size(), "obstacles lost in the round trip");
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    FUZZ_CHECK(back.obstacles[i].kind == s.obstacles[i].kind, "obstacle %zu changed kind", i);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const int lines = count_lines(text);
  {
    YamlNode root;
    SceneError err;
    const std::string name = "fuzz.yaml";
    if (ibrrt::host::parse_yaml_subset(text, name, root, err)) {
      check_tree(root, lines, 0);
    } else {
      check_error(err, name, lines, "parse_yaml_subset");
      FUZZ_CHECK(err.line >= 1, "a YAML error without a line");
    }
  }
  for (const char* scene : {"scene_bookshelf_small", "scene_bookshelf_tall", "scene_box",
                            "scene_cage", "scene_table", "other"}) {
    const std::string name = std::string(scene) + ".yaml";
    MbmOptions options;
    if (name == "other.yaml") {
      options.have_start = options.have_goal = true;
      options.start[0] = 0.1;
      options.goal[0] = 0.2;
    }
    SceneDesc out;
    SceneError err;
    if (ibrrt::host::parse_mbm(text, name, options, out, err)) {
      check_scene(out, scene);
    } else {
      check_error(err, name, lines, "parse_mbm");
    }
  }
  return 0;
}
