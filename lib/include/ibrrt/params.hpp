// ibrrt — planner parameters, their validation, and the storage they need.
#pragma once

#include <cstddef>
#include <cstdint>

#include "ibrrt/config.hpp"
#include "ibrrt/status.hpp"

namespace ibrrt::inline IBRRT_ABI {

// Where samples come from. uniform: the bounds (the paper). informed: once a path of cost c
// exists, the prolate hyperspheroid {x : |x - start| + |x - goal| <= c} intersected with the
// bounds (Gammell, Srinivasa & Barfoot 2014), for every planner and both trees alike.
enum class Sampling : std::uint8_t { uniform, informed };

// What an iteration does when the node budget is full. stop: nothing, step() returns
// node_budget_reached (the paper). recycle: first remove one leaf that is neither a root nor an
// end of the best path, so the planner keeps sampling within the budget (docs/design.md,
// "Pruning, recycling and path bias").
enum class BudgetPolicy : std::uint8_t { stop, recycle };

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
  // Path bias (not in the paper; docs/design.md, "Path bias"): once a path exists, this share of
  // the draws is taken uniformly from a ball of radius path_bias_radius * r(n) around a vertex
  // of the best path, chosen uniformly (the rest as `sampling` says). It concentrates samples
  // where the best path can still be shortened; the other draws keep every planner's
  // asymptotic optimality (a positive share of samples stays uniform over the informed set).
  Scalar path_bias = 0;
  Scalar path_bias_radius = 1;

  // Pruning (docs/design.md, "Pruning, recycling and path bias"): once a path of cost c
  // exists, a node x of either tree with g(x) + |x - t| > c (g its cost-to-come, t the other
  // tree's root: the goal for the start tree and for RRT*, the start for the goal tree) cannot
  // lie on a cheaper path
  // through its tree path, and neither can any descendant; such subtrees are removed, leaves
  // first, and their slots returned to the pool's free list. prune_budget caps the pruning work
  // of one iteration (nodes tested, walked or removed), so a large subtree goes over several.
  bool prune = false;
  std::int32_t prune_budget = 64;
  BudgetPolicy budget_policy = BudgetPolicy::stop;
  // recycle: the leaf removed is the worst of the leaves that this many random probes of the
  // pool hit (a short sweep finds one if no probe does): once a path exists, the one with the
  // largest g(x) + |x - t| (the least promising); before, the one farthest from t (exploration
  // towards the other end needs the near ones). docs/design.md measures R = 1, 8, 32.
  std::int32_t recycle_candidates = 8;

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
  // Motion checks per step, shared by its choose-parent and rewire passes (RRT*'s goal
  // connection aside). A parent pass that runs out goes on where it stopped in the next step
  // (which draws no sample), so the same vertices are inserted, later; rewire candidates left
  // unchecked wait for a later sample near them.
  std::int32_t max_motion_checks = 0;

