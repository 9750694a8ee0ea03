// ibrrt host port — importers for third-party benchmark environments (docs/benchmarks.md):
// MovingAI grid maps and their query files, OMPL's 2D circle world, and OMPL's PPM mazes.
//
// The grid model is the one behind the any-angle optima in the benchmark data: cell (x, y) is
// the closed unit square [x, x+1] x [y, y+1], x the column and y the row, both from 0 at the
// top-left (the scene keeps these coordinates, so it is the map mirrored when drawn y-up); every
// character other than '.' is blocked, and so is everything outside the map (bounds [0, W] x
// [0, H] are walls). Blocked cells become closed axis-aligned boxes, merged into rectangles.
// Queries join lattice points (cell corners) which may lie on a box; each is moved by
// kLatticeNudge into the free cell it names, so the scene's optimum is within
// 2 * sqrt(2) * kLatticeNudge of the lattice one.
//
// Diagonal gaps. A lattice point whose two free cells touch only at the point can be left or
// reached through either of them, and the choice changes the optimum. euclid_opt_anya (Anya's
// output) leaves such a start only through cell (x, y), the one the query names, and reaches
// such a goal through whichever cell is shorter; the importer does the same (the goal's cell is
// chosen with the visibility graph), so the scene's optimum is euclid_opt_anya within the nudge
// error. (In random512-20-0.map.scen200, queries 54 and 56 would be shorter through the other
// start cell: 505.8954 instead of 506.1895, 470.7744 instead of 472.6158.)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace ibrrt::host {

// Start and goal move this far along both axes, into a free cell (see nudge_into_free_cell).
inline constexpr double kLatticeNudge = 1e-4;

struct GridMap {
  int width = 0, height = 0;
  std::vector<std::uint8_t> blocked;     // row-major, 1 = blocked
  bool is_blocked(int x, int y) const {  // outside the map counts as blocked
    return x < 0 || y < 0 || x >= width || y >= height ||
           blocked[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                   static_cast<std::size_t>(x)] != 0;
  }
};

// Blocked cells [x, x + w) x [y, y + h).
struct GridRect {
  int x = 0, y = 0, w = 0, h = 0;
};

// One line of a .scen file: `bucket map W H sx sy gx gy opt`.
struct MovingAiQuery {
  int line = 0;  // in the .scen file (query K is on line K + 1)
  int bucket = 0;
  std::string map;
  int width = 0, height = 0;
  int sx = 0, sy = 0, gx = 0, gy = 0;
  double grid_optimum = 0;  // 8-connected, between cell centres: a sanity check only
};

// Parsers: false and a FILE:LINE error on the first problem. `name` is used in messages.
bool parse_movingai_map(const std::string& text, const std::string& name, GridMap& out,
                        SceneError& err);
bool parse_movingai_scen(const std::string& text, const std::string& name,
                         std::vector<MovingAiQuery>& out, SceneError& err);
bool read_movingai_map(const std::string& path, GridMap& out, SceneError& err);
bool read_movingai_scen(const std::string& path, std::vector<MovingAiQuery>& out, SceneError& err);

// Greedy maximal rectangles: in row-major order, each blocked cell not yet covered starts a
// rectangle grown right as far as possible, then down while the whole row span is blocked.
// Exactly covers the blocked cells, without overlap.
std::vector<GridRect> merge_blocked_cells(const GridMap& map);

// The lattice point (x, y) moved by eps into a free cell it is a corner of: (x+eps, y+eps) in
// cell (x, y) if free, else cell (x-1, y), (x, y-1), (x-1, y-1) in that order. false if none of
// the four is free.
bool nudge_into_free_cell(const GridMap& map, int x, int y, double eps, double out[2]);

// All the nudges that lead somewhere different: one (that of nudge_into_free_cell) unless the
// lattice point is a diagonal gap (its two free cells touch only at the point), where a path can
// leave it through either free cell and the fixed order above may pick the wrong one; then both,
// preferred first. Returns the count (0 if no free cell touches the point).
int nudge_choices(const GridMap& map, int x, int y, double eps, double out[2][2]);

// A 2D point-robot scene: bounds [0, W] x [0, H], one box per rectangle, start and goal as given.
SceneDesc grid_scene(const GridMap& map, const std::vector<GridRect>& rects, const double start[2],
                     const double goal[2]);

// euclid_opt_anya for the query on scen line `query.line` from an anyangle_optimal CSV
// (`;`-separated, '#' comments, a header naming the columns). false and an error if the file
// is unreadable or malformed, has no row for the query, or the row's points differ from it.
bool read_anyangle_optimum(const std::string& csv_path, const MovingAiQuery& query, double& value,
                           SceneError& err);
// Where the benchmark data keeps that CSV for a map and query file:
// <scen dir>/../anyangle_optimal/<map name without .map>.anyangle.csv.
std::string default_anyangle_csv(const std::string& map_path, const std::string& scen_path);

// How import_movingai finds the optimum it writes.
struct MovingAiOptions {
  std::string optimum_csv;       // empty: default_anyangle_csv, used if it exists
  bool compute_optimum = false;  // ignore any CSV: solve the scene with the visibility graph
};

// `ibrrt import movingai MAP SCEN --query K`: query K counts the query lines from 1. The scene's
// optimum is euclid_opt_anya (for the lattice points) when a CSV gives it, else the exact optimum
// of the nudged scene by the visibility graph. A diagonal-gap goal goes into the free cell
// (nudge_choices) that gives the shorter path.
bool import_movingai(const std::string& map_path, const std::string& scen_path, int query,
                     const MovingAiOptions& options, SceneDesc& out, SceneError& err);

// OMPL's 2D circle world (tests/resources of ompl/ompl): discs `id x y r` after two header
// lines, queries `i start: x y` / `i goal: x y`. Query K counts the start/goal pairs from 1.
// The bounds are those OMPL's Circles2D uses: the bounding box of the discs.
bool import_ompl_circles(const std::string& obstacles_path, const std::string& queries_path,
                         int query, SceneDesc& out, SceneError& err);

// A binary P6 maze image, 1 pixel = 1 unit (x the column, y the row from the top): black
// (0, 0, 0) pixels are obstacles (merged into rectangles), the border is a wall, the start is the
// centre of the one pure red (255, 0, 0) pixel and the goal that of the one pure green
// (0, 255, 0) pixel (maxval 255). When compute_optimum, the exact optimum by the visibility
// graph is written too.
bool import_ppm_maze(const std::string& path, bool compute_optimum, SceneDesc& out,
                     SceneError& err);

}  // namespace ibrrt::host
