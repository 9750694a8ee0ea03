// ibrrt — what every planner shares: storage, trees, the best solution, counters and views.
//
// The planners (rrt_star.hpp, b_rrt_star.hpp, ib_rrt_star.hpp, birrt.hpp) derive from PlannerBase
// and differ only in step(). The building blocks they call (near sets, the sorted list,
// ChooseBestParent, InsertVertex, RewireVertices, cost propagation, the solution update) are
// written once, here and in src/planner_base.cpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "ibrrt/config.hpp"
#include "ibrrt/detail/layout.hpp"
#include "ibrrt/detail/node_pool.hpp"
#include "ibrrt/detail/path_optimizer.hpp"
#include "ibrrt/detail/rng.hpp"
#include "ibrrt/detail/spatial_hash.hpp"
#include "ibrrt/params.hpp"
#include "ibrrt/status.hpp"
#include "ibrrt/world.hpp"

namespace ibrrt::inline IBRRT_ABI {

// Tree tags: the start tree T_a and the goal tree T_b (and a free slot, see TreeView).
inline constexpr std::uint8_t kStartTree = 0;
inline constexpr std::uint8_t kGoalTree = 1;
inline constexpr std::uint8_t kFreeTree = detail::NodePool<2>::kFreeTree;

// Work done by one iteration (step()). Tests hold these against the written bounds.
struct IterationCounters {
  std::uint32_t samples = 0;             // draws from the sampler
  std::uint32_t state_checks = 0;        // World::state_free calls
  std::uint32_t motion_checks = 0;       // World::motion_free calls
  std::uint32_t narrowphase = 0;         // robot-vs-obstacle tests inside those calls
  std::uint32_t hash_cells = 0;          // grid cells visited (near and nearest queries)
  std::uint32_t hash_nodes = 0;          // chain entries walked in those cells
  std::uint32_t near_entries = 0;        // entries in the near lists (both trees)
  std::uint32_t inserted = 0;            // vertices added
  std::uint32_t rewired = 0;             // parent changes in RewireVertices
  std::uint32_t propagation_steps = 0;   // descendants whose cost was updated
  std::uint32_t child_list_steps = 0;    // child-list entries walked to unlink a rewired node
  std::uint32_t connections = 0;         // tree connections (or goal connections) that improved
  std::uint32_t hash_rebuild_nodes = 0;  // nodes re-inserted by a grid rebuild (at doublings)
  std::uint32_t rewires_deferred = 0;    // bounded mode: rewires left for a later sample
  std::uint32_t inserted_goal_tree = 0;  // of the vertices added, those in the goal tree
  // Pruning and recycling (Params::prune, BudgetPolicy::recycle), done before the sample:
  std::uint32_t removal_steps = 0;    // nodes tested or walked to find what to remove
  std::uint32_t removed = 0;          // nodes returned to the free list
  std::uint32_t unlink_steps = 0;     // grid-chain and child-list entries walked to unlink them
  std::uint32_t path_bias_steps = 0;  // best-path vertices walked by path-biased draws
  // Path optimisation (Params::path_opt), after the planner's own work:
  std::uint32_t path_opt_checks = 0;    // of motion_checks, those spent on the best path
  std::uint32_t path_opt_vertices = 0;  // path vertices visited (shortcut, move or cut tried)
  std::uint32_t path_opt_walk = 0;      // path points or tree nodes walked, copied or shifted
};

// Every field of IterationCounters, in order: X(field) for each. The C API and the tests that
// check all counters iterate this list, so a counter added above is added here, or they fail
// to compile (the size check below).
// clang-format off: one field per line (clang-format 14 reflows such lists on every run)
#define IBRRT_ITERATION_COUNTER_FIELDS(X) \
  X(samples)                              \
  X(state_checks)                         \
  X(motion_checks)                        \
  X(narrowphase)                          \
  X(hash_cells)                           \
  X(hash_nodes)                           \
  X(near_entries)                         \
  X(inserted)                             \
  X(rewired)                              \
  X(propagation_steps)                    \
  X(child_list_steps)                     \
  X(connections)                          \
  X(hash_rebuild_nodes)                   \
  X(rewires_deferred)                     \
  X(inserted_goal_tree)                   \
  X(removal_steps)                        \
  X(removed)                              \
  X(unlink_steps)                         \
  X(path_bias_steps)                      \
  X(path_opt_checks)                      \
  X(path_opt_vertices)                    \
  X(path_opt_walk)
// clang-format on
static_assert(sizeof(IterationCounters) == 22 * sizeof(std::uint32_t),
              "IBRRT_ITERATION_COUNTER_FIELDS lists every field of IterationCounters");

enum class PlannerKind : std::uint8_t { rrt_star, b_rrt_star, ib_rrt_star, birrt };

// What PlannerBase::check_root found: not checked, or the segment to the other root blocked or
// free.
enum class RootCheck : std::uint8_t { skipped, blocked, free };

// Path bias: at most this many vertices of each side of the best path are walked (and drawn
// from) per draw.
inline constexpr std::int32_t kPathBiasWalk = 256;
// Recycling: ids swept from a cursor when none of the random probes hits a removable leaf.
inline constexpr std::int32_t kRecycleSweep = 64;
// Pruning removes a subtree when its top's bound exceeds the best cost by this relative margin:
// in exact arithmetic a node of the best path has bound <= c, and the margin keeps float
// rounding along a long path from making one look prunable (the removal would stop at the
// solution end anyway, since only leaves that are not solution ends are removed).
inline constexpr Scalar kPruneSlack = Scalar(1e-5);
// Once pruning is active, a nearest-vertex search scans at most this many cells (unless
// Params::max_nearest_cells sets its own cap): samples keep landing in the parts of the informed
// set that pruning emptied, and an uncapped search from there rings out over empty cells
// (docs/design.md, "Pruning, recycling and path bias").
inline constexpr std::int32_t kPrunedNearestCells = 256;

// The most work one iteration of `kind` can do in the bounded mode (every cap of
// bounded_params() set), counter by counter, as a function of the parameters and the world:
// the bound docs/design.md writes down. A counter whose cap is 0 (unbounded) gets UINT32_MAX.
// Each motion or state test is further bounded by World::obstacle_count() narrowphase tests of
// at most World::ccd_max_iterations() libccd iterations each.
template <int Dim>
IterationCounters work_bound(PlannerKind kind, const Params& params, const World<Dim>& world);

// Read-only view of the node pool, for drawing and for tests.
//
// Ids run over [0, size()). Without pruning or recycling they are dense and stable for the
// planner's life. With them, a removed node's id is a free slot (alive() false: no parent, no
// children, tree() == kFreeTree) until a later insertion reuses it for a new node, so an id kept
// across iterations names the same node only while that node lives; walk 0 .. size() and skip
// the ids that are not alive.
template <int Dim>
class TreeView {
 public:
  explicit TreeView(const detail::NodePool<Dim>* pool) : pool_(pool) {}
  std::int32_t size() const { return pool_->size; }  // one past the highest id used so far
  std::int32_t live() const { return pool_->live; }  // nodes in use (the planner's node_count)
  std::int32_t capacity() const { return pool_->capacity; }
  bool alive(NodeIndex i) const { return pool_->alive(i); }
  Vec<Dim> position(NodeIndex i) const { return pool_->position(i); }
  NodeIndex parent(NodeIndex i) const { return pool_->parents[i]; }
  NodeIndex first_child(NodeIndex i) const { return pool_->first_child[i]; }
  NodeIndex next_sibling(NodeIndex i) const { return pool_->next_sibling[i]; }
  Scalar cost(NodeIndex i) const { return pool_->costs[i]; }
  std::uint8_t tree(NodeIndex i) const { return pool_->tree[i]; }