  // Write every byte of the planner's storage (its first bytes_required(params) bytes) once, in
  // init(), before anything is laid out there. A host with virtual memory maps a page at its
  // first write; without this pass the node pool's pages are first written by the step() that
  // adds their first node, and that step pays the page fault (docs/wcet.md, "ibrrt wcet --rt").
  // The pass writes zeros front to back (bytes_required(params) byte writes, nothing else) and
  // changes nothing the planner computes. It does not keep the pages resident: locking them
  // (mlock) is the port's job, the library makes no OS calls. Off by default: a
  // microcontroller's SRAM has no page faults, and the pass would only cost init time there.
  bool prefault_storage = false;
  // IB-RRT* only (not in the paper; ib_rrt_star.cpp): until the first solution, the tree that
  // did not take an iteration's sample (both lists empty: the smaller tree) also extends one
  // step (extend_step, by default the near radius) from its nearest vertex towards the sample,
  // as RRT-Connect's trees both follow the samples. Without it, a tree whose samples the other
  // tree claims (a start in a pocket, the goal tree everywhere outside) grows only inside its
  // pocket, and its way out depends on luck. At most two more motion checks and one more
  // insertion per iteration (work_bound() counts them).
  bool extend_other_tree = false;
  // Path optimisation (not in the paper; docs/design.md, "Path optimisation"): once a path
  // exists, each step also shortens the best path itself, kept beside the trees in a scratch of
  // max_path_points points (carved only when path_opt is on): shortcuts, vertex moves and
  // corner cuts, by exact motion tests, at most path_opt_checks of them and path_opt_vertices
  // vertices visited per step. best_cost() and best_path() are then that path's; tree_path()
  // stays the trees' own. A tree path longer than max_path_points is not taken over.
  // Every segment the optimiser makes keeps a rounding guard of 16 epsilons of Scalar at the
  // bounds' scale from every obstacle (World::motion_clear; docs/design.md): the path it pulls
  // taut rests that far off the corners it wraps, not on them.
  bool path_opt = false;
  std::int32_t path_opt_checks = 16;
  std::int32_t path_opt_vertices = 16;
  std::int32_t max_path_points = 1024;

  bool bounded() const {
    return max_near_cells > 0 || max_query_visits > 0 || max_nearest_cells > 0 ||
           propagation_budget > 0 || max_unlink_steps > 0 || max_motion_checks > 0;
  }
};

// The bounded variant of p: every cap of the bounded mode set, and K = 32 neighbours per tree.
// The defaults are those that met the worst-case targets on the Cortex-M port (docs/wcet.md:
// at K = 128 a full near list alone cost 4 times the median iteration); docs/wcet.md gives
// what they cost in convergence.
constexpr Params bounded_params(Params p) {
  p.max_neighbours = 32;
  p.max_near_cells = 256;
  p.max_query_visits = 16 * p.max_neighbours;
  p.max_nearest_cells = 256;
  p.propagation_budget = 256;
  p.max_unlink_steps = 64;
  p.max_motion_checks = 8;
  return p;
}

// The configuration that converges soonest on the scenes measured (docs/convergence.md), and
// ibrrt plan's default: informed sampling, pruning, path bias (half the draws, in balls of half
// the near radius), recycling a full budget, IB-RRT*'s extend_other_tree and path optimisation
// (whose segments keep a rounding guard off the corners they wrap, so that
// a controller interpolating along the path never lands on an obstacle's boundary, as
// tests/test_trivial_queries.cpp's controller did before the guard). Not the paper's planners:
// they are Params{}.
constexpr Params tuned_params(Params p) {
  p.sampling = Sampling::informed;
  p.prune = true;
  p.path_bias = Scalar(0.5);
  p.path_bias_radius = Scalar(0.5);
  p.budget_policy = BudgetPolicy::recycle;
  p.extend_other_tree = true;
  p.path_opt = true;
  return p;
}

inline constexpr std::int32_t kMinNodes = 2;  // two roots
// Indices stay far from overflow. Near the limit the storage is several GB: a 32-bit target
// cannot address it, and init() there returns invalid_argument (bytes_required() is 0).
inline constexpr std::int32_t kMaxNodesLimit = 1 << 28;
inline constexpr std::int32_t kMaxNeighboursLimit = 4096;
inline constexpr std::int32_t kMaxPruneBudget = 1 << 20;
inline constexpr std::int32_t kMaxRecycleCandidates = 1024;
inline constexpr Scalar kMaxPathBiasRadius = 64;
inline constexpr std::int32_t kMaxPathOptWork = 1 << 16;  // path_opt_checks, path_opt_vertices
inline constexpr std::int32_t kMinPathPoints = 2;
inline constexpr std::int32_t kMaxPathPoints = 8192;

// ok, or invalid_argument naming nothing: each field must be in its documented range.
[[nodiscard]] Status validate(const Params& params);

}  // namespace ibrrt::inline IBRRT_ABI
