// ibrrt host port — SVG pictures of a scene, the planner's trees and the path. 2D scenes are
// drawn directly; 3D scenes as two orthographic views side by side (top: x-y, side: x-z).
// Coordinates are rounded to 2 decimals (of a pixel).
//
// Pictures that every viewer opens. XML parsers limit the length of a line or an attribute
// (libxml2, behind rsvg-convert and many viewers, refused a 10-million-character tree path), so:
//  - no line is longer than kSvgMaxLine characters: a tree is drawn as many <path> elements,
//    one per line, each ending before the bound; long point lists are wrapped inside their
//    attribute (a newline there is whitespace);
//  - a tree of more than SvgDrawing::max_edges edges (both trees together; default
//    kSvgDefaultMaxEdges, far more than an 800-pixel picture shows) is drawn in part, and the
//    picture's title and a caption under it say so and how: every edge with an end within
//    kSvgNearShare of the scene's longest side of the best path, up to half the budget (an even
//    sample of them beyond), and an even sample of the other edges in the rest of the budget.
//    "Near the path" is measured to points spaced half that distance along the path; an even
//    sample of m of L edges takes those at positions floor(i L / m), i = 0 .. m-1, in tree order,
//    so the same trees always give the same picture. The best path is always drawn whole.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace ibrrt::host {

inline constexpr std::size_t kSvgMaxLine = 4096;
inline constexpr std::size_t kSvgDefaultMaxEdges = 50000;
inline constexpr double kSvgNearShare = 0.02;

struct SvgDrawing {
  const SceneDesc* scene = nullptr;
  // Per tree (0 start, 1 goal): 6 doubles per edge, child x y z then parent x y z (z = 0 in 2D).
  std::vector<double> edges[2];
  // 3 doubles per path point, start first.
  std::vector<double> path;
  // Above this many edges the trees are drawn in part (see above); 0: always whole.
  std::size_t max_edges = kSvgDefaultMaxEdges;
};

std::string render_svg(const SvgDrawing& drawing);
// render_svg into a file; false and a message when the file cannot be written.
bool write_svg(const std::string& file, const SvgDrawing& drawing, std::string& err);

}  // namespace ibrrt::host
