// ibrrt — the building blocks all planners share (see planner.hpp for the contracts).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "ibrrt/planner.hpp"

#include "ibrrt/detail/portable_math.hpp"

namespace ibrrt {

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
      p.max_unlink_steps < 0) {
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
  initialized_ = false;
  if (const Status s = validate(params); s != Status::ok) return s;
  if (!world.finalized()) return Status::world_not_finalized;
  if (!start.allFinite() || !world.state_free(start)) return Status::invalid_start;
  if (!goal.allFinite() || !world.state_free(goal)) return Status::invalid_goal;
  const auto layout = detail::Layout<Dim>::make(params);
  if (storage == nullptr || storage_bytes < layout.total) return Status::storage_too_small;
  if (reinterpret_cast<std::uintptr_t>(storage) % kStorageAlignment != 0) {
    return Status::storage_misaligned;
  }

  auto* base = static_cast<std::byte*>(storage);
  params_ = params;
  world_ = &world;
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
  auto* near = reinterpret_cast<detail::NearEntry*>(base + layout.near_lists);
  const auto k = static_cast<std::size_t>(params.max_neighbours);
  lists_[0] = NearList{near, 0};
  lists_[1] = NearList{near + k, 0};
  scratch_ = near + 2 * k;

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

  iterations_ = 0;
  solution_a_ = solution_b_ = kNoNode;
  first_solution_iteration_ = -1;
  first_solution_cost_ = kInfinity;
  last_ = IterationCounters{};

  pool_.allocate(start, 0, kStartTree);
  if (two_trees) pool_.allocate(goal, 0, kGoalTree);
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
  const std::int32_t lasts_until =
      params_.bounded() ? pool_.capacity
                        : std::min(pool_.capacity, std::max(kFirstRebuild, 2 * pool_.size));
  const Scalar r = radius_for<Dim>(effective_gamma(), lasts_until, params_.max_edge_length);
  hash_.init(world_->bounds(), r / 2, heads_, detail::cell_capacity(pool_.capacity));
  // A ball of radius s (m - 2) / 2 spans at most m cells per axis, so m^Dim <= max_near_cells.
  radius_cap_ = kInfinity;
  if (params_.max_near_cells > 0) {
    const auto m = static_cast<std::int32_t>(
        std::floor(std::pow(static_cast<double>(params_.max_near_cells), 1.0 / Dim) + 1e-9));
    radius_cap_ = hash_.cell_size() * static_cast<Scalar>(m - 2) * Scalar(0.4999);
  }
  for (NodeIndex n = 0; n < pool_.size; ++n) hash_.insert(pool_, n);
  last_.hash_rebuild_nodes += static_cast<std::uint32_t>(pool_.size);
  rebuilt_at_ = params_.bounded() ? pool_.capacity + 1 : lasts_until;
}

