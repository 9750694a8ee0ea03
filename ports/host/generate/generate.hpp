// ibrrt host port — scene families made from a seed, for robustness benchmarks over many scenes.
//
// A fixed benchmark shows what its few scenes show; the failures that matter to a user (a tree
// starved in a pocket, a slot too narrow for the near radius) appear on some scenes of a family
// and not on others, so the tool generates whole families. Every family is deterministic in its
// seed and options, lives in [0, 100]^dim, and enforces a minimum gap g: between any two
// obstacles, and between an obstacle and the bounds, the free gap the robot sees (distance minus
// the robot's diameter) is either closed (<= 0) or at least g. A candidate obstacle that would
// leave a narrower gap is moved onto the wall it nearly touches or dropped, so no gap is a
// sliver by accident; the families that make narrow passages on purpose (slots, openings) make
// them at least g wide, unless g is 0 (the `gap0` variants of the robustness benchmark).
// Where an exact solver applies (2D point robot among boxes: the visibility graph; 3D walls with
// holes), the scene carries its `# optimum`, or says that start and goal are not connected.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace ibrrt::host {

struct GenerateOptions {
  std::string family;  // clutter, pocket, bugtrap, maze, slits, forest
  int dim = 2;         // 2 or 3 (maze: 2 only)
  std::uint64_t seed = 1;
  double min_gap = 1;  // g, in scene units (the default is 1 % of the extent, 100)
  int count = -1;      // obstacles (clutter, forest, pocket's clutter); -1: family default
  double size_lo = -1, size_hi = -1;  // clutter box sides / forest radii; -1: family default
  double robot_radius = -1;           // > 0: a sphere robot; 0: a point; -1: family default
  int gaps = 2;                       // pocket: openings in the room's walls (0: a closed pocket)
  int walls = 3;                      // slits: walls across x
  int cells = 6;                      // maze: cells per side
  double loops = 0;                   // maze: share of inner walls removed after the perfect maze
};

// The families and one line on each, for --help.
const std::vector<std::pair<std::string, std::string>>& generate_families();

// Makes the scene; false and a message for unknown families or options out of range.
bool generate_scene(const GenerateOptions& options, SceneDesc& out, std::string& message);

// The exact optimum, where a solver applies, as scene comments: "optimum C", or
// "no path: start and goal are not connected (exact solver)", or "optimum unknown: why".
// Returns +1 connected with a known optimum, 0 unknown, -1 proven not connected.
int annotate_optimum(SceneDesc& scene);

}  // namespace ibrrt::host