 private:
  const detail::NodePool<Dim>* pool_;
};

// What check_invariants() found wrong first (or ok).
struct InvariantReport {
  Status status = Status::ok;  // ok, or invalid_argument when an invariant fails
  const char* what = "";       // which invariant
  NodeIndex node = kNoNode;    // where
};

template <int Dim>
class PlannerBase {
 public:
  static_assert(Dim == 2 || Dim == 3, "ibrrt plans in R^2 or R^3");

  // Exact bytes init() carves from the caller's buffer: a function of Params alone. 0 for
  // invalid params, and for valid ones whose total the target's size_t cannot hold (max_nodes
  // near kMaxNodesLimit on a 32-bit target): init() answers those with invalid_argument.
  static constexpr std::size_t bytes_required(const Params& params) {
    return detail::Layout<Dim>::make(params).total;
  }

  // A planner points into its caller's storage (StaticPlanner: into its own inline buffer), so a
  // copy would share the original's tree and a moved StaticPlanner would point into the old
  // object: planners are neither copied nor moved. For a second planner, init() another one.
  PlannerBase(const PlannerBase&) = delete;
  PlannerBase& operator=(const PlannerBase&) = delete;

  bool initialized() const { return initialized_; }
  // The world is the one init() saw: it has not been re-initialised, changed (add_*, finalize,
  // set_force_ccd) or destroyed since (World::generation()). Once it is false, step() and
  // best_path() return world_changed, has_solution() is false and best_cost() is kInfinity,
  // until init() succeeds again. The World must outlive the planner's use: destruction is
  // noticed only while its memory is not reused.
  bool world_current() const {
    return world_ != nullptr && world_->generation() == world_generation_;
  }
  const Params& params() const { return params_; }
  const World<Dim>& world() const { return *world_; }
  const Vec<Dim>& start() const { return start_; }
  const Vec<Dim>& goal() const { return goal_; }

