// ibrrt — a bit-packed occupancy grid (2D) or voxel grid (3D) over the caller's storage, with
// exact state and swept-motion tests for the three robot kinds of world.hpp.
//
// Cells: cell c = (c_0, ..., c_{Dim-1}), 0 <= c_i < dims[i], is the CLOSED axis-aligned box
// [origin_i + c_i s, origin_i + (c_i + 1) s] (Scalar arithmetic, s the cell size), the box that
// World::add_box(center, full size) of that cell makes, and the one the MovingAI importer merges
// blocked cells into. Touching a blocked cell is a collision. Space outside the grid holds no
// blocked cell: the grid knows no bounds, the caller's configuration space (World's bounds) does.
//
// Memory: one bit per cell, x fastest (bit index c_0 + dims_0 (c_1 + dims_1 c_2)), in 64-bit
// words: bytes_required = 16 ceil(cells / 128) (a whole number of kStorageAlignment blocks).
// Nothing allocates; init() keeps a pointer into the caller's storage.
//
// The swept test (motion_free): the robot swept from a to b touches a blocked cell iff the
// segment a -> b touches that cell grown by the robot (the Minkowski sum: a box grown by h for a
// box robot, the cell's points within r for a sphere, the cell itself for a point). Candidates
// are enumerated by a slab-by-slab supercover of the corridor: along axis 0, every column whose
// closed slab grown by w_0 meets the segment; inside it, the sub-segment's t range, then along
// axis 1 the rows whose slab grown by w_1 meets that sub-segment, and so on (in double). Here w_i
// = e_i + delta, e_i the robot's reach along axis i (h_i, r, or 0) and delta the rounding slack
// below. Every cell touching the grown corridor is visited once (edges and corners included:
// closed cells), each visited cell's bit is read, and each blocked one is tested exactly.
//
// Bound on cells visited per check: every visited cell meets K = segment (+) [-w, w], and cells
// have disjoint interiors and lie in K (+) [-s, s], so with W_i = e_i + s + 2 delta and
// d = b - a,
//     cells visited <= ( prod_i 2 W_i + sum_i |d_i| prod_{j != i} 2 W_j ) / s^Dim,
// the volume of the zonotope K (+) [-s, s] over the cell volume (max_cells_visited()). With one
// reach e >= every e_i and L = |b - a| (so sum_i |d_i| <= sqrt(Dim) L):
//     cells visited <= ((2W)^Dim + sqrt(Dim) L (2W)^(Dim-1)) / s^Dim,   W = e + s + 2 delta,
// the static max_cells_visited(L, s, e, M). For a point robot in 2D that is about
// 4 + 2 sqrt(2) L / s; in 3D about 8 + 4 sqrt(3) L / s; a reach of e adds 2 e / s to every
// 2 of 2W / s.
//
// Floating point. The test of a blocked cell is World's own analytic predicate in Scalar
// (detail::segment_hits_box on the cell grown by the robot's half extents; for a sphere
// detail::segment_hits_rounded_box), on the segment taken from its lexicographically smaller
// end as World::motion_free does, so the grid and the box form agree to the bit whenever the
// cell boxes are the same Scalars. Where rounding could let a segment slip through a closed
// cell's corner (the slab parameters of two axes rounded apart, or an end point rounded off a
// face), the grid is conservative: it asks the same predicate for the robot grown by tau =
// 16 eps M (eps the Scalar epsilon, M the largest coordinate magnitude of the query, grid and
// robot). The predicate is monotone in the growth, so that one call hits wherever the ungrown
// one does (a cell World blocks is blocked here too). So a motion that passes within tau of a
// blocked cell (1e-3 for float on a 512-cell map of unit cells) may be reported blocked, where
// World could report it free; never the other way round. delta = 64 eps M covers tau and the
// predicate's own rounding, so no cell the predicate could hit is missed by the enumeration.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "ibrrt/config.hpp"
#include "ibrrt/status.hpp"
#include "ibrrt/world.hpp"

namespace ibrrt::inline IBRRT_ABI {

// Work done by occupancy-grid queries (accumulated: callers zero it).
struct GridStats {
  std::uint32_t queries = 0;        // state_free + motion_free calls
  std::uint64_t cells_visited = 0;  // cells whose bit was read
  std::uint64_t cells_tested = 0;   // blocked cells given to the exact predicate
  // The largest max_cells_visited() bound of one query so far, and the largest count of one
  // query (both 0 before any): a caller checks max_visited <= max_bound.
  std::uint64_t max_visited = 0;
  std::uint64_t max_bound = 0;
};

template <int Dim>
class OccupancyGrid {
 public:
  static_assert(Dim == 2 || Dim == 3, "occupancy grids are 2D or 3D");

  // Largest total cell count accepted (the bit index is a std::int64_t; 2^40 cells = 128 GiB).
  static constexpr std::uint64_t kMaxCells = std::uint64_t{1} << 40;

