// ibrrt host port — SVG pictures of a scene, the planner's trees and the path. 2D scenes are
// drawn directly; 3D scenes as two orthographic views side by side (top: x-y, side: x-z).
// Each tree is one <path> with coordinates rounded to 2 decimals, so 100k nodes stay a few MB.
#pragma once

#include <string>
#include <vector>

#include "scene.hpp"

namespace ibrrt::host {

struct SvgDrawing {
  const SceneDesc* scene = nullptr;
  // Per tree (0 start, 1 goal): 6 doubles per edge, child x y z then parent x y z (z = 0 in 2D).
  std::vector<double> edges[2];
  // 3 doubles per path point, start first.
  std::vector<double> path;
};

std::string render_svg(const SvgDrawing& drawing);
// render_svg into a file; false and a message when the file cannot be written.
bool write_svg(const std::string& file, const SvgDrawing& drawing, std::string& err);

}  // namespace ibrrt::host