  std::int64_t iterations() const { return iterations_; }
  // Nodes in use, both trees (with pruning or recycling, fewer than the ids handed out).
  std::int32_t node_count() const { return pool_.live; }
  std::int32_t max_nodes() const { return pool_.capacity; }
  bool budget_full() const { return pool_.full(); }
  // The budget has bound at some point: the node count reached max_nodes, or recycling had to
  // free a slot for the next insertion (with BudgetPolicy::recycle the run goes on, so the pool
  // may have a free slot now).
  bool budget_reached() const { return budget_reached_; }

  // The current near radius r(n), n = node_count() + 1.
  Scalar near_radius() const;
  // gamma for the current sampling set: the bounds, or (informed) the best path's ellipsoid.
  Scalar effective_gamma() const;

  // A path exists (and the world is the one it was planned in: world_current()).
  bool has_solution() const { return solution_a_ != kNoNode && world_current(); }
  // The cost of the path best_path() returns; kInfinity if none. Without path optimisation that
  // is the trees' best path, read live (it falls as rewiring shortens it); with it, the optimised
  // path's length (never above the trees' by more than a relative 1e-4: a cheaper tree path is
  // taken over). Informed sampling and the near radius use this bound; pruning and doomed()
  // use tree_cost() (docs/design.md, "Path optimisation").
  Scalar best_cost() const;
  // The live cost of the trees' own best path (the one tree_path() returns); kInfinity if none.
  Scalar tree_cost() const;
  std::int64_t first_solution_iteration() const { return first_solution_iteration_; }
  Scalar first_solution_cost() const { return first_solution_cost_; }

