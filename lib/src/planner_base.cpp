// ibrrt — the building blocks all planners share (see planner.hpp for the contracts).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "ibrrt/planner.hpp"

#include "ibrrt/detail/portable_math.hpp"

namespace ibrrt::inline IBRRT_ABI {

Status validate(const Params& p) {
  if (p.max_nodes < kMinNodes || p.max_nodes > kMaxNodesLimit) return Status::invalid_argument;
  if (!(p.gamma >= 0) || !std::isfinite(p.gamma)) return Status::invalid_argument;
  if (p.max_neighbours < 1 || p.max_neighbours > kMaxNeighboursLimit) {
    return Status::invalid_argument;
  }
  if (!(p.max_edge_length > 0)) return Status::invalid_argument;  // infinity is allowed, NaN not
  if (!(p.extend_step >= 0) || !std::isfinite(p.extend_step)) return Status::invalid_argument;
  if (p.sample_attempts < 1 || p.sample_attempts > (1 << 20)) return Status::invalid_argument;
  // Bounded-mode caps: 0 (off) or positive; a near ball spans at least 3 cells per axis in 3D.
  if (p.max_near_cells < 0 || (p.max_near_cells > 0 && p.max_near_cells < 27)) {
    return Status::invalid_argument;
  }
  if (p.max_query_visits < 0 || p.max_nearest_cells < 0 || p.propagation_budget < 0 ||
      p.max_unlink_steps < 0 || p.max_motion_checks < 0) {
    return Status::invalid_argument;
  }
  if (!(p.path_bias >= 0 && p.path_bias <= 1) ||
      !(p.path_bias_radius > 0 && p.path_bias_radius <= kMaxPathBiasRadius)) {
    return Status::invalid_argument;
  }
  if (p.sampling != Sampling::uniform && p.sampling != Sampling::informed) {
    return Status::invalid_argument;
  }
  // The pruning and recycling caps are checked whether or not they are in use, so that turning
  // a feature on never makes valid params invalid.
  if (p.prune_budget < 1 || p.prune_budget > kMaxPruneBudget) return Status::invalid_argument;
  if (p.budget_policy != BudgetPolicy::stop && p.budget_policy != BudgetPolicy::recycle) {
    return Status::invalid_argument;
  }
  if (p.recycle_candidates < 1 || p.recycle_candidates > kMaxRecycleCandidates) {
    return Status::invalid_argument;
  }
  if (p.path_opt_checks < 1 || p.path_opt_checks > kMaxPathOptWork || p.path_opt_vertices < 1 ||
      p.path_opt_vertices > kMaxPathOptWork || p.max_path_points < kMinPathPoints ||
      p.max_path_points > kMaxPathPoints) {
    return Status::invalid_argument;
  }
  return Status::ok;
}

namespace {

using detail::portable_log;
using detail::portable_root;

// The RRT* radius constant of Karaman & Frazzoli (2011, Thm. 38), times 1.1 as OMPL's
// rewire_factor does: gamma* = 2 (1 + 1/d)^(1/d) (mu / zeta_d)^(1/d).
template <int Dim>
Scalar default_gamma(Scalar measure) {
  constexpr Scalar kPi = Scalar(3.14159265);
  const Scalar zeta = Dim == 2 ? kPi : Scalar(4) / 3 * kPi;  // unit-ball volume
  const Scalar g = 2 * portable_root<Dim>(1 + Scalar(1) / Dim) * portable_root<Dim>(measure / zeta);
  return Scalar(1.1) * g;
}

template <int Dim>
Scalar radius_for(Scalar gamma, std::int32_t nodes, Scalar eta) {
  const auto n = static_cast<Scalar>(nodes + 1);
  const Scalar r = gamma * portable_root<Dim>(portable_log(n) / n);
  return r < eta ? r : eta;
}

// Orders near entries by (key, node): the paper's ascending cost, ties broken by index so that
// the result does not depend on the sort algorithm. (Function objects, so std::sort inlines them.)
struct ByKey {
  bool operator()(const detail::NearEntry& x, const detail::NearEntry& y) const {
    return x.key < y.key || (x.key == y.key && x.node < y.node);
  }
};
constexpr ByKey by_key{};

// Max-heap order on (squared distance, node) for keeping the K nearest.
struct ByDist {
  bool operator()(const detail::NearEntry& x, const detail::NearEntry& y) const {
    return x.dist < y.dist || (x.dist == y.dist && x.node < y.node);
  }
};
constexpr ByDist by_dist{};

}  // namespace

template <int Dim>
Status PlannerBase<Dim>::init_base(const Params& params, const World<Dim>& world,
                                   const Vec<Dim>& start, const Vec<Dim>& goal, void* storage,
                                   std::size_t storage_bytes, bool two_trees) {
  // Everything is checked before anything is written: a failed init() leaves the planner as it
  // was (initialised with its tree and world, or not), and every query agrees with that state.
  if (const Status s = validate(params); s != Status::ok) return s;
  // Valid params whose storage this target cannot address (a 32-bit size_t): bytes_required 0.
  if (bytes_required(params) == 0) return Status::invalid_argument;
  if (!world.finalized()) return Status::world_not_finalized;
  if (!start.allFinite() || !world.state_free(start)) return Status::invalid_start;
  if (!goal.allFinite() || !world.state_free(goal)) return Status::invalid_goal;
  const auto layout = detail::Layout<Dim>::make(params);
  if (storage == nullptr || storage_bytes < layout.total) return Status::storage_too_small;
  if (reinterpret_cast<std::uintptr_t>(storage) % kStorageAlignment != 0) {
    return Status::storage_misaligned;
  }

  auto* base = static_cast<std::byte*>(storage);
  if (params.prefault_storage) {
    // First, so that every page of the storage is written here and none first in a step().
    for (std::size_t i = 0; i < layout.total; ++i) base[i] = std::byte{0};
  }
  params_ = params;
  world_ = &world;
  world_generation_ = world.generation();
  start_ = start;
  goal_ = goal;
  two_trees_ = two_trees;
  pool_.positions = reinterpret_cast<Scalar*>(base + layout.positions);
  pool_.costs = reinterpret_cast<Scalar*>(base + layout.costs);
  pool_.parents = reinterpret_cast<NodeIndex*>(base + layout.parents);
  pool_.first_child = reinterpret_cast<NodeIndex*>(base + layout.first_child);
  pool_.next_sibling = reinterpret_cast<NodeIndex*>(base + layout.next_sibling);
  pool_.hash_next = reinterpret_cast<NodeIndex*>(base + layout.hash_next);
  pool_.tree = reinterpret_cast<std::uint8_t*>(base + layout.tree);
  pool_.capacity = params.max_nodes;
  pool_.size = 0;
  pool_.live = 0;
  pool_.tree_live[0] = pool_.tree_live[1] = 0;
  pool_.free_head = kNoNode;
  auto* near = reinterpret_cast<detail::NearEntry*>(base + layout.near_lists);
  const auto k = static_cast<std::size_t>(params.max_neighbours);
  lists_[0] = NearList{near, 0};
  lists_[1] = NearList{near + k, 0};
  scratch_ = near + 2 * k;
  path_.init(params.path_opt ? static_cast<void*>(base + layout.path) : nullptr,
             params.path_opt ? params.max_path_points : 0, params.seed,
             detail::path_rounding_guard<Dim>(world.bounds()));

  gamma_ = params.gamma > 0 ? params.gamma : default_gamma<Dim>(world.bounds_measure());
  // The informed set's frame: a Householder reflection taking e_1 to the start-goal direction
  // (a reflection is as good as a rotation for a set symmetric about its axes).
  informed_rotation_ = Mat<Dim>::Identity();
  if (const Scalar d = distance(start, goal); d > 0) {
    const Vec<Dim> a = (goal - start) / d;
    Vec<Dim> w = Vec<Dim>::Unit(0) - a;
    if (w.squaredNorm() > Scalar(1e-12)) {
      informed_rotation_ -= Scalar(2) * (w * w.transpose()) / w.squaredNorm();
    }
  }
  heads_ = reinterpret_cast<NodeIndex*>(base + layout.cells);
  rebuilt_at_ = 0;
  rng_.seed_with(params.seed, 0x1b873593u);
  recycle_rng_.seed_with(params.seed, 0x85ebca6bu);
  prune_root_ = kNoNode;
  prune_cursor_ = 0;
  recycle_cursor_ = 0;
  prune_quiet_ = 0;
  resume_ = Resume{};

  iterations_ = 0;
  solution_a_ = solution_b_ = kNoNode;
  first_solution_iteration_ = -1;
  first_solution_cost_ = kInfinity;
  last_ = IterationCounters{};

  pool_.allocate(start, 0, kStartTree);
  if (two_trees) pool_.allocate(goal, 0, kGoalTree);
  budget_reached_ = pool_.full();
  rebuild_hash();
  initialized_ = true;
  return Status::ok;
}

template <int Dim>
void PlannerBase<Dim>::rebuild_hash() {
  // Size the grid for the node count this rebuild lasts until (twice the current one, at least
  // kFirstRebuild): cells half as wide as the near radius there. A grid sized for the full budget
  // would leave a young tree's queries scanning thousands of empty cells (20x slower iterations at
  // a 2M budget); one sized for too few nodes fills each cell. Measured on 2D-Cluttered (A) with
  // IB-RRT* at 100k nodes: side r/2 walks 127 chain entries per iteration for 84 neighbours, side r
  // walks 178; the walk is memory-bound, so fewer entries win.
  // The bounded mode sizes the grid once, for the full budget: a rebuild is O(nodes).
  constexpr std::int32_t kFirstRebuild = 256;
  // Counts are of live nodes: after pruning, ids are sparse and size overstates the tree.
  const std::int32_t lasts_until =
      params_.bounded() ? pool_.capacity
                        : std::min(pool_.capacity, std::max(kFirstRebuild, 2 * pool_.live));
  const Scalar r = radius_for<Dim>(effective_gamma(), lasts_until, params_.max_edge_length);
  hash_.init(world_->bounds(), r / 2, heads_, detail::cell_capacity(pool_.capacity));
  // A ball of radius s (m - 2) / 2 spans at most m cells per axis, so m^Dim <= max_near_cells.
  radius_cap_ = kInfinity;
  if (params_.max_near_cells > 0) {
    const auto m = static_cast<std::int32_t>(
        std::floor(std::pow(static_cast<double>(params_.max_near_cells), 1.0 / Dim) + 1e-9));
    radius_cap_ = hash_.cell_size() * static_cast<Scalar>(m - 2) * Scalar(0.4999);
  }
  for (NodeIndex n = 0; n < pool_.size; ++n) {
    if (pool_.alive(n)) hash_.insert(pool_, n);
  }
  last_.hash_rebuild_nodes += static_cast<std::uint32_t>(pool_.live);
  rebuilt_at_ = params_.bounded() ? pool_.capacity + 1 : lasts_until;
}

template <int Dim>
Status PlannerBase<Dim>::begin_iteration(bool* run, std::int32_t slots) {
  *run = false;
  if (!initialized_) return Status::not_initialized;
  if (!world_current()) return Status::world_changed;
  last_ = IterationCounters{};
  checks_left_ = params_.max_motion_checks > 0 ? params_.max_motion_checks : -1;
  // A pass left pending goes on first. Nothing was inserted since it began, so the slot its
  // iteration freed is still free; and no removal may run, since its lists refer to nodes.
  if (resume_.stage != 0) {
    *run = true;
    return Status::ok;
  }
  // Before the sample, so that no removal can touch a node this iteration's lists refer to.
  if (pruning_active()) prune_step();
  const bool recycle = params_.budget_policy == BudgetPolicy::recycle;
  if (recycle && pool_.capacity - pool_.live < slots) {
    // The budget binds now even if it never filled: RRT* without a path keeps a slot for the
    // goal, so its count stops one short.
    budget_reached_ = true;
    for (std::int32_t k = 0; k < slots && pool_.capacity - pool_.live < slots; ++k) {
      if (!recycle_one()) break;
    }
  }
  if (!pool_.full()) {
    *run = true;
    return Status::ok;
  }
  // Full. recycle: nothing could be freed this time (rare: the probes and the sweep found no
  // leaf off the best path); try again next iteration. stop: the run is over once a whole
  // pruning sweep since the last insertion has found nothing more to remove.
  if (recycle || (pruning_active() && prune_quiet_ < pool_.size)) {
    return Status::ok;
  }
  return Status::node_budget_reached;
}

template <int Dim>
Scalar PlannerBase<Dim>::distance_to_target(NodeIndex n) const {
  return distance(pool_.position(n), pool_.tree[n] == kGoalTree ? start_ : goal_);
}

template <int Dim>
Scalar PlannerBase<Dim>::lower_bound_through(NodeIndex n) const {
  return pool_.costs[n] + distance_to_target(n);
}

template <int Dim>
bool PlannerBase<Dim>::remove_leaf(NodeIndex node, bool first_child) {
  IBRRT_ASSERT(removable_leaf(node));
  // Find both links before changing either, so that a bounded walk that gives up leaves the
  // node fully linked.
  NodeIndex* link = nullptr;
  if (first_child) {
    link = &pool_.first_child[pool_.parents[node]];
    IBRRT_ASSERT(*link == node);
    ++last_.unlink_steps;
  } else {
    link = pool_.find_child_link(node, static_cast<std::uint32_t>(params_.max_unlink_steps),
                                 last_.unlink_steps);
    if (link == nullptr) return false;
  }
  if (!hash_.remove(pool_, node, static_cast<std::uint32_t>(params_.max_query_visits),
                    last_.unlink_steps)) {
    return false;
  }
  pool_.unlink_child(node, link);
  pool_.release(node);
  ++last_.removed;
  return true;
}

template <int Dim>
void PlannerBase<Dim>::prune_step() {
  // A node n whose bound g(n) + |n - t| exceeds c lies on no path cheaper than c through its
  // tree path, and the bound only grows down the tree (g grows by each edge, |n - t| shrinks by
  // at most that edge), so n's whole subtree goes. The subtree is removed leaves first, by a
  // walk down first children (each removed leaf is its parent's first child: O(1) to unlink),
  // one step per node walked, tested or removed, prune_budget steps per iteration. The top is
  // re-tested each iteration: rewiring between iterations may have lowered its cost. A walk the
  // budget interrupts resumes from where it stopped (a descendant of the top, so prunable too;
  // the nodes above it are found again by the sweep).
  const Scalar limit = tree_cost() * (Scalar(1) + kPruneSlack);
  auto prunable = [&](NodeIndex n) {
    return pool_.alive(n) && pool_.parents[n] != kNoNode && lower_bound_through(n) > limit;
  };
  NodeIndex at = kNoNode;  // the walk's node in prune_root_'s subtree, this iteration
  for (std::int32_t budget = params_.prune_budget; budget > 0; --budget) {
    ++last_.removal_steps;
    if (prune_root_ == kNoNode) {  // the sweep: test the next id
      if (prune_cursor_ >= pool_.size) prune_cursor_ = 0;
      const NodeIndex n = prune_cursor_++;
      if (prune_quiet_ < pool_.size) ++prune_quiet_;  // reset only by a removal (below)
      if (prunable(n)) prune_root_ = at = n;
      continue;
    }
    if (at == kNoNode) {  // resuming a walk
      if (prunable(prune_root_)) {
        at = prune_root_;
      } else {
        prune_root_ = kNoNode;
      }
      continue;
    }
    if (pool_.first_child[at] != kNoNode) {
      at = pool_.first_child[at];
      continue;
    }
    // A leaf. A solution end stays (so does every node above it, which keeps a child): the
    // best path is never broken, whatever rounding did to the bound.
    const NodeIndex parent = pool_.parents[at];
    const bool top = at == prune_root_;
    if (at == solution_a_ || at == solution_b_ || !remove_leaf(at, !top)) {
      prune_root_ = at = kNoNode;
      continue;
    }
    prune_quiet_ = 0;
    if (top) {
      prune_root_ = at = kNoNode;
    } else {
      at = parent;
    }
  }
  if (at != kNoNode) prune_root_ = at;
}

template <int Dim>
bool PlannerBase<Dim>::recycle_one() {
  // The rule (docs/design.md measures it against a random leaf and others): among the leaves
  // that recycle_candidates uniform probes of the ids hit, the worst. Once a path of cost c
  // exists, worst is the largest bound g + |x - t|: the leaf least likely to lie on a cheaper
  // path (the ones above c go first). Before, it is the largest |x - t|: removing the largest
  // g + h there would cut the deep branches that are working their way towards the other end
  // through the obstacles, which at 300 nodes kept (A) from being solved at all. Probes draw
  // from their own stream, so recycling leaves the sample sequence alone.
  NodeIndex best = kNoNode;
  Scalar worst = 0;
  const bool solved = has_solution();
  const auto ids = static_cast<std::uint64_t>(pool_.size);
  for (std::int32_t k = 0; k < params_.recycle_candidates; ++k) {
    ++last_.removal_steps;
    const auto n = static_cast<NodeIndex>((std::uint64_t{recycle_rng_.next_u32()} * ids) >> 32);
    if (!removable_leaf(n)) continue;
    const Scalar score = solved ? lower_bound_through(n) : distance_to_target(n);
    if (best == kNoNode || score > worst || (score == worst && n < best)) {
      best = n;
      worst = score;
    }
  }
  for (std::int32_t k = 0; best == kNoNode && k < kRecycleSweep; ++k) {
    ++last_.removal_steps;
    if (recycle_cursor_ >= pool_.size) recycle_cursor_ = 0;
    const NodeIndex n = recycle_cursor_++;
    if (removable_leaf(n)) best = n;
  }
  return best != kNoNode && remove_leaf(best, false);
}

template <int Dim>
Scalar PlannerBase<Dim>::effective_gamma() const {
  if (params_.sampling != Sampling::informed || !has_solution()) return gamma_;
  // Informed sampling puts every new sample in the prolate hyperspheroid of the best cost c, so
  // the radius follows that set's measure, as Informed RRT* does: gamma scales with
  // (mu_informed / mu_bounds)^(1/d), mu_informed = zeta_d (c/2) ((c^2 - c_min^2)/4)^((d-1)/2).
  const Scalar c = best_cost();
  const Scalar c_min = distance(start_, goal_);
  const Scalar q = (c * c - c_min * c_min) / 4;
  constexpr Scalar kPi = Scalar(3.14159265);
  const Scalar zeta = Dim == 2 ? kPi : Scalar(4) / 3 * kPi;
  const Scalar mu = zeta * (c / 2) * (Dim == 2 ? std::sqrt(q) : q);
  const Scalar mu_bounds = world_->bounds_measure();
  if (!(mu < mu_bounds)) return gamma_;
  return gamma_ * detail::portable_root<Dim>(mu / mu_bounds);
}

template <int Dim>
Scalar PlannerBase<Dim>::near_radius() const {
  const Scalar r = radius_for<Dim>(effective_gamma(), pool_.live, params_.max_edge_length);
  return r < radius_cap_ ? r : radius_cap_;
}

template <int Dim>
bool PlannerBase<Dim>::state_free(const Vec<Dim>& x) {
  ++last_.state_checks;
  CollisionStats stats;
  const bool free = world_->state_free(x, &stats);
  last_.narrowphase += stats.narrowphase;
  return free;
}

template <int Dim>
bool PlannerBase<Dim>::motion_free(const Vec<Dim>& p, const Vec<Dim>& q) {
  ++last_.motion_checks;
  CollisionStats stats;
  const bool free = world_->motion_free(p, q, &stats);
  last_.narrowphase += stats.narrowphase;
  return free;
}

template <int Dim>
bool PlannerBase<Dim>::sample_free(Vec<Dim>& x) {
  const Aabb<Dim>& b = world_->bounds();
  const Scalar c = best_cost();
  const bool informed =
      params_.sampling == Sampling::informed && c < kInfinity && c > distance(start_, goal_);
  const bool biased = params_.path_bias > 0 && has_solution();
  for (std::int32_t attempt = 0; attempt < params_.sample_attempts; ++attempt) {
    ++last_.samples;
    if (biased && rng_.uniform(Scalar(0), Scalar(1)) < params_.path_bias) {
      x = sample_near_path();
      // Outside the bounds, or where no path through x can beat c: a wasted draw.
      if (!world_->in_bounds(x) || distance(x, start_) + distance(x, goal_) >= c) continue;
    } else if (informed) {
      x = sample_informed(c);
      if (!world_->in_bounds(x)) continue;  // rejection against the bounds only
    } else {
      for (int i = 0; i < Dim; ++i) x[i] = rng_.uniform(b.lo[i], b.hi[i]);
    }
    if (state_free(x)) return true;
  }
  return false;
}

template <int Dim>
Vec<Dim> PlannerBase<Dim>::sample_unit_ball() {
  for (int attempt = 0; attempt < kBallAttempts; ++attempt) {
    Vec<Dim> p;
    for (int i = 0; i < Dim; ++i) p[i] = rng_.uniform(Scalar(-1), Scalar(1));
    if (p.squaredNorm() <= Scalar(1)) return p;
  }
  return Vec<Dim>::Zero();
}

template <int Dim>
Vec<Dim> PlannerBase<Dim>::sample_near_path() {
  // A vertex of the best path, uniformly: count the path's vertices (at most kPathBiasWalk per
  // side, so the walk is bounded), draw an index, walk to it. The goal tree's side is empty for
  // RRT*, whose solution end a is the goal vertex.
  NodeIndex ends[2] = {solution_a_, solution_b_};
  std::int32_t lengths[2] = {0, 0};
  for (int side = 0; side < 2; ++side) {
    for (NodeIndex n = ends[side]; n != kNoNode && lengths[side] < kPathBiasWalk;
         n = pool_.parents[n]) {
      ++lengths[side];
    }
  }
  const auto total = static_cast<std::uint64_t>(lengths[0] + lengths[1]);
  auto pick = static_cast<std::int32_t>((std::uint64_t{rng_.next_u32()} * total) >> 32);
  const int side = pick < lengths[0] ? 0 : 1;
  if (side == 1) pick -= lengths[0];
  last_.path_bias_steps += static_cast<std::uint32_t>(total) + static_cast<std::uint32_t>(pick);
  NodeIndex v = ends[side];
  for (; pick > 0; --pick) v = pool_.parents[v];
  return pool_.position(v) + (params_.path_bias_radius * near_radius()) * sample_unit_ball();
}

template <int Dim>
Vec<Dim> PlannerBase<Dim>::sample_informed(Scalar c) {
  const Vec<Dim> ball = sample_unit_ball();
  const Scalar c_min = distance(start_, goal_);
  Vec<Dim> axes = Vec<Dim>::Constant(std::sqrt(c * c - c_min * c_min) / 2);
  axes[0] = c / 2;
  return informed_rotation_ * ball.cwiseProduct(axes) + (start_ + goal_) / 2;
}

template <int Dim>
void PlannerBase<Dim>::near_vertices(const Vec<Dim>& x, Scalar r, unsigned tree_mask,
                                     NearList* lists) {
  const std::int32_t k = params_.max_neighbours;
  for (unsigned t = 0; t < 2; ++t) {
    if (tree_mask & (1u << t)) lists[t].size = 0;
  }
  // Keep the K nearest of each tree: a max-heap on (squared distance, index) once full.
  last_.hash_cells += hash_.for_each_in_ball(
      pool_, x, r, last_.hash_nodes,
      [&](NodeIndex n, Scalar d2) {
        const unsigned t = pool_.tree[n];
        if (!(tree_mask & (1u << t))) return;
        NearList& l = lists[t];
        const detail::NearEntry e{n, d2, 0};
        if (l.size < k) {  // not full: append; the heap is built only if the ball overflows
          l.entries[l.size++] = e;
          if (l.size == k) std::make_heap(l.entries, l.entries + k, by_dist);
        } else if (by_dist(e, l.entries[0])) {
          std::pop_heap(l.entries, l.entries + l.size, by_dist);
          l.entries[l.size - 1] = e;
          std::push_heap(l.entries, l.entries + l.size, by_dist);
        }
      },
      // Once every requested list holds K, nothing beyond the farthest kept can enter: the
      // walk (nearest cells first) stops there. Where samples crowd (path bias, the informed
      // set late in a run) the ball of r(n) holds thousands of nodes and this walks a few
      // cells of it instead of all (docs/design.md, "Path bias").
      [&] {
        Scalar b = 0;
        for (unsigned t = 0; t < 2; ++t) {
          if (!(tree_mask & (1u << t))) continue;
          if (lists[t].size < k) return kInfinity;
          if (lists[t].entries[0].dist > b) b = lists[t].entries[0].dist;
        }
        return b;
      },
      static_cast<std::uint32_t>(params_.max_query_visits));
  for (unsigned t = 0; t < 2; ++t) {
    if (!(tree_mask & (1u << t))) continue;
    for (std::int32_t i = 0; i < lists[t].size; ++i) {
      lists[t].entries[i].dist = std::sqrt(lists[t].entries[i].dist);
    }
    last_.near_entries += static_cast<std::uint32_t>(lists[t].size);
  }
}

template <int Dim>
void PlannerBase<Dim>::nearest_vertex(const Vec<Dim>& x, unsigned tree_mask, NearList* lists) {
  NodeIndex best[2];
  Scalar best_d2[2];
  std::uint32_t cap = static_cast<std::uint32_t>(params_.max_nearest_cells);
  if (cap == 0 && pruning_active()) cap = kPrunedNearestCells;
  last_.hash_cells += hash_.nearest(pool_, x, tree_mask, best, best_d2, last_.hash_nodes, cap,
                                    static_cast<std::uint32_t>(params_.max_query_visits));
  for (unsigned t = 0; t < 2; ++t) {
    if (!(tree_mask & (1u << t))) continue;
    lists[t].size = 0;
    if (best[t] != kNoNode) {
      lists[t].entries[0] = detail::NearEntry{best[t], std::sqrt(best_d2[t]), 0};
      lists[t].size = 1;
    }
  }
}

template <int Dim>
void PlannerBase<Dim>::nearest_by_walk(const Vec<Dim>& x, std::uint8_t t, NearList& list) {
  // The root of tree t is node t (init_base); the squared distance is computed as the grid's
  // nearest computes it, so that both pick the same vertex.
  NodeIndex best = t;
  Scalar best_d2 = (pool_.position(t) - x).squaredNorm();
  const std::int32_t walked = pool_.for_each_descendant(t, [&](NodeIndex n) {
    const Scalar d2 = (pool_.position(n) - x).squaredNorm();
    if (d2 < best_d2 || (d2 == best_d2 && n < best)) {
      best_d2 = d2;
      best = n;
    }
    return true;
  });
  last_.hash_nodes += static_cast<std::uint32_t>(walked) + 1;
  list.entries[0] = detail::NearEntry{best, std::sqrt(best_d2), 0};
  list.size = 1;
}

template <int Dim>
void PlannerBase<Dim>::sort_list(NearList& list) const {
  for (std::int32_t i = 0; i < list.size; ++i) {
    detail::NearEntry& e = list.entries[i];
    e.key = pool_.costs[e.node] + e.dist;
  }
}

template <int Dim>
void PlannerBase<Dim>::drop_long_edges(NearList& list) const {
  if (!(params_.max_edge_length < kInfinity)) return;
  std::int32_t kept = 0;
  for (std::int32_t i = 0; i < list.size; ++i) {
    // (A relative 1e-6 of slack: a steered sample lies eta away only up to rounding.)
    if (list.entries[i].dist <= params_.max_edge_length * Scalar(1.000001)) {
      list.entries[kept++] = list.entries[i];
    }
  }
  list.size = kept;
}

template <int Dim>
void PlannerBase<Dim>::steer_to_fallback(Vec<Dim>& x, NearList* lists, unsigned tree_mask) const {
  const Scalar eta = params_.max_edge_length;
  if (!(eta < kInfinity)) return;
  const detail::NearEntry* closest = nullptr;
  for (unsigned t = 0; t < 2; ++t) {
    if (!(tree_mask & (1u << t)) || lists[t].size == 0) continue;
    if (closest == nullptr || by_dist(lists[t].entries[0], *closest))
      closest = &lists[t].entries[0];
  }
  if (closest == nullptr || closest->dist <= eta) return;
  const Vec<Dim> from = pool_.position(closest->node);
  x = from + (x - from) * (eta / closest->dist);
  // The steered point is eta away only up to rounding: use the distance the tree will store
  // (found by fuzz/fuzz_planner; a nominal eta broke cost = parent's cost + edge).
  for (unsigned t = 0; t < 2; ++t) {
    if (!(tree_mask & (1u << t)) || lists[t].size == 0) continue;
    detail::NearEntry& e = lists[t].entries[0];
    e.dist = distance(pool_.position(e.node), x);
  }
}

template <int Dim>
Vec<Dim> PlannerBase<Dim>::extend(const Vec<Dim>& from, const Vec<Dim>& to, Scalar step) const {
  const Scalar d = distance(from, to);
  if (d <= step) return to;
  return from + (to - from) * (step / d);
}

template <int Dim>
std::int32_t PlannerBase<Dim>::choose_best_parent(const Vec<Dim>& x, NearList& list,
                                                  std::int32_t from) {
  // Algorithm 3, lines 1-3, over the list in ascending key order, sorted only as far as needed:
  // each round moves the smallest remaining entry to position i (a selection-sort step), so
  // entries [0, i) stay the ones tried, in order, and a pass can go on from i in a later step.
  detail::NearEntry* e = list.entries;
  for (std::int32_t i = from; i < list.size; ++i) {
    if (checks_left_ == 0) {  // bounded mode: this step's checks are spent
      resume_.next = i;
      return kPassPending;
    }
    if (checks_left_ > 0) --checks_left_;
    std::int32_t m = i;
    for (std::int32_t j = i + 1; j < list.size; ++j) {
      if (by_key(e[j], e[m])) m = j;
    }
    std::swap(e[i], e[m]);
    if (motion_free(pool_.position(e[i].node), x)) return i;
  }
  return -1;  // Algorithm 3, line 4
}

template <int Dim>
NodeIndex PlannerBase<Dim>::insert_vertex(const Vec<Dim>& x, NodeIndex parent, Scalar cost) {
  const NodeIndex n = pool_.allocate(x, cost, pool_.tree[parent]);
  pool_.link_child(parent, n);
  ++last_.inserted;
  if (pool_.tree[n] == kGoalTree) ++last_.inserted_goal_tree;
  if (pool_.full()) budget_reached_ = true;
  prune_quiet_ = 0;  // the tree changed: a fresh sweep decides whether anything is prunable
  if (pool_.live >= rebuilt_at_ && pool_.live < pool_.capacity) {
    rebuild_hash();  // inserts n too
  } else {
    hash_.insert(pool_, n);
  }
  return n;
}

template <int Dim>
std::int32_t PlannerBase<Dim>::count_descendants(NodeIndex root, std::int32_t limit) {
  std::int32_t seen = 0;
  bool more = false;
  pool_.for_each_descendant(root, [&](NodeIndex) {
    if (seen == limit) {
      more = true;  // a descendant beyond the limit: stop without visiting it
      return false;
    }
    ++seen;
    return true;
  });
  last_.propagation_steps += static_cast<std::uint32_t>(seen);
  return more ? limit + 1 : seen;
}

template <int Dim>
bool PlannerBase<Dim>::reparent(NodeIndex child, NodeIndex new_parent, Scalar new_cost) {
  NodeIndex* link = pool_.find_child_link(
      child, static_cast<std::uint32_t>(params_.max_unlink_steps), last_.child_list_steps);
  if (link == nullptr) return false;  // bounded mode: the old parent's list is too long to walk
  pool_.unlink_child(child, link);
  pool_.link_child(new_parent, child);
  pool_.costs[child] = new_cost;
  // Propagate to every descendant (parents come before children in pre-order).
  last_.propagation_steps +=
      static_cast<std::uint32_t>(pool_.for_each_descendant(child, [this](NodeIndex n) {
        const NodeIndex p = pool_.parents[n];
        pool_.costs[n] = pool_.costs[p] + distance(pool_.position(p), pool_.position(n));
        return true;
      }));
  return true;
}

template <int Dim>
void PlannerBase<Dim>::rewire_vertices(NodeIndex x_new, const NearList& list, NodeIndex skip,
                                       NodeIndex first) {
  const Vec<Dim> x = pool_.position(x_new);
  // Bounded mode: at most B descendant visits to size the candidates' subtrees and B to
  // propagate their cost changes, B = propagation_budget (0: unbounded, the paper).
  const bool bounded = params_.propagation_budget > 0;
  std::int32_t count_left = params_.propagation_budget;
  std::int32_t propagate_left = params_.propagation_budget;
  // And the candidates that would improve are motion-checked with what is left of the step's
  // max_motion_checks; the rest wait for a later sample near them (no cap: all, the paper).
  // `first` (RRT*'s goal vertex) goes before the list and is skipped in it, so it is tried
  // whatever the list holds and before the cap runs out; the parent is in the list and skipped,
  // so the pass still tries at most K entries.
  for (std::int32_t i = first != kNoNode ? -1 : 0; i < list.size && checks_left_ != 0; ++i) {
    const detail::NearEntry e =
        i < 0 ? detail::NearEntry{first, distance(x, pool_.position(first)), 0} : list.entries[i];
    if (e.node == skip || (i >= 0 && e.node == first)) continue;
    // Algorithm 4, line 2: c(x_init, x_new) + c(x_new, x') < c(x_init, x'), with c the tree's
    // cost-to-come read now (earlier rewires in this loop may have lowered it).
    const Scalar via = pool_.costs[x_new] + e.dist;
    if (!(via < pool_.costs[e.node])) continue;
    // Algorithm 4, line 3: sigma_new is the segment x_new -> x'.
    if (checks_left_ > 0) --checks_left_;
    if (!motion_free(x, pool_.position(e.node))) continue;
    if (bounded && pool_.first_child[e.node] != kNoNode) {
      // A rewire whose subtree would take the iteration past its budget waits for a later
      // sample near e.node (leaves cost nothing and always go ahead).
      const std::int32_t limit = std::min(count_left, propagate_left);
      const std::int32_t d = count_descendants(e.node, limit);
      count_left -= std::min(d, limit);
      if (d > limit) {
        ++last_.rewires_deferred;
        continue;
      }
      propagate_left -= d;
    }
    if (!reparent(e.node, x_new, via)) {
      ++last_.rewires_deferred;
      continue;
    }
    ++last_.rewired;
  }
}

template <int Dim>
Scalar PlannerBase<Dim>::path_cost(NodeIndex a, NodeIndex b) const {
  // One expression for offered and live costs alike, so that rounding cannot make the stored
  // best path look dearer than when it was accepted (found by fuzz/fuzz_planner).
  if (b == kNoNode) return pool_.costs[a];
  return (pool_.costs[a] + distance(pool_.position(a), pool_.position(b))) + pool_.costs[b];
}

template <int Dim>
Scalar PlannerBase<Dim>::tree_cost() const {
  if (!has_solution()) return kInfinity;
  return path_cost(solution_a_, solution_b_);
}

template <int Dim>
Scalar PlannerBase<Dim>::best_cost() const {
  if (!has_solution()) return kInfinity;
  return path_active() ? path_.cost() : tree_cost();
}

template <int Dim>
void PlannerBase<Dim>::offer_solution(NodeIndex a, NodeIndex b) {
  const Scalar cost = path_cost(a, b);
  // Algorithm 9 with its comparison the right way round. (Against the trees' own best: the
  // optimised path, when there is one, is another matter; see optimise_path.)
  if (!(cost < tree_cost())) return;
  solution_a_ = a;
  solution_b_ = b;
  ++last_.connections;
  if (first_solution_iteration_ < 0) {
    first_solution_iteration_ = iterations_ + 1;  // iterations are counted from 1
    first_solution_cost_ = cost;
  }
}

template <int Dim>
void PlannerBase<Dim>::connect_direct() {
  // init_base's grid build is not an iteration's work: from here last_ holds this check alone,
  // which is within every planner's work_bound (one motion check, at most one insertion).
  last_ = IterationCounters{};
  const Scalar d = distance(start_, goal_);
  if (!(d <= params_.max_edge_length)) return;  // the edge cap holds for this edge too
  // start == goal needs no motion: init_base has found the state free.
  if (d > 0 && !motion_free(start_, goal_)) return;
  if (two_trees_) {
    offer_solution(0, 1);  // the roots: start -- goal, cost 0 + d + 0
  } else {
    // RRT*: the goal vertex under the root (kMinNodes leaves room for it), as try_connect_goal
    // inserts it; when start == goal it coincides with the root, at cost 0.
    const NodeIndex g = insert_vertex(goal_, 0, d);
    offer_solution(g, kNoNode);
  }
  if (has_solution()) first_solution_iteration_ = 0;  // before any iteration
}

template <int Dim>
RootCheck PlannerBase<Dim>::check_root(NodeIndex x_new, Scalar reach, const NearList* tried) {
  const NodeIndex root = pool_.tree[x_new] == kStartTree ? 1 : 0;
  const Vec<Dim> x = pool_.position(x_new);
  const Vec<Dim> target = pool_.position(root);
  if (checks_left_ == 0 || !(distance(x, target) <= reach)) return RootCheck::skipped;
  if (!(root_joint_cost(x_new) < best_cost())) return RootCheck::skipped;  // it could not be kept
  if (tried != nullptr) {
    for (std::int32_t i = 0; i < tried->size; ++i) {
      // The pass tried it first (no entry has a smaller key), or found one as cheap.
      if (tried->entries[i].node == root) return RootCheck::skipped;
    }
  }
  if (checks_left_ > 0) --checks_left_;
  return motion_free(x, target) ? RootCheck::free : RootCheck::blocked;
}

template <int Dim>
Scalar PlannerBase<Dim>::root_joint_cost(NodeIndex x_new) const {
  return pool_.tree[x_new] == kStartTree ? path_cost(x_new, 1) : path_cost(0, x_new);
}

template <int Dim>
void PlannerBase<Dim>::offer_root(NodeIndex x_new) {
  if (pool_.tree[x_new] == kStartTree) {
    offer_solution(x_new, 1);
  } else {
    offer_solution(0, x_new);
  }
}

template <int Dim>
std::int32_t PlannerBase<Dim>::best_path_size() const {
  if (!has_solution()) return 0;
  return path_active() ? path_.size() : tree_path_size();
}

template <int Dim>
Status PlannerBase<Dim>::best_path(Vec<Dim>* out, std::int32_t capacity,
                                   std::int32_t* count) const {
  if (!path_active()) return tree_path(out, capacity, count);
  if (count != nullptr) *count = 0;
  if (!initialized_) return Status::not_initialized;
  if (!world_current()) return Status::world_changed;
  if (out == nullptr || capacity < path_.size()) return Status::buffer_too_small;
  for (std::int32_t i = 0; i < path_.size(); ++i) out[i] = path_.point(i);
  if (count != nullptr) *count = path_.size();
  return Status::ok;
}

template <int Dim>
std::int32_t PlannerBase<Dim>::tree_path_size() const {
  if (!has_solution()) return 0;
  std::int32_t count = 0;
  for (NodeIndex n = solution_a_; n != kNoNode; n = pool_.parents[n]) ++count;
  for (NodeIndex n = solution_b_; n != kNoNode; n = pool_.parents[n]) ++count;
  return count;
}

template <int Dim>
Status PlannerBase<Dim>::tree_path(Vec<Dim>* out, std::int32_t capacity,
                                   std::int32_t* count) const {
  if (count != nullptr) *count = 0;
  if (!initialized_) return Status::not_initialized;
  if (!world_current()) return Status::world_changed;
  if (solution_a_ == kNoNode) return Status::no_solution_yet;
  std::int32_t depth_a = 0;
  for (NodeIndex n = solution_a_; n != kNoNode; n = pool_.parents[n]) ++depth_a;
  const std::int32_t total = tree_path_size();
  if (out == nullptr || capacity < total) return Status::buffer_too_small;
  std::int32_t i = depth_a;
  for (NodeIndex n = solution_a_; n != kNoNode; n = pool_.parents[n]) out[--i] = pool_.position(n);
  i = depth_a;
  for (NodeIndex n = solution_b_; n != kNoNode; n = pool_.parents[n]) out[i++] = pool_.position(n);
  if (count != nullptr) *count = total;
  return Status::ok;
}

template <int Dim>
bool PlannerBase<Dim>::load_tree_path(detail::PathWork& work) {
  // Count both sides (at most capacity + 1 nodes walked: a longer path is not taken) and sum
  // the length in double on the way, to decide before anything is overwritten.
  const std::int32_t capacity = path_.capacity();
  std::int32_t depth[2] = {0, 0};
  double length = 0;
  auto segment = [&](NodeIndex n, NodeIndex q) {
    const Vec<Dim> d = pool_.position(n) - pool_.position(q);
    double s = 0;
    for (int k = 0; k < Dim; ++k) s += static_cast<double>(d[k]) * static_cast<double>(d[k]);
    return std::sqrt(s);
  };
  const NodeIndex ends[2] = {solution_a_, solution_b_};
  for (int side = 0; side < 2; ++side) {
    for (NodeIndex n = ends[side]; n != kNoNode; n = pool_.parents[n]) {
      ++work.walk;
      if (++depth[side] + depth[1 - side] > capacity) return false;
      if (pool_.parents[n] != kNoNode) length += segment(n, pool_.parents[n]);
    }
  }
  if (solution_b_ != kNoNode) length += segment(solution_a_, solution_b_);
  // (A relative 1e-9: the two sums differ in order and in the rounding of the differences.)
  if (path_active() && !(length < path_.length() * (1 - 1e-9))) return false;
  std::int32_t i = depth[0];
  for (NodeIndex n = solution_a_; n != kNoNode; n = pool_.parents[n]) {
    path_.set_point(--i, pool_.position(n));
  }
  i = depth[0];
  for (NodeIndex n = solution_b_; n != kNoNode; n = pool_.parents[n]) {
    path_.set_point(i++, pool_.position(n));
  }
  work.walk += static_cast<std::uint32_t>(depth[0] + depth[1]);
  path_.finish_load(depth[0] + depth[1], tree_cost(), work);
  return true;
}

template <int Dim>
void PlannerBase<Dim>::optimise_path() {
  if (!has_solution()) return;
  detail::PathWork work;
  // Take the trees' path when there is no optimised one, or when the trees found one cheaper by
  // more than float rounding of their costs (load_tree_path decides in double).
  if (!path_active() || tree_cost() < path_.cost() * (Scalar(1) - Scalar(1e-4))) {
    (void)load_tree_path(work);
  }
  if (path_active()) {
    (void)path_.improve(*world_, params_.path_opt_checks, params_.path_opt_vertices, work);
  }
  last_.motion_checks += work.checks;
  last_.narrowphase += work.narrowphase;
  last_.path_opt_checks += work.checks;
  last_.path_opt_vertices += work.vertices;
  last_.path_opt_walk += work.walk;
}

template <int Dim>
InvariantReport PlannerBase<Dim>::check_invariants(bool check_edges) const {
  auto fail = [](const char* what, NodeIndex n) {
    return InvariantReport{Status::invalid_argument, what, n};
  };
  if (!initialized_) return InvariantReport{Status::not_initialized, "not initialised", kNoNode};
  if (!world_current()) return InvariantReport{Status::world_changed, "world changed", kNoNode};
  const NodeIndex size = pool_.size;
  if (size > pool_.capacity || pool_.live > size || pool_.live < 0) {
    return fail("node count exceeds the budget", size);
  }
  const NodeIndex roots = two_trees_ ? 2 : 1;
  if (size < roots) return fail("missing root", 0);
  if (pool_.parents[0] != kNoNode || pool_.tree[0] != kStartTree || pool_.position(0) != start_ ||
      pool_.costs[0] != 0) {
    return fail("start root", 0);
  }
  if (two_trees_ && (pool_.parents[1] != kNoNode || pool_.tree[1] != kGoalTree ||
                     pool_.position(1) != goal_ || pool_.costs[1] != 0)) {
    return fail("goal root", 1);
  }
  // The free list holds exactly the slots that are not alive, each once (a repeat would be a
  // cycle, caught by the count), and never a root.
  std::int64_t free_slots = 0;
  for (NodeIndex n = pool_.free_head; n != kNoNode; n = pool_.hash_next[n]) {
    if (n < roots || n >= size || pool_.alive(n)) return fail("free list", n);
    if (++free_slots > size) return fail("free list cycle", n);
  }
  if (free_slots != size - pool_.live) return fail("free list length", kNoNode);
  std::int64_t children = 0, live = 0, per_tree[2] = {0, 0};
  auto linked = [&](NodeIndex n) { return n >= 0 && n < size && pool_.alive(n); };
  for (NodeIndex n = 0; n < size; ++n) {
    const NodeIndex p = pool_.parents[n];
    if (!pool_.alive(n)) {
      if (p != kNoNode || pool_.first_child[n] != kNoNode) return fail("free slot linked", n);
      continue;
    }
    ++live;
    if (pool_.tree[n] > (two_trees_ ? kGoalTree : kStartTree)) return fail("tree tag", n);
    ++per_tree[pool_.tree[n]];
    if (n >= roots) {
      if (!linked(p)) return fail("parent out of range", n);
      if (pool_.tree[p] != pool_.tree[n]) return fail("parent in the other tree", n);
      const Scalar expect = pool_.costs[p] + distance(pool_.position(p), pool_.position(n));
      if (std::abs(pool_.costs[n] - expect) > Scalar(1e-4) * (Scalar(1) + expect)) {
        return fail("cost is not parent's cost plus the edge", n);
      }
      if (check_edges && !world_->motion_free(pool_.position(p), pool_.position(n))) {
        return fail("edge in collision", n);
      }
    } else if (p != kNoNode) {
      return fail("root has a parent", n);
    }
    for (NodeIndex c = pool_.first_child[n]; c != kNoNode; c = pool_.next_sibling[c]) {
      if (!linked(c) || pool_.parents[c] != n) return fail("child list", n);
      if (++children > size) return fail("child list cycle", n);
    }
  }
  if (live != pool_.live) return fail("live count", kNoNode);
  if (per_tree[0] != pool_.tree_live[0] || per_tree[1] != pool_.tree_live[1]) {
    return fail("per-tree live count", kNoNode);
  }
  if (children != live - roots) return fail("child lists miss nodes", kNoNode);
  // Acyclic and connected: a traversal from the roots along the child lists reaches every node.
  std::int64_t reached = roots;
  for (NodeIndex root = 0; root < roots; ++root) {
    pool_.for_each_descendant(root, [&](NodeIndex) { return ++reached <= live; });
  }
  if (reached > live) return fail("cycle", kNoNode);
  if (reached != live) return fail("nodes unreachable from the roots", kNoNode);
  std::int64_t hashed = 0;
  for (std::int32_t c = 0; c < hash_.cell_count(); ++c) {
    for (NodeIndex n = hash_.head(c); n != kNoNode; n = pool_.hash_next[n]) {
      if (!linked(n) || hash_.cell_of(pool_.position(n)) != c) return fail("hash cell", n);
      if (++hashed > live) return fail("hash chain cycle", n);
    }
  }
  if (hashed != live) return fail("hash misses nodes", kNoNode);
  if (solution_a_ != kNoNode) {
    if (!linked(solution_a_) || pool_.tree[solution_a_] != kStartTree) {
      return fail("solution end a", solution_a_);
    }
    if (solution_b_ == kNoNode ? pool_.position(solution_a_) != goal_
                               : !linked(solution_b_) || pool_.tree[solution_b_] != kGoalTree) {
      return fail("solution end b", solution_b_);
    }
  }
  if (path_active()) {
    // The optimised path: start to goal, its cost its length, every segment free.
    const std::int32_t k = path_.size();
    if (k < 2 || k > path_.capacity() || path_.point(0) != start_ || path_.point(k - 1) != goal_) {
      return fail("optimised path ends", kNoNode);
    }
    const double length = detail::polyline_length<Dim>(path_.data(), k);
    // Its length, or (a tree path just taken over, which keeps the trees' float cost of it:
    // PathOptimizer::finish_load) below it by the rounding of a float sum along the path.
    if (!(path_.length() <= length * (1 + 1e-9) && path_.length() >= length * (1 - 1e-4))) {
      return fail("optimised path cost is not its length", kNoNode);
    }
    for (std::int32_t i = 0; check_edges && i + 1 < k; ++i) {
      if (!world_->motion_free(path_.point(i), path_.point(i + 1))) {
        return fail("optimised path in collision", i);
      }
    }
  }
  return InvariantReport{};
}

template <int Dim>
IterationCounters work_bound(PlannerKind kind, const Params& p, const World<Dim>& world) {
  constexpr std::uint32_t kUnbounded = ~std::uint32_t{0};
  auto u = [](std::int64_t v) { return static_cast<std::uint32_t>(v); };
  auto capped = [&](std::int32_t cap, std::int64_t v) { return cap > 0 ? u(v) : kUnbounded; };
  // (Saturating, for the products of caps that may exceed 32 bits: a uint32 counter cannot.)
  auto sat = [&](std::int64_t v) { return v >= std::int64_t{kUnbounded} ? kUnbounded : u(v); };
  const std::int64_t a = p.sample_attempts, m = world.obstacle_count();
  // Entries a rewire pass may motion-check: K, or max_motion_checks Q when that is smaller.
  const std::int64_t q = p.max_motion_checks;
  const std::int64_t k = q > 0 ? std::min<std::int64_t>(p.max_neighbours, q) : p.max_neighbours;
  // Queries per iteration: near (one pass may serve both trees) and nearest.
  std::int64_t near_queries = 1, nearest_queries = 1, near_lists = 1;
  std::int64_t motions = 2 * k + 1, inserted = 2;  // RRT*: parents, rewires, the goal
  if (kind == PlannerKind::b_rrt_star) {
    near_queries = 2, nearest_queries = 2, near_lists = 2, motions = 3 * k, inserted = 1;
  } else if (kind == PlannerKind::ib_rrt_star) {
    near_lists = 2, motions = 3 * k, inserted = 1;
    // extend_other_tree: one more nearest query, step and join check, and vertex.
    if (p.extend_other_tree) nearest_queries = 2, motions += 2, inserted = 2;
  } else if (kind == PlannerKind::birrt) {
    // One extension plus the greedy connect's steps along at most the bounds' diagonal.
    const Aabb<Dim>& b = world.bounds();
    const double diag = static_cast<double>((b.hi - b.lo).norm());
    double step = p.extend_step > 0 ? static_cast<double>(p.extend_step) : 0.2 * diag;
    if (step > static_cast<double>(p.max_edge_length))
      step = static_cast<double>(p.max_edge_length);
    const auto steps = static_cast<std::int64_t>(std::ceil(diag / step)) + 1;
    near_queries = 0, nearest_queries = 2, near_lists = 0, motions = 1 + steps,
    inserted = 1 + steps;
  }
  // max_motion_checks Q: the choose-parent and rewire passes of one step share Q checks (and
  // RRT* has one more for the goal).
  if (q > 0 && kind != PlannerKind::birrt) {
    motions = std::min(motions, q + (kind == PlannerKind::rrt_star ? 1 : 0));
  }
  // Path optimisation: its own checks, after the planner's (not shared with Q).
  if (p.path_opt) motions += p.path_opt_checks;
  IterationCounters c;
  c.samples = u(a);
  c.state_checks = u(a);
  c.motion_checks = u(motions);
  c.narrowphase = u((a + motions) * m);
  c.hash_cells = p.max_near_cells > 0 && p.max_nearest_cells > 0
                     ? u(near_queries * p.max_near_cells + nearest_queries * p.max_nearest_cells)
                     : kUnbounded;
  c.hash_nodes = capped(p.max_query_visits, (near_queries + nearest_queries) * p.max_query_visits);
  c.near_entries = u(near_lists * p.max_neighbours);
  c.inserted = u(inserted);
  c.rewired = kind == PlannerKind::birrt ? 0 : u(k);
  c.propagation_steps = kind == PlannerKind::birrt
                            ? 0
                            : capped(p.propagation_budget, 2 * std::int64_t{p.propagation_budget});
  c.child_list_steps =
      kind == PlannerKind::birrt ? 0 : capped(p.max_unlink_steps, k * p.max_unlink_steps);
  c.connections = 1;
  c.hash_rebuild_nodes = p.bounded() ? 0 : kUnbounded;
  c.rewires_deferred = kind == PlannerKind::birrt ? 0 : u(k);
  // Each path-biased draw walks both sides of the path (at most kPathBiasWalk vertices each)
  // to count it, then at most that many again to the chosen vertex.
  c.path_bias_steps = p.path_bias > 0 ? u(a * 3 * kPathBiasWalk) : 0;
  c.inserted_goal_tree = kind == PlannerKind::rrt_star ? 0 : u(inserted);
  // Path optimisation: V = path_opt_vertices visits of at most P + 2 points walked or shifted
  // each, P = max_path_points; taking a tree path over walks at most 3P + 1 (count, copy, sum)
  // and a changed path is summed once more (P): within (2V + 4) P + 1.
  if (p.path_opt) {
    c.path_opt_checks = u(p.path_opt_checks);
    c.path_opt_vertices = u(p.path_opt_vertices);
    c.path_opt_walk =
        sat((2 * std::int64_t{p.path_opt_vertices} + 4) * std::int64_t{p.max_path_points} + 1);
  }
  // Pruning: prune_budget steps, each at most one removal. Recycling: up to `slots` leaves
  // (RRT* frees two while the goal is not yet a vertex), each after recycle_candidates probes
  // and at most kRecycleSweep swept ids. Each removal walks one grid chain (capped by
  // max_query_visits) and one child list (capped by max_unlink_steps).
  const bool recycle = p.budget_policy == BudgetPolicy::recycle;
  const std::int64_t slots =
      kind == PlannerKind::rrt_star || (kind == PlannerKind::ib_rrt_star && p.extend_other_tree)
          ? 2
          : 1;
  const std::int64_t prune_steps = p.prune ? p.prune_budget : 0;
  const std::int64_t removals = prune_steps + (recycle ? slots : 0);
  c.removal_steps = sat(
      prune_steps + (recycle ? slots * (std::int64_t{p.recycle_candidates} + kRecycleSweep) : 0));
  c.removed = sat(removals);
  c.unlink_steps = removals == 0 ? 0
                   : p.max_query_visits > 0 && p.max_unlink_steps > 0
                       ? sat(removals * (std::int64_t{p.max_query_visits} + p.max_unlink_steps))
                       : kUnbounded;
  return c;
}

template IterationCounters work_bound<2>(PlannerKind, const Params&, const World<2>&);
template IterationCounters work_bound<3>(PlannerKind, const Params&, const World<3>&);

template class PlannerBase<2>;
template class PlannerBase<3>;

}  // namespace ibrrt::inline IBRRT_ABI