template <int Dim>
Status PlannerBase<Dim>::begin_iteration() {
  if (!initialized_) return Status::not_initialized;
  last_ = IterationCounters{};
  if (pool_.full()) return Status::node_budget_reached;
  return Status::ok;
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
  const Scalar r = radius_for<Dim>(effective_gamma(), pool_.size, params_.max_edge_length);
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
  for (std::int32_t attempt = 0; attempt < params_.sample_attempts; ++attempt) {
    ++last_.samples;
    if (informed) {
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
Vec<Dim> PlannerBase<Dim>::sample_informed(Scalar c) {
  Vec<Dim> ball = Vec<Dim>::Zero();
  for (int attempt = 0; attempt < kBallAttempts; ++attempt) {
    Vec<Dim> p;
    for (int i = 0; i < Dim; ++i) p[i] = rng_.uniform(Scalar(-1), Scalar(1));
    if (p.squaredNorm() <= Scalar(1)) {
      ball = p;
      break;
    }
  }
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
  last_.hash_cells += hash_.nearest(pool_, x, tree_mask, best, best_d2, last_.hash_nodes,
                                    static_cast<std::uint32_t>(params_.max_nearest_cells),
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
std::int32_t PlannerBase<Dim>::choose_best_parent(const Vec<Dim>& x, NearList& list) {
  // Algorithm 3, lines 1-3, over the list in ascending key order, sorted only as far as needed:
  // each round moves the smallest remaining entry to position i (a selection-sort step).
  detail::NearEntry* e = list.entries;
  for (std::int32_t i = 0; i < list.size; ++i) {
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
  if (pool_.size >= rebuilt_at_ && pool_.size < pool_.capacity) {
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
void PlannerBase<Dim>::rewire_vertices(NodeIndex x_new, const NearList& list, NodeIndex skip) {
  const Vec<Dim> x = pool_.position(x_new);
  // Bounded mode: at most B descendant visits to size the candidates' subtrees and B to
  // propagate their cost changes, B = propagation_budget (0: unbounded, the paper).
  const bool bounded = params_.propagation_budget > 0;
  std::int32_t count_left = params_.propagation_budget;
  std::int32_t propagate_left = params_.propagation_budget;
  for (std::int32_t i = 0; i < list.size; ++i) {
    const detail::NearEntry& e = list.entries[i];
    if (e.node == skip) continue;
    // Algorithm 4, line 2: c(x_init, x_new) + c(x_new, x') < c(x_init, x'), with c the tree's
    // cost-to-come read now (earlier rewires in this loop may have lowered it).
    const Scalar via = pool_.costs[x_new] + e.dist;
    if (!(via < pool_.costs[e.node])) continue;
    // Algorithm 4, line 3: sigma_new is the segment x_new -> x'.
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
Scalar PlannerBase<Dim>::best_cost() const {
  if (solution_a_ == kNoNode) return kInfinity;
  return path_cost(solution_a_, solution_b_);
}

template <int Dim>
void PlannerBase<Dim>::offer_solution(NodeIndex a, NodeIndex b) {
  const Scalar cost = path_cost(a, b);
  if (!(cost < best_cost())) return;  // Algorithm 9 with its comparison the right way round
  solution_a_ = a;
  solution_b_ = b;
  ++last_.connections;
  if (first_solution_iteration_ < 0) {
    first_solution_iteration_ = iterations_ + 1;  // iterations are counted from 1
    first_solution_cost_ = cost;
  }
}

template <int Dim>
std::int32_t PlannerBase<Dim>::best_path_size() const {
  if (solution_a_ == kNoNode) return 0;
  std::int32_t count = 0;
  for (NodeIndex n = solution_a_; n != kNoNode; n = pool_.parents[n]) ++count;
  for (NodeIndex n = solution_b_; n != kNoNode; n = pool_.parents[n]) ++count;
  return count;
}

template <int Dim>
Status PlannerBase<Dim>::best_path(Vec<Dim>* out, std::int32_t capacity,
                                   std::int32_t* count) const {
  if (count != nullptr) *count = 0;
  if (!initialized_) return Status::not_initialized;
  if (solution_a_ == kNoNode) return Status::no_solution_yet;
  std::int32_t depth_a = 0;
  for (NodeIndex n = solution_a_; n != kNoNode; n = pool_.parents[n]) ++depth_a;
  const std::int32_t total = best_path_size();
  if (out == nullptr || capacity < total) return Status::buffer_too_small;
  std::int32_t i = depth_a;
  for (NodeIndex n = solution_a_; n != kNoNode; n = pool_.parents[n]) out[--i] = pool_.position(n);
  i = depth_a;
  for (NodeIndex n = solution_b_; n != kNoNode; n = pool_.parents[n]) out[i++] = pool_.position(n);
  if (count != nullptr) *count = total;
  return Status::ok;
}

template <int Dim>
InvariantReport PlannerBase<Dim>::check_invariants(bool check_edges) const {
  auto fail = [](const char* what, NodeIndex n) {
    return InvariantReport{Status::invalid_argument, what, n};
  };
  if (!initialized_) return InvariantReport{Status::not_initialized, "not initialised", kNoNode};
  const NodeIndex size = pool_.size;
  if (size > pool_.capacity) return fail("node count exceeds the budget", size);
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
  std::int64_t children = 0;
  for (NodeIndex n = 0; n < size; ++n) {
    const NodeIndex p = pool_.parents[n];
    if (n >= roots) {
      if (p < 0 || p >= size) return fail("parent out of range", n);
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
      if (c < 0 || c >= size || pool_.parents[c] != n) return fail("child list", n);
      if (++children > size) return fail("child list cycle", n);
    }
  }
  if (children != size - roots) return fail("child lists miss nodes", kNoNode);
  // Acyclic and connected: a traversal from the roots along the child lists reaches every node.
  std::int64_t reached = roots;
  for (NodeIndex root = 0; root < roots; ++root) {
    pool_.for_each_descendant(root, [&](NodeIndex) { return ++reached <= size; });
  }
  if (reached > size) return fail("cycle", kNoNode);
  if (reached != size) return fail("nodes unreachable from the roots", kNoNode);
  std::int64_t hashed = 0;
  for (std::int32_t c = 0; c < hash_.cell_count(); ++c) {
    for (NodeIndex n = hash_.head(c); n != kNoNode; n = pool_.hash_next[n]) {
      if (n < 0 || n >= size || hash_.cell_of(pool_.position(n)) != c) {
        return fail("hash cell", n);
      }
      if (++hashed > size) return fail("hash chain cycle", n);
    }
  }
  if (hashed != size) return fail("hash misses nodes", kNoNode);
  if (solution_a_ != kNoNode) {
    if (pool_.tree[solution_a_] != kStartTree) return fail("solution end a", solution_a_);
    if (solution_b_ == kNoNode ? pool_.position(solution_a_) != goal_
                               : pool_.tree[solution_b_] != kGoalTree) {
      return fail("solution end b", solution_b_);
    }
  }
  return InvariantReport{};
}

template <int Dim>
IterationCounters work_bound(PlannerKind kind, const Params& p, const World<Dim>& world) {
  constexpr std::uint32_t kUnbounded = ~std::uint32_t{0};
  auto u = [](std::int64_t v) { return static_cast<std::uint32_t>(v); };
  auto capped = [&](std::int32_t cap, std::int64_t v) { return cap > 0 ? u(v) : kUnbounded; };
  const std::int64_t a = p.sample_attempts, k = p.max_neighbours, m = world.obstacle_count();
  // Queries per iteration: near (one pass may serve both trees) and nearest.
  std::int64_t near_queries = 1, nearest_queries = 1, near_lists = 1;
  std::int64_t motions = 2 * k + 1, inserted = 2;  // RRT*: parents, rewires, the goal
  if (kind == PlannerKind::b_rrt_star) {
    near_queries = 2, nearest_queries = 2, near_lists = 2, motions = 3 * k, inserted = 1;
  } else if (kind == PlannerKind::ib_rrt_star) {
    near_lists = 2, motions = 3 * k, inserted = 1;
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
  IterationCounters c;
  c.samples = u(a);
  c.state_checks = u(a);
  c.motion_checks = u(motions);
  c.narrowphase = u((a + motions) * m);
  c.hash_cells = p.max_near_cells > 0 && p.max_nearest_cells > 0
                     ? u(near_queries * p.max_near_cells + nearest_queries * p.max_nearest_cells)
                     : kUnbounded;
  c.hash_nodes = capped(p.max_query_visits, (near_queries + nearest_queries) * p.max_query_visits);
  c.near_entries = u(near_lists * k);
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
  return c;
}

template IterationCounters work_bound<2>(PlannerKind, const Params&, const World<2>&);
template IterationCounters work_bound<3>(PlannerKind, const Params&, const World<3>&);

template class PlannerBase<2>;
template class PlannerBase<3>;

}  // namespace ibrrt
