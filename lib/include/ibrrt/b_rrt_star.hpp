// ibrrt — B-RRT* (Algorithms 5-6). The algorithm, and where this implementation departs from the
// paper's pseudocode and why, are documented at the top of src/b_rrt_star.cpp.
#pragma once

#include <cstddef>

#include "ibrrt/planner.hpp"

namespace ibrrt::inline IBRRT_ABI {

template <int Dim>
class BRrtStar : public PlannerBase<Dim> {
 public:
  static constexpr PlannerKind kKind = PlannerKind::b_rrt_star;
  static constexpr const char* kName = "b-rrt-star";

  // storage: at least bytes_required(params) bytes, aligned to kStorageAlignment. On failure
  // nothing changes: a planner never initialised stays so (step() returns not_initialized), one
  // that was keeps its tree, world and parameters, and every query answers as before.
  [[nodiscard]] Status init(const Params& params, const World<Dim>& world, const Vec<Dim>& start,
                            const Vec<Dim>& goal, void* storage, std::size_t storage_bytes);
  // One iteration. ok, node_budget_reached (nothing done), not_initialized, or world_changed.
  [[nodiscard]] Status step();

  // The tree that extends in the next iteration (Algorithm 5 swaps T_a and T_b every iteration).
  std::uint8_t active_tree() const { return active_; }

 private:
  std::uint8_t active_ = kStartTree;
};

}  // namespace ibrrt::inline IBRRT_ABI