  // Storage for a grid of these dimensions: 16 ceil(cells / 128) bytes. 0 for a dimension < 1,
  // more than kMaxCells cells, or a size that does not fit a std::size_t.
  static constexpr std::size_t bytes_required(const std::int32_t (&dims)[Dim]) {
    std::uint64_t cells = 1;
    for (int i = 0; i < Dim; ++i) {
      if (dims[i] < 1) return 0;
      const auto n = static_cast<std::uint64_t>(dims[i]);
      if (cells > kMaxCells / n) return 0;
      cells *= n;
    }
    const std::uint64_t bytes = (cells + 127) / 128 * 16;
    if (bytes > std::numeric_limits<std::size_t>::max()) return 0;
    return static_cast<std::size_t>(bytes);
  }

  // origin finite; cell_size finite and > 0; dims >= 1 with bytes_required(dims) > 0 and the far
  // corner origin + dims s finite (else invalid_argument); storage at least bytes_required(dims)
  // (storage_too_small; a null storage is too small) and aligned to kStorageAlignment
  // (storage_misaligned). On success every cell is free; on failure nothing (the grid, the
  // storage) is changed.
  [[nodiscard]] Status init(const Vec<Dim>& origin, Scalar cell_size,
                            const std::int32_t (&dims)[Dim], void* storage,
                            std::size_t storage_bytes);

  bool initialized() const { return words_ != nullptr; }

  // Sets cell c blocked (true) or free. not_initialized before init(), invalid_argument for a
  // cell outside the grid (nothing changes then).
  [[nodiscard]] Status set(const std::int32_t (&cell)[Dim], bool blocked);
  // Whether cell c is blocked; false outside the grid or before init().
  bool occupied(const std::int32_t (&cell)[Dim]) const;
  // Every cell free.
  void clear_all();

  // The cell holding point p: c_i = floor((p_i - origin_i) / s) in double, the far face of the grid
  // in the last cell. A point on a face shared by two cells is given the upper one. false (cell
  // unchanged) for a point outside the closed grid box, a non-finite point, or before init().
  bool cell_of(const Vec<Dim>& p, std::int32_t (&cell)[Dim]) const;
  // The closed box of cell c (no bounds check).
  Aabb<Dim> cell_box(const std::int32_t (&cell)[Dim]) const;

  // The robot at x touches no blocked cell. false for a non-finite x, an invalid robot (a
  // non-finite or negative size), or before init(). stats (if not null) accumulates.
  bool state_free(const Vec<Dim>& x, const Robot<Dim>& robot, GridStats* stats = nullptr) const;
  // The robot swept from a to b touches no blocked cell; the same in both directions. false as
  // state_free for bad inputs.
  bool motion_free(const Vec<Dim>& a, const Vec<Dim>& b, const Robot<Dim>& robot,
                   GridStats* stats = nullptr) const;
  // The bound on cells motion_free(a, b, robot) visits (the formula above), rounded down; 0
  // where motion_free visits nothing (bad inputs).
  std::uint64_t max_cells_visited(const Vec<Dim>& a, const Vec<Dim>& b,
                                  const Robot<Dim>& robot) const;
  // The bound by length alone: a motion of length at most `length` by a robot whose reach along
  // every axis is at most `reach` (sphere radius, largest box half extent, 0 for a point), in a
  // query whose M (the header's largest coordinate magnitude plus reach and cell size) is at
  // most `magnitude`. It bounds the member above for every such query; 0 for negative,
  // non-finite or zero-cell-size arguments. (Saturates at UINT64_MAX.)
  static std::uint64_t max_cells_visited(Scalar length, Scalar cell_size, Scalar reach,
                                         Scalar magnitude);

  const Vec<Dim>& origin() const { return origin_; }
  Scalar cell_size() const { return cell_size_; }
  std::int32_t dim(int axis) const { return dims_[axis]; }
  std::uint64_t cell_count() const { return cells_; }
  std::uint64_t occupied_count() const { return occupied_; }
  std::size_t storage_bytes() const { return bytes_; }

  // A view of the caller's storage: not copied.
  OccupancyGrid() = default;
  OccupancyGrid(const OccupancyGrid&) = delete;
  OccupancyGrid& operator=(const OccupancyGrid&) = delete;

 private:
  struct Query;
  bool index_of(const std::int32_t (&cell)[Dim], std::uint64_t& index) const;
  bool sweep_free(const Vec<Dim>& a, const Vec<Dim>& b, const Robot<Dim>& robot,
                  GridStats* stats) const;
  bool scan(const Query& q, int axis, double t0, double t1, std::int32_t (&cell)[Dim],
            std::uint64_t& visited, std::uint64_t& tested) const;
  bool cell_hit(const Query& q, const std::int32_t (&cell)[Dim]) const;
  bool reach_of(const Robot<Dim>& robot, Vec<Dim>& reach) const;
  Scalar magnitude(const Vec<Dim>& a, const Vec<Dim>& b, const Vec<Dim>& reach) const;

  Vec<Dim> origin_ = Vec<Dim>::Zero();
  Scalar cell_size_ = 0;
  std::int32_t dims_[Dim] = {};
  std::uint64_t* words_ = nullptr;
  std::uint64_t cells_ = 0;
  std::uint64_t occupied_ = 0;
  std::size_t bytes_ = 0;
};

}  // namespace ibrrt::inline IBRRT_ABI