  // Vertices of the best path, start first and goal last; 0 without a solution. At least 2: when
  // start == goal the path is [start, goal], two equal points, and best_cost() is 0. With path
  // optimisation, the optimised path (few vertices: collinear and redundant ones are dropped).
  std::int32_t best_path_size() const;
  // Copies the best path into out[0 .. *count). no_solution_yet, buffer_too_small, ok,
  // not_initialized, or world_changed (the path was planned in a world that is gone).
  [[nodiscard]] Status best_path(Vec<Dim>* out, std::int32_t capacity, std::int32_t* count) const;
  // The same for the trees' own best path (the raw tree path; best_path without path_opt).
  std::int32_t tree_path_size() const;
  [[nodiscard]] Status tree_path(Vec<Dim>* out, std::int32_t capacity, std::int32_t* count) const;

  const IterationCounters& last_iteration() const { return last_; }
  TreeView<Dim> tree_view() const { return TreeView<Dim>(&pool_); }
  // Cell side of the grid spatial hash (re-chosen as the trees double), and its cell count.
  Scalar hash_cell_size() const { return hash_.cell_size(); }
  std::int32_t hash_cell_count() const { return hash_.cell_count(); }

  // Validate mode (O(n), not for the hot loop): parents acyclic and in the same tree, roots
  // where they belong, child lists consistent with parents, every node in its hash cell, each
  // cost equal to its parent's plus the edge length (relative tolerance), the budget kept, and,
  // with check_edges, every edge collision-free. Status world_changed when !world_current().
  [[nodiscard]] InvariantReport check_invariants(bool check_edges) const;

 protected:
  PlannerBase() = default;

  // Carves storage, validates the query and seeds the trees: the start root is node 0 and, when
  // two_trees, the goal root node 1.
  [[nodiscard]] Status init_base(const Params& params, const World<Dim>& world,
                                 const Vec<Dim>& start, const Vec<Dim>& goal, void* storage,
                                 std::size_t storage_bytes, bool two_trees);

  // Begins an iteration: resets the counters, prunes (Params::prune) and, when the budget is
  // full and the policy is recycle, frees up to `slots` nodes (RRT* wants 2 until it has a path:
  // the new vertex and the goal). Returns not_initialized, or node_budget_reached when the
  // budget is full and the policy is stop (nothing done); with ok, *run is false when no node
  // could be freed: the iteration then inserts nothing (it still counts).
  [[nodiscard]] Status begin_iteration(bool* run, std::int32_t slots = 1);
  void end_iteration() {
    if (params_.path_opt) optimise_path();
    ++iterations_;
  }
  // Path optimisation (Params::path_opt; path_optimizer.hpp): takes over the trees' best path
  // when there is none yet or the trees found a cheaper one, then spends the step's share on it.
  void optimise_path();
  // Copies the trees' best path into path_ when it fits and is shorter; false if not.
  bool load_tree_path(detail::PathWork& work);
  bool path_active() const { return path_.size() > 0; }

  // Pruning and recycling (planner_base.cpp; docs/design.md).
  // |n - t|, t the other tree's root (RRT*: the goal), and g(n) + |n - t|: a lower bound on the
  // cost of any path that reaches n through its tree path.
  Scalar distance_to_target(NodeIndex n) const;
  Scalar lower_bound_through(NodeIndex n) const;
  // Spends up to prune_budget steps on removing subtrees whose top fails the bound.
  void prune_step();
  // Frees one leaf (not a root, not a solution end) chosen by the recycling rule; false if none
  // was found or it could not be unlinked within the bounded mode's walk limits.
  bool recycle_one();
  // Unlinks node (a leaf, not a root) from its parent's child list and its grid chain and
  // releases it. first_child: node is its parent's first child (no list walk). false, nothing
  // changed, when a bounded walk gives up.
  bool remove_leaf(NodeIndex node, bool first_child);
  // Pruning is on, a path exists, and a vertex at x with this cost-to-come in `tree` would fail
  // the bound (the trees' own cost) at once: it could improve nothing (no connection through it is
  // cheaper than the best path, and whatever it rewired would fail too), so the planners do not
  // insert it.
  bool doomed(const Vec<Dim>& x, Scalar cost, std::uint8_t tree) const {
    if (!pruning_active()) return false;
    const Vec<Dim>& target = tree == kGoalTree ? start_ : goal_;
    return cost + distance(x, target) > tree_cost() * (Scalar(1) + kPruneSlack);
  }
  bool pruning_active() const { return params_.prune && has_solution(); }
  bool removable_leaf(NodeIndex n) const {
    return pool_.alive(n) && pool_.parents[n] != kNoNode && pool_.first_child[n] == kNoNode &&
           n != solution_a_ && n != solution_b_;
  }

