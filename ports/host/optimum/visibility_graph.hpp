// ibrrt host port — the exact 2D optimum for a point robot among closed convex polygons, by a
// visibility graph. Independent of the planners: it reads only a SceneDesc, so it can check them.
//
// What "optimum" means. Obstacles are closed and the planners count touching as a collision, so
// the free space F is open and the optimum is the infimum of the lengths of paths in F. That is
// the shortest path in the closure of F that passes every boundary point "from one side": at each
// point p of the path, the directions it arrives from and leaves along must lie in the closure of
// ONE connected arc of free directions around p. This single local rule covers the three cases
// that matter:
//   - sliding along an edge or touching a corner is allowed (the infimum is approached from F);
//   - two closed boxes sharing an edge form a wall: on the seam both half-planes are covered, so
//     no free arc is left (treating boxes one at a time as open would leak through the seam);
//   - two boxes touching only at a corner, diagonally, shut the gap: the free arcs there are two
//     opposite quadrants, and crossing from one to the other is refused (MovingAI's "no
//     double-corner passage", which the closed-box model gives by itself).
// The bounds are walls too: the planners sample inside [lo, hi].
//
// Method. Nodes are the start, the goal and the convex corners of the union (obstacle vertices
// with a free arc wider than pi; only there can a shortest path bend). An edge is valid iff the
// local rule holds at every contact point and at the midpoint of every stretch between contacts
// (split at every crossing with an obstacle boundary). A* with the Euclidean heuristic (Dijkstra
// with a consistent potential) runs over the graph, built lazily: a node's successors come from
// an angular sweep outward over a uniform grid, which stops once obstacles nearer than the sweep
// radius hide every direction, and keeps only edges tangent to the union at both ends. Doubles
// throughout; contacts are decided with a length tolerance of 1e-11 times the scene size.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "scene/scene.hpp"

namespace ibrrt::host {

struct Point2 {
  double x = 0;
  double y = 0;
};

struct ShortestPath2d {
  double cost = 0;             // +infinity when start and goal are not connected
  std::vector<Point2> path;    // start, the corners it bends at, goal (empty if no path)
  std::size_t expanded = 0;    // nodes taken off the A* queue
  std::size_t edge_tests = 0;  // exact segment tests made
};

// The obstacles and bounds of a 2D point-robot scene, preprocessed once for many queries.
// Boxes, oriented boxes and polygons (the convex hull of their points) are accepted; spheres and
// capsules are not polygonal and are refused (std::invalid_argument, naming the scene line).
class VisibilityGraph2d {
 public:
  explicit VisibilityGraph2d(const SceneDesc& scene);

  // The exact optimum between two points; +infinity if either lies in the interior of the
  // union of obstacles or outside the bounds, or if no path exists.
  ShortestPath2d shortest_path(Point2 start, Point2 goal);

  // The local rule applied along a segment: true iff the segment [a, b] is the limit of paths
  // in the free space (it may touch obstacles, never enter the union's interior or cross a
  // diagonal gap). The end points themselves are not tested.
  bool segment_valid(Point2 a, Point2 b);
  // True iff some neighbourhood of p is covered by obstacles and the outside of the bounds.
  bool in_union_interior(Point2 p) const;

  std::size_t obstacle_count() const { return scene_obstacles_; }  // without the bounds walls
  std::size_t node_count() const { return node_x_.size(); }        // convex corners of the union

 private:
  struct Arc {  // directions [start, start + length], angles in radians, start in [0, 2 pi)
    double start = 0;
    double length = 0;
  };
  struct Poly {
    std::uint32_t first = 0;  // into the vertex and edge arrays, counter-clockwise
    std::uint32_t count = 0;
    double cx = 0, cy = 0;  // centroid of the vertices
    double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  };
  struct Contact {
    std::uint32_t poly;
    double t0, t1;  // segment parameters of the (boundary) contact, within tolerance
  };
  enum class Where { outside, boundary, inside };

  void add_polygon(std::vector<Point2> points, int line);
  void build_grid();
  void build_nodes();
  Where classify(const Poly& o, double px, double py, Arc& sector) const;
  void covered_sectors(double px, double py, std::vector<Arc>& out, bool& full) const;
  bool largest_free_arc(std::vector<Arc>& sectors, Arc& free_arc) const;
  int cell_x(double x) const;
  int cell_y(double y) const;
  template <class Visit>
  void for_cells_on_segment(double ax, double ay, double bx, double by, Visit&& visit) const;
  bool cuts_corner(std::int32_t node, double dx, double dy, double len) const;

  // Polygons: scene obstacles first, then the wall squares around the bounds.
  std::vector<Poly> polys_;
  std::vector<double> vx_, vy_;       // vertices
  std::vector<double> nx_, ny_, nc_;  // edge i (vertex i to i+1): outward unit normal, offset
  std::vector<double> edge_angle_;    // direction of edge i
  std::size_t scene_obstacles_ = 0;
  double lo_[2] = {0, 0}, hi_[2] = {0, 0};
  double tol_ = 0;  // length tolerance for contacts

  // Uniform grid over the bounds plus one ring of wall cells.
  double origin_[2] = {0, 0};
  double cell_w_ = 1, cell_h_ = 1;
  int nx_cells_ = 0, ny_cells_ = 0;
  std::vector<std::uint32_t> cell_poly_begin_, cell_polys_;  // CSR: polygons per cell
  std::vector<std::uint32_t> cell_node_begin_, cell_nodes_;  // CSR: nodes per cell

  // Nodes: convex corners, each with the arc of directions the union blocks around it (the
  // complement of its one free arc wider than pi), as the unit vectors of its two ends.
  std::vector<double> node_x_, node_y_;
  std::vector<double> blocked_from_x_, blocked_from_y_, blocked_to_x_, blocked_to_y_;

  // Query scratch.
  std::vector<std::uint32_t> poly_stamp_;
  std::uint32_t stamp_ = 0;
  std::vector<Contact> contacts_;
  std::vector<double> breaks_;
  std::vector<Arc> sectors_;
};

// The exact optimum of a 2D point-robot scene between its start and goal (+infinity if none).
// Throws std::invalid_argument for scenes it cannot solve exactly (3D, non-point robot, spheres,
// capsules).
double optimal_cost_2d(const SceneDesc& scene);
// The same, with the optimal path.
ShortestPath2d optimal_path_2d(const SceneDesc& scene);

}  // namespace ibrrt::host
