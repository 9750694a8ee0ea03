// ibrrt — the best path, optimised beside the trees (Params::path_opt; docs/design.md, "Path
// optimisation"). A polyline start .. goal in caller storage, shortened a bounded amount per step
// by exact motion tests only: a vertex is dropped when its anchor sees a later vertex, moved
// towards the midpoint of its neighbours' chord, or split in two to cut its corner. Every segment
// of the polyline is free by World::motion_free at all times, every segment made here also keeps
// the margin given to init() from the obstacles (World::motion_clear), and its length never
// rises.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "ibrrt/config.hpp"
#include "ibrrt/detail/rng.hpp"
#include "ibrrt/world.hpp"

namespace ibrrt::inline IBRRT_ABI::detail {

// The work of one improve() or load, added into the planner's IterationCounters.
struct PathWork {
  std::uint32_t checks = 0;       // World::motion_free calls
  std::uint32_t narrowphase = 0;  // robot-vs-obstacle tests inside them
  std::uint32_t vertices = 0;     // path vertices visited (a shortcut, a move or a cut tried)
  std::uint32_t walk = 0;         // path points (or tree nodes) walked, copied or shifted
};

// Sum of |p_i - p_{i+1}| in double, in path order: the cost best_cost() reports, rounded to
// Scalar. (Double, so that rounding cannot undo a shortening: see improve().)
template <int Dim>
double polyline_length(const Scalar* xs, std::int32_t count);

// The path optimiser's clearance (Params::path_opt): 16 epsilons of Scalar at the bounds' scale,
// about 2e-6 of it in float. A point interpolated along a segment is a few ulps off the exact
// line, so a segment kept this far from a corner cannot have its points rounded onto it. (A
// clearance chosen by the user is not offered: the tree segments the optimiser keeps are only
// free, and a vertex within the clearance of an obstacle could not be moved out by moves that
// must shorten the path; a robot that needs room is a larger robot, Robot::sphere or box.)
template <int Dim>
inline Scalar path_rounding_guard(const Aabb<Dim>& bounds) {
  Scalar scale = 0;
  for (int i = 0; i < Dim; ++i) {
    scale = std::max(
        {scale, std::fabs(bounds.lo[i]), std::fabs(bounds.hi[i]), bounds.hi[i] - bounds.lo[i]});
  }
  return Scalar(16) * std::numeric_limits<Scalar>::epsilon() * scale;
}

template <int Dim>
class PathOptimizer {
 public:
  // Cuts try 1/2, 1/4, ... of the way, this many halvings at most; moves go down to 2^-kMaxLevel.
  // A vertex that wraps two corners close together (a wall's end, 0.8 wide, between segments of
  // 11 units on fig9-01-maze-2d) needs a cut within a few hundredths of the way, and less as it
  // settles; at 4 halvings the path stalled there at 1.0013 c*. Measured over the 15 Table 1 and
  // Figure 9 scenes, IB-RRT* and RRT* tuned, seeds 1-3 (ibrrt plan SCENE --planner P --seed S
  // --iterations 40000 --until-cost 1.001c*): runs within 0.1 % 77 -> 84 of 90, iterations summed
  // 785,070 -> 502,962 (maze-2d: 1 -> 6 of 6). Each halving costs one motion check of the step's
  // cap.
  static constexpr int kHalvings = 12;
  static constexpr int kMaxLevel = 24;
  // 3D axis moves: candidates tried per visit (of six: three axes, one vertex or two), and the
  // fractions 2^-L of the step tried for each (L = the level that last fitted, less one, on).
  static constexpr int kAxisTries = 2;
  static constexpr int kAxisSteps = 2;
  // Bytes of caller storage for `capacity` points: the points, then two level bytes per point
  // (the move's and the axis move's).
  static constexpr std::size_t levels_offset(std::int32_t capacity) {
    return static_cast<std::size_t>(capacity) * Dim * sizeof(Scalar);
  }
  static constexpr std::size_t kLevelBytes = 2;
  static constexpr std::size_t bytes(std::int32_t capacity) {
    return levels_offset(capacity) + kLevelBytes * static_cast<std::size_t>(capacity);
  }

  // margin: the clearance every segment the optimiser makes keeps (World::motion_clear).
  void init(void* storage, std::int32_t capacity, std::uint64_t seed, Scalar margin) {
    rng_.seed_with(seed, 0x27d4eb2fu);  // its own stream: the planner's samples stay the same
    margin_ = margin;
    xs_ = static_cast<Scalar*>(storage);
    levels_ =
        capacity > 0 ? static_cast<std::uint8_t*>(storage) + levels_offset(capacity) : nullptr;
    axis_levels_ = capacity > 0 ? levels_ + capacity : nullptr;
    capacity_ = capacity;
    clear();
  }
  void clear() {
    count_ = 0;
    sweep_ = 0;
    length_ = 0;
    cursor_ = 1;
    span_ = 2;
  }
  std::int32_t size() const { return count_; }
  std::int32_t capacity() const { return capacity_; }
  Vec<Dim> point(std::int32_t i) const {
    return Vec<Dim>(Eigen::Map<const Vec<Dim>>(xs_ + Dim * i));
  }
  const Scalar* data() const { return xs_; }
  double length() const { return length_; }
  Scalar cost() const { return count_ > 0 ? static_cast<Scalar>(length_) : kInfinity; }

  // Loading a path: set_point for 0 .. count-1 (each segment must be free), then finish_load.
  // reported: the cost the planner reported for this path so far (its trees' float sum); the
  // length starts at no more than it, so that loading never raises best_cost() by rounding.
  void set_point(std::int32_t i, const Vec<Dim>& x) { Eigen::Map<Vec<Dim>>(xs_ + Dim * i) = x; }
  void finish_load(std::int32_t count, Scalar reported, PathWork& work);

  // One step's share: at most `checks` motion tests and `visits` vertex visits. Returns whether
  // the path changed; when it did, length() fell by at least a relative 1e-10.
  bool improve(const World<Dim>& world, std::int32_t checks, std::int32_t visits, PathWork& work);

 private:
  bool free(const World<Dim>& world, const Vec<Dim>& a, const Vec<Dim>& b, PathWork& work) const;
  void erase(std::int32_t from, std::int32_t to, PathWork& work);  // points [from, to)
  void insert(std::int32_t at, const Vec<Dim>& x, PathWork& work);
  // 3D: p_i (or p_i and p_{i+1} together) moved along a coordinate axis to the best point of
  // that line, when the segments stay free; a segment blocked in its middle is split there.
  bool axis_move(const World<Dim>& world, std::int32_t i, std::int32_t& checks, PathWork& work);

  // The three arrays are views of the caller's storage (Layout's `path` array, carved at init;
  // nothing here allocates): the points, then the two level bytes of each point.
  Scalar* xs_ = nullptr;                 // count_ points, interleaved as the node pool's positions
  std::uint8_t* levels_ = nullptr;       // per point: the move fraction 2^-level to try next
  std::uint8_t* axis_levels_ = nullptr;  // per point: the axis move's, 2^-level of its step
  std::int32_t sweep_ = 0;               // sweeps so far (turns the move direction)
  Pcg32 rng_{};                          // random move directions
  Scalar margin_ = 0;                    // clearance of the segments made here (the rounding guard)
  std::int32_t capacity_ = 0;
  std::int32_t count_ = 0;
  double length_ = 0;
  std::int32_t cursor_ = 1;  // the interior vertex visited next
  std::int32_t span_ = 2;    // the shortcut tried from cursor_ - 1 reaches cursor_ - 1 + span_
};

}  // namespace ibrrt::inline IBRRT_ABI::detail
