// ibrrt — planner parameters, their validation, and the storage they need.
#pragma once

#include <cstddef>
#include <cstdint>

#include "ibrrt/config.hpp"
#include "ibrrt/status.hpp"

namespace ibrrt {

// Where samples come from. uniform: the bounds (the paper). informed: once a path of cost c
// exists, the prolate hyperspheroid {x : |x - start| + |x - goal| <= c} intersected with the
// bounds (Gammell, Srinivasa & Barfoot 2014), for every planner and both trees alike.
enum class Sampling : std::uint8_t { uniform, informed };

// A "def" aggregate: fill what you need, keep the defaults for the rest.
struct Params {
  // Hard budget: nodes of both trees together, roots included (and, for RRT*, the goal vertex).
  std::int32_t max_nodes = 100'000;
  // Near radius r(n) = min(gamma * (log n / n)^(1/Dim), max_edge_length), n = nodes + 1.
  // 0 selects the default: 1.1 times the RRT* bound 2 (1 + 1/Dim)^(1/Dim) (mu(X) /
  // zeta_Dim)^(1/Dim) of Karaman & Frazzoli (2011), with mu(X) the bounds' measure (>= the free
  // measure).
  Scalar gamma = 0;
  // K: at most this many neighbours per tree are considered (the K nearest in the ball).
  std::int32_t max_neighbours = 128;
  // Optional cap on every edge (eta); infinity: edges as long as the near radius allows.
  Scalar max_edge_length = kInfinity;
  // B-RRT*'s Extend step; 0 uses min(r(n), max_edge_length). Ignored by the other planners.
  Scalar extend_step = 0;
  std::uint64_t seed = 1;
  // Draws per iteration to find a collision-free sample; an iteration whose draws all collide
  // does nothing else (this keeps the per-iteration work bounded).
  std::int32_t sample_attempts = 8;
  Sampling sampling = Sampling::uniform;

  // Bounded mode: caps that make one iteration's work a function of the parameters alone
  // (docs/design.md, "Per-iteration work"). 0 leaves a step unbounded, as in the paper;
  // bounded_params() sets all of them. Any cap > 0 also fixes the grid at init (sized for the
  // full budget, never rebuilt), since a rebuild re-inserts every node.
  std::int32_t max_near_cells = 0;  // the near radius is capped so a ball spans <= this many cells
  std::int32_t max_query_visits = 0;  // chain entries walked per near or nearest query
  std::int32_t max_nearest_cells =
      0;  // cells a nearest query scans (the nearest found so far wins)
  std::int32_t propagation_budget = 0;  // cost-propagation steps per iteration; larger rewires wait
  std::int32_t max_unlink_steps = 0;    // child-list entries walked to unlink a rewired node

  bool bounded() const {
    return max_near_cells > 0 || max_query_visits > 0 || max_nearest_cells > 0 ||
           propagation_budget > 0 || max_unlink_steps > 0;
  }
};

// The bounded variant of p: every cap of the bounded mode set to a default that rarely binds on
// the paper's scenes (docs/design.md gives the measured effect on convergence).
constexpr Params bounded_params(Params p) {
  p.max_near_cells = 256;
  p.max_query_visits = 16 * p.max_neighbours;
  p.max_nearest_cells = 256;
  p.propagation_budget = 256;
  p.max_unlink_steps = 64;
  return p;
}

inline constexpr std::int32_t kMinNodes = 2;             // two roots
inline constexpr std::int32_t kMaxNodesLimit = 1 << 28;  // indices stay far from overflow
inline constexpr std::int32_t kMaxNeighboursLimit = 4096;

// ok, or invalid_argument naming nothing: each field must be in its documented range.
[[nodiscard]] Status validate(const Params& params);

}  // namespace ibrrt
