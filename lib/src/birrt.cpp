// BiRRT / RRT-Connect (Kuffner & LaValle 2000), on the same fixed-memory core as the optimal
// planners, so that the paper's running-time ratios (Figure 10) compare like with like.
//
//   per iteration: x_rand <- Sample; x_near <- Nearest(T_a); x_new <- Extend(x_near, x_rand);
//   if the edge is free, insert x_new into T_a; then Connect: from Nearest(T_b, x_new), extend
//   T_b towards x_new step by step while each edge is free; reaching x_new joins the trees.
//   Swap T_a and T_b.
//
// Choices: the step length is Params::extend_step, by default a fifth of the bounds' diagonal
// (OMPL's RRTConnect default range), capped by max_edge_length: RRT-Connect has no near radius,
// and a step that shrank with r(n) would make its greedy connect crawl. No rewiring: costs-to-come
// are path lengths along the trees and stay fixed. The greedy connect inserts one vertex per step,
// so one iteration inserts at most 1 + ceil(diameter(bounds) / step) vertices (and never more than
// the budget). Every connection that is cheaper than the best one replaces it (RRT-Connect itself
// stops at the first).
// Not in RRT-Connect, in every parameter set (see ib_rrt_star.cpp for the failures they fix):
// init() tries the straight motion start -> goal (connect_direct; cost 0 when start == goal);
// and x_new within one step of T_b's root tries the segment to it (check_root) before the greedy
// connect, which otherwise joins through T_b's nearest vertex, which may be blocked where the
// root is not, and is never cheaper. The greedy connect then starts only from a vertex nearer
// than the root, which is within one step: it only tries the join, so the iteration stays within
// its bound (1 + ceil(diag / step) + 1 checks; one that tries the root uses at most 3).
// Pruning and recycling run here as for the optimal planners, but BiRRT never improves a path
// by rewiring: pruning only removes nodes through which no cheaper connection is possible (few,
// and often none), and recycling only lets a full budget keep looking for a first or cheaper
// connection. They are supported for uniformity, not for gain.
#include "ibrrt/birrt.hpp"

namespace ibrrt::inline IBRRT_ABI {

template <int Dim>
Status BiRrt<Dim>::init(const Params& params, const World<Dim>& world, const Vec<Dim>& start,
                        const Vec<Dim>& goal, void* storage, std::size_t storage_bytes) {
  const Status s = this->init_base(params, world, start, goal, storage, storage_bytes, true);
  if (s == Status::ok) {
    active_ = kStartTree;  // a failed init() changes nothing
    this->connect_direct();
  }
  return s;
}

template <int Dim>
Status BiRrt<Dim>::step() {
  bool run = false;
  if (const Status s = this->begin_iteration(&run); s != Status::ok) return s;
  auto& lists = this->lists_;
  auto& pool = this->pool_;
  const std::uint8_t ta = active_;
  const std::uint8_t tb = ta == kStartTree ? kGoalTree : kStartTree;
  Vec<Dim> x_rand;
  if (run && this->sample_free(x_rand)) {
    const Aabb<Dim>& b = this->world_->bounds();
    Scalar step = this->params_.extend_step > 0 ? this->params_.extend_step
                                                : Scalar(0.2) * (b.hi - b.lo).norm();
    if (step > this->params_.max_edge_length) step = this->params_.max_edge_length;
    this->nearest_vertex(x_rand, 1u << ta, lists);
    const NodeIndex x_near = lists[ta].size > 0 ? lists[ta].entries[0].node : kNoNode;
    const Vec<Dim> from = x_near != kNoNode ? Vec<Dim>(pool.position(x_near)) : x_rand;
    const Vec<Dim> x_new = this->extend(from, x_rand, step);
    if (x_near != kNoNode && this->motion_free(from, x_new)) {
      const NodeIndex n_new =
          this->insert_vertex(x_new, x_near, pool.costs[x_near] + this->distance(from, x_new));
      // T_b's root within one step of x_new is tried first. Then the greedy connect, only from
      // a vertex nearer than that root (the root itself was tried; a bounded nearest search
      // may return a farther one): within one step, so it only tries the join, and the
      // iteration stays within 1 + ceil(diag / step) + 1 checks.
      const RootCheck root = this->check_root(n_new, step, nullptr);
      if (root == RootCheck::free) this->offer_root(n_new);
      // Connect: grow T_b greedily towards x_new.
      this->nearest_vertex(x_new, 1u << tb, lists);
      NodeIndex q = lists[tb].size > 0 ? lists[tb].entries[0].node : kNoNode;
      const NodeIndex root_b = tb;  // node 0 is the start root, node 1 the goal root
      if (root != RootCheck::skipped && q != kNoNode &&
          (q == root_b ||
           !(lists[tb].entries[0].dist < this->distance(pool.position(root_b), x_new)))) {
        q = kNoNode;
      }
      while (q != kNoNode) {
        const Vec<Dim> qp = pool.position(q);
        if (qp == x_new) break;
        const Scalar d = this->distance(qp, x_new);
        if (d <= step) {  // within one step: join the trees through the segment q -- x_new
          if (this->motion_free(qp, x_new)) {
            if (ta == kStartTree) {
              this->offer_solution(n_new, q);
            } else {
              this->offer_solution(q, n_new);
            }
          }
          break;
        }
        if (pool.full()) break;
        const Vec<Dim> p = this->extend(qp, x_new, step);
        if (!this->motion_free(qp, p)) break;
        q = this->insert_vertex(p, q, pool.costs[q] + this->distance(qp, p));
      }
    }
  }
  active_ = tb;
  this->end_iteration();
  return Status::ok;
}

template class BiRrt<2>;
template class BiRrt<3>;

}  // namespace ibrrt::inline IBRRT_ABI