  // Sample(i): up to sample_attempts draws (uniform in the bounds, or informed: see Sampling);
  // true when x is free.
  bool sample_free(Vec<Dim>& x);
  // One draw uniform in the informed set of cost c (c > |goal - start|): a point of the unit
  // ball by rejection from the cube (only +, *, <: the same on every platform; at most
  // kBallAttempts tries, else the centre), stretched by the semi-axes and turned onto the
  // start-goal axis. The caller rejects it against the bounds.
  Vec<Dim> sample_informed(Scalar c);
  // Uniform in the unit ball (kBallAttempts rejection tries, else the centre).
  Vec<Dim> sample_unit_ball();
  // Params::path_bias: uniform in a ball around a uniformly chosen vertex of the best path.
  Vec<Dim> sample_near_path();
  static constexpr int kBallAttempts = 32;

  // A near list: the up-to-K nearest nodes of one tree within the ball, then sorted by key.
  struct NearList {
    detail::NearEntry* entries = nullptr;
    std::int32_t size = 0;
  };

  // NearVertices for the trees in tree_mask (bit t for tree t): the K nearest per tree within
  // radius r of x. Entries get node and dist; keys are not yet set.
  void near_vertices(const Vec<Dim>& x, Scalar r, unsigned tree_mask, NearList* lists);
  // NearestVertex for the trees in tree_mask: a one-entry list per tree (empty if the tree is).
  void nearest_vertex(const Vec<Dim>& x, unsigned tree_mask, NearList* lists);
  // The same for one tree t, by walking its vertices from the root instead of the grid:
  // pool_.tree_live[t] vertices visited (counted as hash_nodes), the same vertex as an uncapped
  // nearest_vertex (the exact nearest, ties to the lower index). Cheaper than the grid when t
  // is small and x lies among the other tree's vertices, which the grid's rings walk too.
  void nearest_by_walk(const Vec<Dim>& x, std::uint8_t t, NearList& list);
  // GetSortedList (Algorithm 2), lazily: sets key = cost(x') + d(x', x). ChooseBestParent then
  // visits the entries in ascending (key, index) order, sorting only as far as the choice needs
  // (usually one entry); the entries stay a permutation of the near set for RewireVertices.
  void sort_list(NearList& list) const;
  // With a finite max_edge_length, moves x (the sample of a nearest-vertex fallback, lists of at
  // most one entry) to within that length of the nearest of them, and updates their distances.
  void steer_to_fallback(Vec<Dim>& x, NearList* lists, unsigned tree_mask) const;
  // B-RRT*'s Extend: the point at most `step` from `from` towards `to`.
  Vec<Dim> extend(const Vec<Dim>& from, const Vec<Dim>& to, Scalar step) const;
  // The Extend step for near radius r: Params::extend_step, or r (already capped by eta).
  Scalar extend_length(Scalar r) const { return params_.extend_step > 0 ? params_.extend_step : r; }
  // Drops entries whose edge would exceed max_edge_length.
  void drop_long_edges(NearList& list) const;
  // ChooseBestParent (Algorithm 3): the index of the lowest-key entry whose segment to x is free,
  // or -1. Entries before it are the ones tried, in ascending key order; at most K^2 / 2
  // comparisons when every entry is tried. The pass starts at entry `from` (entries before it
  // were tried by an earlier step). In the bounded mode (Params::max_motion_checks) the passes
  // of one step share Q checks; a pass that runs out returns kPassPending with resume_.next
  // set, and the planner saves what else it needs in resume_ and goes on next step.
  static constexpr std::int32_t kPassPending = -2;
  std::int32_t choose_best_parent(const Vec<Dim>& x, NearList& list, std::int32_t from = 0);

