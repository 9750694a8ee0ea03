// IB-RRT* (Qureshi & Ayaz, Algorithms 7-9): two trees, T_a from the start and T_b from the goal,
// grown by one shared sample stream. Each sample is inserted into the tree that reaches it more
// cheaply, and the two trees are joined through the sample when its ball holds vertices of both.
//
//   per iteration: x_rand <- Sample; {X_near^a, X_near^b} <- NearVertices(x_rand, r) in one grid
//   pass; if both are empty, the nearest vertex of each tree and Connection <- false;
//   L_s^a, L_s^b <- GetSortedList; GetBestTreeParent: the first free entry of each list gives
//   (x_min^a, C_min^a) and (x_min^b, C_min^b); x_rand joins T_a if C_min^a <= C_min^b, else T_b;
//   RewireVertices in that tree; if Connection, ConnectTrees offers start..x_rand..goal.
//
// The paper's slips, and how they are resolved here:
// - Algorithm 9's comparison is reversed (it would keep the dearer path): the new path replaces
//   the best one when it is cheaper.
// - Connection is set to true at the start of every iteration (Algorithm 7 sets it once, so a
//   single nearest-vertex fallback would disable ConnectTrees for good).
// - L_s in lines 16 and 19 of Algorithm 7 is the selected tree's list (L_s^a or L_s^b).
// - C_min is +infinity when a list has no collision-free entry; when neither list has one, the
//   sample is dropped (nothing is inserted).
// - c(x_init, x) is the cost-to-come in the tree, not the straight-line distance from the root.
// - The ConnectTrees path is sigma_a | sigma_b = start..x_min^a, x_rand, x_min^b..goal; its cost
//   C_min^a + C_min^b. It is offered only when both lists have a free entry.
// Other choices: the near radius r = min(gamma (log n / n)^(1/d), max_edge_length) counts n as
// all vertices of both trees + 1: the two trees sample one space, so their union is the sample
// set whose density the RRT* radius argument needs (and the +1 keeps r > 0 for the two roots).
// At most K neighbours per tree; Sample draws at most sample_attempts points; the best cost is
// the live cost of the stored connection, which only falls as rewiring shortens either side.
// Not in the paper, in every parameter set (issue 17: trivial queries answered at once):
// - init() tries the straight motion start -> goal (PlannerBase::connect_direct: one exact
//   motion check, none when start == goal): free, the roots' pair is the best path [start,
//   goal], found at iteration 0, cost 0 when start == goal. The paper's planner finds it only
//   through samples: issue 17 reports, with Params{}, a goal 0.5 from the start with a path of
//   cost 1.796 after 4,000 iterations, start == goal one of 11.0, and a controller re-planning
//   every tick circling 1-3 units from the goal, never arriving (tests/test_trivial_queries.cpp
//   has that controller; it failed for B-RRT*, IB-RRT* and BiRRT before this).
// - A new vertex within the near radius of the other tree's root tries the segment to it
//   (check_root) when the other near list does not hold the root: the root is the cheapest
//   entry of any list it is in, so the list's pass has tried it first, but the list keeps only
//   the K nearest, and near a root (path bias crowds the best path's ends) the root drops out.
//   Checked before RewireVertices, so max_motion_checks leaves it a check, and offered after.
//   The per-iteration bound is unchanged: the rewire pass skips the parent, so it checks at most
//   K - 1 entries, and 2K (the parent passes) + 1 + (K - 1) = 3K.
// Not in the paper, off by default: pruning, recycling and path bias (docs/design.md, "Pruning,
// recycling and path bias"), as for RRT*.
// Not in the paper, on in tuned_params() (Params::extend_other_tree; issue 17): until the first
// solution, the tree that did not take the sample (a dropped sample: the trees in turn) takes
// one Extend step (extend_length(r)) from its nearest vertex towards it, as both trees of
// RRT-Connect follow every sample. Why: the paper's rule gives each sample to the tree that
// reaches it more cheaply, so when the start sits in a pocket (a bug trap, a room behind narrow
// gaps) the goal tree claims every sample outside it, the start tree grows only from the few
// samples inside, and the near radius, shrinking with both trees' count, makes its way out ever
// less likely. With the step, each sample outside also pulls the starved tree's frontier
// towards it. A nearest vertex within r of x is skipped (x's near list held it, and the parent
// pass tried it). The step's end within r of x_new gets one more check, the join. Work: one
// nearest query, at most two motion checks and one vertex more per iteration (work_bound), and
// a second slot when recycling. Measured (ibrrt robustness --planners ib-rrt-star --budget 1
// --extend-other off|on, 8 scenes x 5 seeds per 2D family, 6 x 4 in 3D): the slowest first
// solution fell on bugtrap-2d from 13,019 to 3,688 iterations, pocket-2d 2,255 to 827,
// clutter-gap0-2d 3,919 to 2,303, clutter-2d 664 to 518; pocket-3d's p95 from 6,780 to 3,260;
// bugtrap-3d solved 23 of 24 runs instead of 22; no median rose. tests/test_regression_scenes
// replays the worst of these runs.
// The step's nearest query: o is usually the starved tree, and x lies among the other tree's
// vertices, far from o's, so the grid's rings walk every vertex of both trees out to o's
// nearest. On 2D-Cluttered (A) (seed 3; o is the goal tree, 28 vertices against 2,958 at
// iteration 3,000) that was 280 cells and 866 chain entries per query and 63 % of the run's
// instructions, for steps of which 3,154 of 3,463 failed their motion check. So o's nearest
// vertex is found by walking o's vertices from its root (nearest_by_walk) when o holds at most
// kWalkMax = 256 of them or at most a quarter of the other tree's, else by the grid. The walk
// finds the same vertex (the exact nearest, ties to the lower index): every run is the same as
// with the grid (the determinism hashes too), only cheaper. The bounded mode keeps the capped
// grid query, which work_bound counts. Measured: instructions of the whole process to the first
// solution on (A), seeds 1-5 (valgrind --tool=callgrind build/release/ports/host/ibrrt plan
// ports/host/scenes/cluttered-a.scene --planner ib-rrt-star --seed S --iterations 100000
// --until-cost 1e30 --extend-other on|off), median 119.5 M with the grid, 47.8 M with the
// walk, 43.8 M with the extension off (5.2 M of each is parsing and init), at the same
// iterations all three ways (2,220 / 3,841 / 3,464 / 2,799 / 1,304). The robustness campaign
// above (one core of a shared, loaded machine, so times vary; two campaigns each): the same
// 400 runs as with the grid, in 37-50 s instead of 178-302 s (12 s off, the quieter run), most of
// it the 60,000-iteration runs on the scenes without a path; bugtrap-3d's p95 time to the first
// solution from 2.4-3.7 s to 0.5-0.7 s. slits-3d's trees are both large (17,739 and 6,393
// vertices at iteration 25,000), so it keeps the grid and most of the cost: its p95 time
// 7.2-10.0 s with the grid, 5.4-6.3 s now, 0.85 s off, at the same iterations.
// Bounded mode (Params::max_motion_checks = Q): both lists' parent passes and the rewire pass
// share Q checks per step; the parent passes go on in the next step when they run out
// (Connection and the first list's result are kept). See rrt_star.cpp.
#include "ibrrt/ib_rrt_star.hpp"

