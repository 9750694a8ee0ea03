// RRT* as the paper gives it (Qureshi & Ayaz, Algorithms 1-4), one tree rooted at the start.
//
//   per iteration: x_rand <- Sample; X_near <- NearVertices(x_rand, r); if empty, the nearest
//   vertex; L_s <- GetSortedList (ascending c(x_init, x') + c(x', x_rand)); x_min <- the first
//   entry of L_s whose segment to x_rand is free; insert x_rand under x_min; RewireVertices.
//
// Where this differs from the pseudocode, and why:
// - c(x_init, x') is the cost-to-come in the tree, not the straight-line distance from the root
//   (the paper's notation allows both; only the former makes rewiring meaningful).
// - Algorithm 4's sigma_new is the segment x_rand -> x'; the rewire test reads x''s live cost,
//   and a rewire propagates the cost change to all of x''s descendants.
// - The goal is a point. After each insertion, while the goal is not yet in the tree, x_rand is
//   connected to it when it lies within the near radius and the segment is free; from then on the
//   goal is an ordinary vertex that rewiring improves, so the best cost is its live cost-to-come.
//   A new vertex within the near radius of the goal vertex tries it first in RewireVertices,
//   whether or not it is among the K nearest (and before max_motion_checks runs out): a vertex
//   that sees the goal gives it its straight last segment at once. (Before, a goal crowded out of
//   the K nearest - path bias crowds the best path's end - kept a detour until some sample
//   happened to land where the goal was among them.)
// - init() tries the straight motion start -> goal (one exact motion check, at any distance
//   within max_edge_length; none when start == goal): free, the goal vertex goes under the root
//   and the path [start, goal] is the optimum, found at iteration 0, cost 0 when start == goal.
//   Every planner does this (planner.hpp, connect_direct): a controller that re-plans every tick
//   gets the straight line as soon as it sees the goal. (Before, init tried the root only within
//   the near radius, which at init is most of the bounds.)
// - The near radius is r = min(gamma (log n / n)^(1/d), max_edge_length) with n = vertices + 1
//   (as OMPL counts): n = vertices would give the one-vertex tree a radius of 0.
// - At most K neighbours (the K nearest in the ball) are considered, so an iteration's work is
//   bounded; with the default K the cap rarely binds (docs/design.md).
// - Sample draws at most sample_attempts points and the iteration ends if all collide.
// - With a finite max_edge_length, the nearest-vertex fallback steers x_rand to within that
//   length of the nearest vertex (the paper has no edge cap and never steers).
// - Not in the paper, off by default: pruning (Params::prune) and recycling a full budget
//   (BudgetPolicy::recycle), done in begin_iteration; a vertex that would fail the pruning bound
//   at once is not inserted. See docs/design.md, "Pruning, recycling and path bias".
// - Bounded mode, Params::max_motion_checks = Q: a step's ChooseBestParent and RewireVertices
//   share Q motion checks (the goal connection aside). A parent pass that runs out goes on from
//   where it stopped in the next step (which draws no sample), so the vertices inserted are
//   those of the uncapped pass, only later; rewire candidates left unchecked wait for a later
//   sample near them.
#include "ibrrt/rrt_star.hpp"

namespace ibrrt::inline IBRRT_ABI {

template <int Dim>
Status RrtStar<Dim>::init(const Params& params, const World<Dim>& world, const Vec<Dim>& start,
                          const Vec<Dim>& goal, void* storage, std::size_t storage_bytes) {
  const Status s = this->init_base(params, world, start, goal, storage, storage_bytes, false);
  if (s != Status::ok) return s;
  this->connect_direct();
  return Status::ok;
}

template <int Dim>
void RrtStar<Dim>::try_connect_goal(NodeIndex x_new, Scalar r) {
  if (this->has_solution() || this->pool_.full()) return;
  const Vec<Dim> x = this->pool_.position(x_new);
  const Scalar d = this->distance(x, this->goal_);
  if (!(d <= r) || !this->motion_free(x, this->goal_)) return;
  const NodeIndex g = this->insert_vertex(this->goal_, x_new, this->pool_.costs[x_new] + d);
  this->offer_solution(g, kNoNode);
}

template <int Dim>
Status RrtStar<Dim>::step() {
  // Until the goal is a vertex an iteration may insert two nodes (x_new and the goal), so
  // recycling frees two.
  bool run = false;
  if (const Status s = this->begin_iteration(&run, this->has_solution() ? 1 : 2); s != Status::ok) {
    return s;
  }
  auto& lists = this->lists_;
  auto& resume = this->resume_;
  Vec<Dim> x;
  std::int32_t i = -1;
  Scalar r = 0;  // the sample's near radius: no node joins or leaves while a pass is pending
  if (resume.stage != 0) {  // bounded mode: the parent pass of an earlier sample goes on
    resume.stage = 0;
    x = resume.x;
    r = this->near_radius();
    i = this->choose_best_parent(x, lists[kStartTree], resume.next);
  } else if (run && this->sample_free(x)) {  // line 3
    r = this->near_radius();
    this->near_vertices(x, r, 1u << kStartTree, lists);  // line 4
    if (lists[kStartTree].size == 0) {                   // lines 5-6
      this->nearest_vertex(x, 1u << kStartTree, lists);
      this->steer_to_fallback(x, lists, 1u << kStartTree);
    }
    this->drop_long_edges(lists[kStartTree]);
    this->sort_list(lists[kStartTree]);                  // line 7
    i = this->choose_best_parent(x, lists[kStartTree]);  // line 8
  }
  if (i == this->kPassPending) {
    resume.stage = 1;
    resume.x = x;
  } else if (i >= 0 && !this->doomed(x, lists[kStartTree].entries[i].key, kStartTree)) {
    // lines 9-11 (pruning: a vertex that would fail the bound at once is not inserted)
    const detail::NearEntry parent = lists[kStartTree].entries[i];
    const NodeIndex x_new = this->insert_vertex(x, parent.node, parent.key);
    // The goal vertex within reach is a rewire candidate whatever the K-nearest list holds.
    const NodeIndex g = this->solution_a_;  // the goal vertex, once there is one
    const bool reach = g != kNoNode && this->distance(x, this->goal_) <= r;
    this->rewire_vertices(x_new, lists[kStartTree], parent.node, reach ? g : kNoNode);
    try_connect_goal(x_new, r);
  }
  this->end_iteration();
  return Status::ok;
}

template class RrtStar<2>;
template class RrtStar<3>;

}  // namespace ibrrt::inline IBRRT_ABI