  // InsertVertex: a new node at x in parent's tree, cost-to-come cost. Requires !budget_full().
  NodeIndex insert_vertex(const Vec<Dim>& x, NodeIndex parent, Scalar cost);
  // RewireVertices (Algorithm 4): every entry x' that x_new reaches more cheaply through a free
  // segment becomes x_new's child; the cost change propagates to its descendants. `first`, if
  // not kNoNode, is a candidate tried before the list whether or not the list holds it (RRT*'s
  // goal vertex within reach of x_new).
  void rewire_vertices(NodeIndex x_new, const NearList& list, NodeIndex skip,
                       NodeIndex first = kNoNode);
  // Makes child a child of new_parent with the given cost and propagates to its descendants.
  // false (nothing changed) when the bounded mode's unlink walk limit is reached.
  bool reparent(NodeIndex child, NodeIndex new_parent, Scalar new_cost);
  // Descendants of root, visiting at most limit of them (limit + 1 means "more than limit").
  std::int32_t count_descendants(NodeIndex root, std::int32_t limit);

  // Offers the path start -> ... -> a -- b -> ... -> goal (a in the start tree, b in the goal
  // tree; for RRT* a is the goal vertex and b is kNoNode). Kept when cheaper than the live best.
  void offer_solution(NodeIndex a, NodeIndex b);
  // Every planner's init() ends with this: the straight motion start -> goal, one exact motion
  // check (none when start == goal: the state is checked already), within max_edge_length.
  // Free, it is the optimum: the path [start, goal] of cost |goal - start| (0 when they
  // coincide), found at iteration 0. Two trees: the roots' pair (0, 1); RRT*: the goal vertex
  // under the root. last_iteration() then holds this check's counts (init's grid build aside).
  void connect_direct();
  // A new vertex x_new within `reach` of the other tree's root R is tried against it: one exact
  // motion check (counted against max_motion_checks) of x_new -- R, x_new's cheapest possible
  // connection to that tree (any other vertex y of it has g(y) + |y - x_new| >= |R - x_new|).
  // Skipped when that path could not beat the best one, or when `tried`, the list of a
  // connection pass that has run, holds R: the pass tried R first. offer_root offers the path.
  RootCheck check_root(NodeIndex x_new, Scalar reach, const NearList* tried);
  Scalar root_joint_cost(NodeIndex x_new) const;
  void offer_root(NodeIndex x_new);

  Scalar distance(const Vec<Dim>& p, const Vec<Dim>& q) const { return (p - q).norm(); }
  // The cost of start .. a -- b .. goal (b may be kNoNode), as offered and as read live.
  Scalar path_cost(NodeIndex a, NodeIndex b) const;
  bool motion_free(const Vec<Dim>& p, const Vec<Dim>& q);
  bool state_free(const Vec<Dim>& x);

  // Re-sizes the grid for the current node count and re-inserts every node (see the .cpp).
  void rebuild_hash();