namespace ibrrt::inline IBRRT_ABI {

namespace {
// extend_other: tree o's nearest vertex is found by walking o when o holds at most kWalkMax
// vertices, or at most 1 / kWalkRatio of the other tree's (the header gives the measurements).
constexpr std::int32_t kWalkMax = 256;
constexpr std::int32_t kWalkRatio = 4;
}  // namespace

template <int Dim>
Status IbRrtStar<Dim>::init(const Params& params, const World<Dim>& world, const Vec<Dim>& start,
                            const Vec<Dim>& goal, void* storage, std::size_t storage_bytes) {
  const Status s = this->init_base(params, world, start, goal, storage, storage_bytes, true);
  if (s == Status::ok) this->connect_direct();
  return s;
}

template <int Dim>
Status IbRrtStar<Dim>::step() {
  bool run = false;
  // The extension of the other tree needs a second slot, as RRT*'s goal vertex does.
  const std::int32_t slots = this->params_.extend_other_tree && !this->has_solution() ? 2 : 1;
  if (const Status s = this->begin_iteration(&run, slots); s != Status::ok) return s;
  auto& lists = this->lists_;
  auto& resume = this->resume_;
  constexpr unsigned kBoth = (1u << kStartTree) | (1u << kGoalTree);
  Vec<Dim> x = Vec<Dim>::Zero();
  bool connection = true;  // reset every iteration
  std::int32_t best[2] = {-1, -1};
  std::uint8_t first = kStartTree;  // the list whose parent pass runs first this step
  std::int32_t from = 0;
  bool have = false;
  int took = -1;  // the tree x joined, if it did
  NodeIndex inserted = kNoNode;
  if (resume.stage != 0) {  // bounded mode: the parent passes of an earlier sample go on
    resume.stage = 0;
    x = resume.x;
    connection = resume.connection;
    best[0] = resume.best[0];
    best[1] = resume.best[1];
    first = resume.tree;
    from = resume.next;
    have = true;
  } else if (run && this->sample_free(x)) {                           // line 6
    this->near_vertices(x, this->near_radius(), kBoth, lists);        // line 7
    if (lists[kStartTree].size == 0 && lists[kGoalTree].size == 0) {  // lines 8-10
      this->nearest_vertex(x, kBoth, lists);
      this->steer_to_fallback(x, lists, kBoth);
      connection = false;
    }
    for (std::uint8_t t : {kStartTree, kGoalTree}) {
      this->drop_long_edges(lists[t]);
      this->sort_list(lists[t]);  // lines 11-12
    }
    have = true;
  }
  for (std::uint8_t t = first; have && t <= kGoalTree; ++t) {
    best[t] = this->choose_best_parent(x, lists[t], t == first ? from : 0);  // Alg. 8, 2-9
    if (best[t] == this->kPassPending) {
      resume.stage = 1;
      resume.tree = t;
      resume.connection = connection;
      resume.best[0] = best[0];
      resume.best[1] = best[1];
      resume.x = x;
      have = false;
    }
  }
  if (have) {
    const Scalar c_a =
        best[kStartTree] >= 0 ? lists[kStartTree].entries[best[kStartTree]].key : kInfinity;
    const Scalar c_b =
        best[kGoalTree] >= 0 ? lists[kGoalTree].entries[best[kGoalTree]].key : kInfinity;
    const std::uint8_t t = c_a <= c_b ? kStartTree : kGoalTree;  // Algorithm 8, lines 10-14
    // (Pruning: a vertex that would fail the bound at once is not inserted. A cheaper
    // connection through x would have c_a + c_b < c, so x passes in both trees then.)
    if ((best[kStartTree] >= 0 || best[kGoalTree] >= 0) &&
        !this->doomed(x, lists[t].entries[best[t]].key, t)) {
      const std::uint8_t other = t == kStartTree ? kGoalTree : kStartTree;
      const detail::NearEntry parent = lists[t].entries[best[t]];
      const Scalar reach = this->near_radius();  // x's, as its near lists were found
      const NodeIndex x_new = this->insert_vertex(x, parent.node, parent.key);  // lines 15/18
      // The other root within reach: checked before the rewire pass, so that the cap leaves it
      // a check, and offered after it, against the best cost the rewiring may have lowered.
      const RootCheck root = this->check_root(x_new, reach, &lists[other]);
      this->rewire_vertices(x_new, lists[t], parent.node);  // lines 16/19
      if (connection && best[other] >= 0) {                 // Algorithm 8, line 15
        const NodeIndex joint = lists[other].entries[best[other]].node;
        if (t == kStartTree) {
          this->offer_solution(x_new, joint);  // Algorithm 9
        } else {
          this->offer_solution(joint, x_new);
        }
      }
      if (root == RootCheck::free) this->offer_root(x_new);
      took = t;
      inserted = x_new;
    }
  }
  if (have && this->params_.extend_other_tree && !this->has_solution()) {
    // The tree that did not take x follows it; a dropped x, the trees in turn.
    const std::uint8_t o =
        took == kStartTree || (took < 0 && (this->iterations() & 1) != 0) ? kGoalTree : kStartTree;
    extend_other(x, o, inserted);
  }
  this->end_iteration();
  return Status::ok;
}

template <int Dim>
void IbRrtStar<Dim>::extend_other(const Vec<Dim>& x, std::uint8_t o, NodeIndex x_new) {
  auto& pool = this->pool_;
  auto& lists = this->lists_;
  if (pool.full() || this->checks_left_ == 0) return;
  // o's nearest vertex: by a walk of o when o is small or a quarter of the other tree or less
  // (the same vertex; see the header), else by the grid. The bounded mode keeps the grid, whose
  // caps bound its work.
  const std::int32_t size_o = pool.tree_live[o], size_other = pool.tree_live[o ^ 1];
  if (!this->params_.bounded() && (size_o <= kWalkMax || kWalkRatio * size_o <= size_other)) {
    this->nearest_by_walk(x, o, lists[o]);
  } else {
    this->nearest_vertex(x, 1u << o, lists);
  }
  if (lists[o].size == 0) return;
  const NodeIndex q = lists[o].entries[0].node;
  const Vec<Dim> qp = pool.position(q);
  const Scalar r = this->near_radius();
  const Scalar d = this->distance(qp, x);
  // Within the near radius, q was in x's list (or was x's nearest-vertex fallback), and the
  // parent pass has tried it.
  if (d <= r) return;
  const Scalar step = this->extend_length(r);
  if (this->checks_left_ > 0) --this->checks_left_;
  if (d <= step) {
    // x itself is within one step: the segment joins the trees (x_new may be kNoNode: x was
    // dropped, reachable from neither list, and then it becomes o's vertex).
    if (!this->motion_free(qp, x)) return;
    if (x_new == kNoNode) {
      this->insert_vertex(x, q, pool.costs[q] + d);
    } else if (o == kGoalTree) {
      this->offer_solution(x_new, q);
    } else {
      this->offer_solution(q, x_new);
    }
    return;
  }
  const Vec<Dim> y = this->extend(qp, x, step);
  if (!this->motion_free(qp, y)) return;
  const NodeIndex n = this->insert_vertex(y, q, pool.costs[q] + this->distance(qp, y));
  // The new vertex within reach of x_new: one more check joins the trees through it.
  if (x_new == kNoNode || this->checks_left_ == 0 || !(this->distance(y, x) <= r)) return;
  if (this->checks_left_ > 0) --this->checks_left_;
  if (!this->motion_free(y, x)) return;
  if (o == kGoalTree) {
    this->offer_solution(x_new, n);
  } else {
    this->offer_solution(n, x_new);
  }
}

template class IbRrtStar<2>;
template class IbRrtStar<3>;

}  // namespace ibrrt::inline IBRRT_ABI
