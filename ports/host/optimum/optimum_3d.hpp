// ibrrt host port — exact optima of scenes (the cost the planners are measured against), and
// certified brackets where no exact method applies. Independent of the planners: reads only a
// SceneDesc.
//
// 2D: the visibility graph of visibility_graph.hpp (a point robot among closed convex polygons).
// An axis-aligned box robot is first reduced to a point: each obstacle grows by the robot
// (Minkowski sum, again a convex polygon).
//
// 3D: a point or box robot (boxes grown by the robot the same way) among closed axis-aligned
// boxes that form walls with rectangular holes, nested like a binary space partition:
//   - A wall of a chamber C (a box; the first one is the bounds) is the set of C's boxes that
//     share one extent [w0, w1] along an axis, strictly inside C's extent, such that every other
//     box of C lies on one side of it (below w0 or above w1) or reaches into its slab only where
//     the wall is solid (it is then cut at the slab: the union is unchanged), and what the
//     wall's boxes leave uncovered of C's cross-section is a set of disjoint rectangles: its
//     holes. The wall splits C into two chambers, decomposed in turn (of several candidates, the
//     wall leaving the least open). A chamber without a wall is a leaf: an empty box, or one
//     with "loose" boxes in it that form no wall.
//   - The free space is then the leaves and the holes' prisms, and two leaves meet only through a
//     hole, whose two faces must each lie in one leaf (else the scene is refused).
//   - A path from start to goal visits a sequence of leaves joined by holes, entering each hole
//     through one face and leaving through the other. Without the loose boxes every leaf is
//     convex, so a shortest path visits a simple path of the leaf graph (a "channel"), and its
//     length is at least the shortest polyline from the start to the goal through one point of
//     each face it crosses, in order: a convex problem (shortest_portal_path). The minimum over
//     all channels is a lower bound of the optimum, and the optimum itself when its polyline
//     keeps clear of the loose boxes (checked; otherwise the scene is refused): every segment of
//     it lies in one closed leaf or one closed hole prism, so it is a limit of free paths.
// Obstacles are closed, so the optimum is an infimum: the optimal polyline may run along a hole's
// edge or a wall's face, which no free path reaches but free paths approach. Box faces come
// from centre and size, so faces meant to coincide may differ by an ulp: coordinates within
// 1e-9 of the scene size are identified first.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "scene/world_builder.hpp"

namespace ibrrt::host {

using Point3 = std::array<double, 3>;

// A closed axis-aligned box; lo[i] == hi[i] is allowed (a face, an edge, a point).
struct Box3 {
  Point3 lo{};
  Point3 hi{};
};

struct PortalPath {
  double cost = 0;             // length of `points` (a feasible polyline)
  double lower = 0;            // certified: lower <= the minimum <= cost
  std::vector<Point3> points;  // start, one point in each portal, goal
  int iterations = 0;          // Newton iterations
  bool cut_off = false;        // stopped early: lower > cutoff
};

// The shortest polyline start, p_1 .. p_k, goal with every p_i in portals[i] (k may be 0): a convex
// problem. Solved by projected Newton (Bertsekas 1982) on the length with each segment smoothed
// as sqrt(|d|^2 + delta^2), delta shrunk stage by stage from 1e-3 to 1e-11 times the problem's
// size (where two portals touch, the minimum has a zero-length segment and a kink). `lower` is
// certified by Lagrangian duality (sum |d_j| = max over unit vectors u_j of sum u_j . d_j, so
// every such u gives a lower bound), not by the smoothing. Stops when cost - lower <= rel_tol *
// cost, or as soon as lower > cutoff (cut_off; for pruning many candidate channels).
PortalPath shortest_portal_path(const Point3& start, const Point3& goal,
                                std::span<const Box3> portals, double rel_tol = 1e-12,
                                double cutoff = -1);

// 3D: one wall the optimal path goes through (for pictures and reports).
struct WallCrossing {
  int axis = 0;  // the wall is across this axis, at [w0, w1] along it
  double w0 = 0, w1 = 0;
  Box3 chamber;             // the chamber it splits
  std::vector<Box3> boxes;  // its boxes (grown by a box robot: configuration space)
  Box3 hole;                // the hole taken (its prism)
  Point3 in{}, out{};       // where the path enters and leaves the hole
  int line = 0;             // the scene line of one of its boxes
};

struct ExactOptimum {
  double cost = 0;           // +infinity when start and goal are not connected
  std::vector<Point3> path;  // start .. goal (z = 0 in 2D); empty if no path
  const char* method = "";   // "visibility graph" or "wall-and-hole chambers"
  // 3D only: the decomposition, the work, and the walls crossed in order.
  std::size_t leaves = 0, walls = 0, holes = 0, channels = 0;
  double lower = 0;  // certified lower bound (3D: cost - lower <= 1e-9 cost)
  std::vector<WallCrossing> crossings;
};

// The exact optimum between the scene's start and goal, where one of the methods above applies.
// false and a FILE:LINE message naming what is out of reach (the robot line, an obstacle line,
// the start) otherwise. `lines` as returned by the parse_scene/load_scene of world_builder.hpp.
bool exact_optimum(const SceneDesc& scene, const SceneLines& lines, ExactOptimum& out,
                   SceneError& err);
// The 3D method alone (scene.dim must be 3).
bool optimal_path_3d(const SceneDesc& scene, const SceneLines& lines, ExactOptimum& out,
                     SceneError& err);

// Exact optima of two neighbouring problems that enclose the scene's: lower <= optimum <= upper.
//   2D: discs, capsules and a disc robot replaced by regular polygons with `sides` sides, inscribed
//       (smaller obstacles and robot: the lower bound) and circumscribed (the upper bound).
//   3D: a sphere robot replaced by its inscribed cube (lower) and its circumscribed cube (upper);
//       the obstacles must be boxes forming walls as above.
// For a scene with an exact optimum both are that optimum. upper is +infinity when the grown
// problem has no path.
struct OptimumBracket {
  double lower = 0, upper = 0;
};
bool optimum_bracket(const SceneDesc& scene, const SceneLines& lines, int sides,
                     OptimumBracket& out, SceneError& err);

}  // namespace ibrrt::host
