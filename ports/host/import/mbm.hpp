// ibrrt host port — MotionBenchMaker scenes (KavrakiLab/motion_bench_maker, configs/scenes/*.yaml):
// MoveIt collision objects read into a v1 scene for a sphere robot (`ibrrt import mbm`).
//
// The file is YAML; this reader parses the subset such files use, by hand (no YAML library in
// the host tools for 5 small files): block mappings (`key: value`, `key:` and an indented
// block), block sequences (`- item`, also `- key: value` opening a mapping, and `key:` followed
// by `- ` items at the key's own indentation), single-line flow sequences of scalars (`[a, b]`),
// plain and quoted scalars, `#` comments, a leading `---`. Anything else (tabs in indentation,
// flow mappings `{...}`, nested flow sequences, anchors, aliases, tags, block scalars `|` `>`,
// duplicate keys) is refused with FILE:LINE.
//
// The scene: `world: collision_objects:` is a sequence of objects; each has `primitives`
// (`type: box` with `dimensions: [x, y, z]`, full side lengths; `type: cylinder` with
// `[height, radius]`, the axis along the primitive's local z; `type: sphere` with `[radius]`)
// and as many `primitive_poses` (`position: [x, y, z]`, `orientation: [x, y, z, w]`, a
// quaternion of unit length to 1e-3, normalised), in the frame of `header: frame_id`, which
// must be the same for every object. An object-level `pose` (newer MoveIt) is composed in
// front of its primitive poses. `meshes` and `planes` are refused (no exact convex shape here);
// other keys (`id`, `operation`, ...) are read and ignored. Shapes, exactly:
//   box, identity orientation   -> `box`
//   box, any other orientation  -> `obox` (3D, the rotation of the normalised quaternion)
//   cylinder                    -> `cylinder` between its two cap centres
//   sphere                      -> `sphere`
// Bounds: the obstacles' bounding box together with start and goal, grown by kMbmMargin on
// every side and rounded outward to whole centimetres. Robot: a sphere of radius kMbmRobotRadius
// (gripper-sized).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "scene/scene.hpp"

namespace ibrrt::host {

inline constexpr double kMbmRobotRadius = 0.04;    // m: a gripper-sized sphere
inline constexpr double kMbmMargin = 0.1;          // m: free space around everything, per side
inline constexpr double kMbmUnitTolerance = 1e-3;  // | |q| - 1 | allowed of an orientation

// A node of the YAML subset. Scalars keep their text (quotes removed).
struct YamlNode {
  enum class Kind { scalar, sequence, mapping } kind = Kind::scalar;
  std::string value;                                   // scalar
  std::vector<YamlNode> items;                         // sequence
  std::vector<std::pair<std::string, YamlNode>> keys;  // mapping, in file order
  int line = 0;                                        // where the node starts
  bool flow = false;                                   // a [a, b] sequence
  const YamlNode* find(const std::string& key) const;
};

// false and a FILE:LINE error on the first problem (`name` is FILE).
bool parse_yaml_subset(const std::string& text, const std::string& name, YamlNode& out,
                       SceneError& err);

struct MbmOptions {
  // Start and goal: given, or else the documented choice for the five MotionBenchMaker scenes
  // (by file name: scene_box.yaml, ...); another file without them is an error.
  bool have_start = false, have_goal = false;
  double start[3] = {0, 0, 0}, goal[3] = {0, 0, 0};
  std::string command;  // how the importer was called, for the scene's comments
};

// The documented start and goal of one of the five scenes (base name without ".yaml"), with a
// sentence saying what the query asks; false for another name.
bool mbm_default_query(const std::string& scene_name, double* start, double* goal,
                       std::string& description);

bool parse_mbm(const std::string& text, const std::string& name, const MbmOptions& options,
               SceneDesc& out, SceneError& err);
bool import_mbm(const std::string& path, const MbmOptions& options, SceneDesc& out,
                SceneError& err);

}  // namespace ibrrt::host
