// B-RRT* (Jordan & Perez 2013, as Qureshi & Ayaz give it in Algorithms 5-6): two trees that take
// turns. The active tree T_a extends towards the sample like RRT* (nearest vertex, Extend, near
// set, sorted list, best parent, rewire); then Connect tries to join the new vertex to T_b through
// T_b's near set; then the trees swap roles.
//
//   Connect(x_new, x_conn, T_b) (Algorithm 6): x' <- Extend(x_conn, x_new); X_near <- NearVertices
//   (x', T_b); L_s <- GetSortedList(x_new, X_near) (keys c_b(x') + d(x', x_new)); the first free
//   entry x_min joins the trees: start..x_new, x_min..goal (or the mirror when T_a is the goal
//   tree).
//
// Where this differs from the pseudocode, and why:
// - The connect step runs only after an actual insertion (Algorithm 5 runs lines 13-16 even when
//   x_min is empty, when x_new is not a vertex and no path through it exists).
// - Extend needs a step length the paper does not give: Params::extend_step, by default the
//   current near radius r(n) (capped by max_edge_length), which keeps x_nearest inside x_new's
//   ball so that the near set is never empty.
// - c(x_init, x) is the cost-to-come in the tree; Algorithm 4's sigma_new is x_new -> x'; rewiring
//   propagates cost changes to descendants; a new connection replaces the best one when cheaper,
//   and the best cost is the live cost of the stored connection.
// - The near radius counts all vertices of both trees + 1 (see ib_rrt_star.cpp), K per tree.
// - The trees swap every iteration, including one whose samples all collided.
// - Not in the paper, in every parameter set (see ib_rrt_star.cpp for the failures they fix):
//   init() tries the straight motion start -> goal (connect_direct; cost 0 when start == goal);
//   and after the connection pass, x_new within the near radius of T_b's root tries the segment
//   to it (check_root) when the pass's list did not hold the root: that list is T_b's K nearest
//   around x', not x_new. One check within the bound: parent K + rewire K - 1 (the parent is
//   skipped) + connection K + 1 = 3K.
// - Not in the paper, off by default: pruning, recycling and path bias (docs/design.md,
//   "Pruning, recycling and path bias"), as for RRT*.
// - Bounded mode (Params::max_motion_checks = Q): a step's parent pass, rewire pass and
//   connection pass share Q motion checks. A parent or connection pass that runs out goes on in
//   the next step (the trees swap once both are done); rewire candidates left unchecked wait
//   for a later sample. See rrt_star.cpp.
#include "ibrrt/b_rrt_star.hpp"

namespace ibrrt::inline IBRRT_ABI {

template <int Dim>
Status BRrtStar<Dim>::init(const Params& params, const World<Dim>& world, const Vec<Dim>& start,
                           const Vec<Dim>& goal, void* storage, std::size_t storage_bytes) {
  const Status s = this->init_base(params, world, start, goal, storage, storage_bytes, true);
  if (s == Status::ok) {
    active_ = kStartTree;  // a failed init() changes nothing
    this->connect_direct();
  }
  return s;
}

template <int Dim>
Status BRrtStar<Dim>::step() {
  bool run = false;
  if (const Status s = this->begin_iteration(&run); s != Status::ok) return s;
  auto& lists = this->lists_;
  auto& pool = this->pool_;
  auto& resume = this->resume_;
  const std::uint8_t ta = active_;
  const std::uint8_t tb = ta == kStartTree ? kGoalTree : kStartTree;
  auto& lb = lists[tb];
  // Bounded mode: stage 1 is a pending parent pass (x_new in T_a), stage 2 a pending
  // connection pass (n_new inserted, lb its candidates in T_b). active_ swaps only once the
  // iteration's passes are done.
  const std::uint8_t stage = resume.stage;
  resume.stage = 0;
  Vec<Dim> x_new = resume.x;
  NodeIndex n_new = resume.node;
  std::int32_t j = -1;
  bool connect = false;
  if (stage == 2) {
    j = this->choose_best_parent(x_new, lb, resume.next);
    connect = true;
  } else {
    std::int32_t i = -1;
    const Scalar r = this->near_radius();
    const Scalar step = this->extend_length(r);
    if (stage == 1) {
      i = this->choose_best_parent(x_new, lists[ta], resume.next);
    } else {
      Vec<Dim> x_rand;
      bool go = run && this->sample_free(x_rand);  // line 4
      if (go) {
        this->nearest_vertex(x_rand, 1u << ta, lists);  // line 5
        go = lists[ta].size > 0;  // a bounded nearest search may find none: then only swap
      }
      if (go) {
        x_new = this->extend(pool.position(lists[ta].entries[0].node), x_rand, step);  // 6
        this->near_vertices(x_new, r, 1u << ta, lists);                                // 7
        this->drop_long_edges(lists[ta]);
        this->sort_list(lists[ta]);                      // line 8
        i = this->choose_best_parent(x_new, lists[ta]);  // line 9
      }
    }
    if (i == this->kPassPending) {
      resume.stage = 1;
      resume.x = x_new;
      this->end_iteration();
      return Status::ok;
    }
    // (Pruning: a vertex that would fail the bound at once is not inserted; no connection
    // through it could be cheaper than the best path.)
    if (i >= 0 && !this->doomed(x_new, lists[ta].entries[i].key, ta)) {  // lines 10-12
      const detail::NearEntry parent = lists[ta].entries[i];
      n_new = this->insert_vertex(x_new, parent.node, parent.key);
      this->rewire_vertices(n_new, lists[ta], parent.node);
      // Lines 13-16 and Algorithm 6.
      this->nearest_vertex(x_new, 1u << tb, lists);
      if (lb.size > 0) {
        const Vec<Dim> x_ext = this->extend(pool.position(lb.entries[0].node), x_new, step);
        this->near_vertices(x_ext, r, 1u << tb, lists);
      }
      for (std::int32_t k = 0; k < lb.size; ++k) {  // the sorted list is relative to x_new
        lb.entries[k].dist = this->distance(pool.position(lb.entries[k].node), x_new);
      }
      this->drop_long_edges(lb);
      this->sort_list(lb);
      j = this->choose_best_parent(x_new, lb);
      connect = true;
    }
  }
  if (connect && j == this->kPassPending) {
    resume.stage = 2;
    resume.x = x_new;
    resume.node = n_new;
    this->end_iteration();
    return Status::ok;
  }
  if (connect && j >= 0) {
    const NodeIndex joint = lb.entries[j].node;
    if (ta == kStartTree) {
      this->offer_solution(n_new, joint);
    } else {
      this->offer_solution(joint, n_new);
    }
  }
  // T_b's root within reach of x_new, if the connection pass did not try it (its list is
  // around x' and holds K nodes at most).
  if (connect && this->check_root(n_new, this->near_radius(), &lb) == RootCheck::free) {
    this->offer_root(n_new);
  }
  active_ = tb;  // line 17
  this->end_iteration();
  return Status::ok;
}

template class BRrtStar<2>;
template class BRrtStar<3>;

}  // namespace ibrrt::inline IBRRT_ABI
