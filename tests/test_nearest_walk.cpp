// PlannerBase::nearest_by_walk, IB-RRT*'s nearest query for extend_other_tree into a small tree:
// the same vertex as the grid's uncapped nearest query, and the per-tree node counts it relies
// on (NodePool::tree_live) kept through insertions and recycling's removals.
#include <doctest/doctest.h>

#include <cstdint>
#include <vector>

#include "ibrrt/ibrrt.hpp"
#include "support/scenes.hpp"

using namespace ibrrt;
using namespace ibrrt::test;

namespace {

template <int Dim>
struct Probe : IbRrtStar<Dim> {
  using Base = PlannerBase<Dim>;
  // The nearest vertex of tree t to x, by the walk and by the grid.
  NodeIndex by_walk(const Vec<Dim>& x, std::uint8_t t) {
    this->nearest_by_walk(x, t, this->lists_[t]);
    return this->lists_[t].entries[0].node;
  }
  NodeIndex by_grid(const Vec<Dim>& x, std::uint8_t t) {
    this->nearest_vertex(x, 1u << t, this->lists_);
    return this->lists_[t].size == 1 ? this->lists_[t].entries[0].node : kNoNode;
  }
  Scalar dist(NodeIndex n, const Vec<Dim>& x) const {
    return this->distance(this->pool_.position(n), x);
  }
  std::int32_t tree_size(std::uint8_t t) const { return this->pool_.tree_live[t]; }
};

template <int Dim, class World>
void check_walk(const World& world, const Vec<Dim>& start, const Vec<Dim>& goal,
                const Aabb<Dim>& bounds) {
  // Params{} with the extension on (no pruning: the grid's nearest query is uncapped) and a
  // small budget that recycling keeps full, so that nodes of both trees are removed too.
  Params p;
  p.seed = 5;
  p.max_nodes = 700;
  p.extend_other_tree = true;
  p.budget_policy = BudgetPolicy::recycle;
  std::vector<std::byte> buf(Probe<Dim>::bytes_required(p) + 16);
  void* storage =
      reinterpret_cast<void*>((reinterpret_cast<std::uintptr_t>(buf.data()) + 15) / 16 * 16);
  static Probe<Dim> probe;
  REQUIRE(probe.init(p, world, start, goal, storage, Probe<Dim>::bytes_required(p)) == Status::ok);
  detail::Pcg32 rng(17, 3);
  std::int64_t compared = 0, different_trees = 0;
  for (int round = 0; round < 6; ++round) {
    for (int i = 0; i < 400; ++i) REQUIRE(probe.step() == Status::ok);
    REQUIRE(probe.check_invariants(false).status == Status::ok);  // tree_live among them
    REQUIRE(probe.tree_size(0) + probe.tree_size(1) == probe.node_count());
    if (probe.tree_size(0) != probe.tree_size(1)) ++different_trees;
    for (int k = 0; k < 300; ++k) {
      // Points in the bounds and up to a tenth of their extent beyond them.
      Vec<Dim> x;
      for (int a = 0; a < Dim; ++a) {
        const Scalar lo = bounds.lo[a], hi = bounds.hi[a], margin = (hi - lo) / 10;
        x[a] = rng.uniform(lo - margin, hi + margin);
      }
      for (std::uint8_t t : {kStartTree, kGoalTree}) {
        const NodeIndex w = probe.by_walk(x, t), g = probe.by_grid(x, t);
        REQUIRE(g != kNoNode);
        CHECK(w == g);
        CHECK(probe.dist(w, x) == probe.dist(g, x));
        ++compared;
      }
    }
  }
  CHECK(compared == 6 * 300 * 2);
  CHECK(different_trees > 0);                // the counts are per tree, not halves of the total
  CHECK(probe.node_count() == p.max_nodes);  // full: recycling has removed nodes
}

}  // namespace

TEST_CASE("nearest_by_walk finds the grid's nearest vertex; per-tree counts survive recycling") {
  Query2 q2;
  const auto& w2 = cluttered_a(q2);
  check_walk<2>(w2, q2.start, q2.goal, w2.bounds());
  Query3 q3;
  const auto& w3 = walls_3d(q3);
  check_walk<3>(w3, q3.start, q3.goal, w3.bounds());
}
