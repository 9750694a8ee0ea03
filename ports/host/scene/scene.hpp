// ibrrt host port — scenes: the v1 text format, parsed into a SceneDesc, and built into a World.
// Host-side code: std::vector and std::string are fine here (lib/ never sees them).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ibrrt::host {

// One obstacle as the scene file gives it (always 3 components; z unused in 2D).
struct ShapeDesc {
  enum class Kind { box, oriented_box, sphere, capsule, polytope, cylinder } kind = Kind::box;
  double center[3] = {0, 0, 0};
  double size[3] = {0, 0, 0};                        // box / oriented_box: full side lengths
  double rotation[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  // oriented_box: row-major, columns = axes
  double radius = 0;                                 // sphere, capsule, cylinder
  double a[3] = {0, 0, 0}, b[3] = {0, 0, 0};         // capsule end points, cylinder cap centres
  std::vector<double> vertices;                      // polytope: dim values per vertex
  int line = 0;                                      // source line, for messages
};

struct SceneDesc {
  int dim = 2;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  enum class RobotKind { point, sphere, box } robot = RobotKind::point;
  double robot_radius = 0;
  double robot_size[3] = {0, 0, 0};
  double start[3] = {0, 0, 0}, goal[3] = {0, 0, 0};
  std::vector<ShapeDesc> obstacles;
  std::vector<std::string> comments;  // "# ..." lines kept for round trips (e.g. "optimum 92.46")
  double optimum = -1;                // from a "# optimum <value>" comment, -1 if none
  std::string name;                   // file name or builtin:NAME
};

// "FILE:LINE: what is wrong", as the CLI prints it.
struct SceneError {
  std::string file;
  int line = 0;
  std::string message;
  std::string to_string() const { return file + ":" + std::to_string(line) + ": " + message; }
};

// Parses text (named `name` in messages). Returns false and fills err on the first problem.
bool parse_scene(const std::string& text, const std::string& name, SceneDesc& out, SceneError& err);
// Reads a file or a builtin:NAME scene.
bool load_scene(const std::string& path_or_builtin, SceneDesc& out, SceneError& err);
// Writes the v1 text form (round-trips through parse_scene).
std::string write_scene(const SceneDesc& scene);

}  // namespace ibrrt::host