  Params params_{};
  const World<Dim>* world_ = nullptr;
  std::uint64_t world_generation_ = 0;  // world_->generation() at init
  NodeIndex* heads_ = nullptr;          // grid cell heads (caller storage)
  std::int32_t rebuilt_at_ = 0;         // node count at which the grid is rebuilt next
  Scalar radius_cap_ = kInfinity;       // bounded mode: the near radius that max_near_cells allows
  Mat<Dim> informed_rotation_ = Mat<Dim>::Identity();  // maps e_1 onto (goal - start) / |...|
  Vec<Dim> start_ = Vec<Dim>::Zero();
  Vec<Dim> goal_ = Vec<Dim>::Zero();
  detail::NodePool<Dim> pool_{};
  detail::SpatialHash<Dim> hash_{};
  detail::Pcg32 rng_{};
  NearList lists_[2]{};                   // per tree (storage from the caller's buffer)
  detail::NearEntry* scratch_ = nullptr;  // K entries
  Scalar gamma_ = 0;
  bool two_trees_ = false;
  bool initialized_ = false;
  bool budget_reached_ = false;
  NodeIndex prune_root_ = kNoNode;  // top of the subtree being pruned (it spans iterations)
  NodeIndex prune_cursor_ = 0;      // the pruning sweep's next id
  NodeIndex recycle_cursor_ = 0;    // the recycling fallback sweep's next id
  std::int32_t prune_quiet_ = 0;    // ids swept since the last removal or insertion
  detail::Pcg32 recycle_rng_{};     // its own stream: recycling leaves the samples unchanged
  std::int64_t iterations_ = 0;
  NodeIndex solution_a_ = kNoNode;
  NodeIndex solution_b_ = kNoNode;
  std::int64_t first_solution_iteration_ = -1;
  Scalar first_solution_cost_ = kInfinity;
  IterationCounters last_{};
  detail::PathOptimizer<Dim> path_{};  // the optimised best path (Params::path_opt)
  // Bounded mode: a ChooseBestParent pass that spans steps (stage 0: none; each planner numbers
  // its own passes). While one is pending, no node is inserted or removed, so the lists and
  // `node` stay valid.
  struct Resume {
    std::uint8_t stage = 0;
    std::uint8_t tree = 0;         // IB-RRT*: the list the pass is on
    bool connection = false;       // IB-RRT*: the iteration's Connection flag
    std::int32_t next = 0;         // the list entry the pass goes on from
    std::int32_t best[2]{-1, -1};  // IB-RRT*: the passes' results so far
    NodeIndex node = kNoNode;      // B-RRT*: the vertex inserted before its connection pass
    Vec<Dim> x = Vec<Dim>::Zero();
  } resume_{};
  std::int32_t checks_left_ = -1;  // the step's motion checks left for its passes (-1: no cap)
};

// The anytime interface, the same for every planner P with `Status step()`.
// solved, else node_budget_reached when the budget was reached (for the stop policy: it is
// full), else no_solution_yet.
template <class P>
[[nodiscard]] Status finish_status(const P& planner) {
  if (planner.has_solution()) return Status::solved;
  return planner.budget_reached() ? Status::node_budget_reached : Status::no_solution_yet;
}

// Runs until stop(planner) is true, the node budget is reached, or step() fails.
// Returns solved when a path exists at the end, else node_budget_reached / no_solution_yet,
// or step()'s error; not_initialized or world_changed even when no step runs.
template <class P, class Stop>
[[nodiscard]] Status solve_until(P& planner, Stop&& stop) {
  if (!planner.initialized()) return Status::not_initialized;
  if (!planner.world_current()) return Status::world_changed;
  while (!stop(static_cast<const P&>(planner))) {
    const Status s = planner.step();
    if (s == Status::node_budget_reached) break;
    if (s != Status::ok) return s;
  }
  return finish_status(planner);
}

// Runs `iterations` more iterations (fewer if the budget is reached first). The count is
// saturating: INT64_MAX means "until the budget or an error stops it". A negative count is
// invalid_argument (nothing runs).
template <class P>
[[nodiscard]] Status solve(P& planner, std::int64_t iterations) {
  if (iterations < 0) return Status::invalid_argument;
  const std::int64_t done = planner.iterations();
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
  const std::int64_t end = iterations > kMax - done ? kMax : done + iterations;
  return solve_until(planner, [end](const P& p) { return p.iterations() >= end; });
}

}  // namespace ibrrt::inline IBRRT_ABI
