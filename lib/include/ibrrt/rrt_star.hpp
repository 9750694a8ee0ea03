// ibrrt — RRT* (Algorithms 1-4). The algorithm, and where this implementation departs from the
// paper's pseudocode and why, are documented at the top of src/rrt_star.cpp.
#pragma once

#include <cstddef>

#include "ibrrt/planner.hpp"

namespace ibrrt::inline IBRRT_ABI {

template <int Dim>
class RrtStar : public PlannerBase<Dim> {
 public:
  static constexpr PlannerKind kKind = PlannerKind::rrt_star;
  static constexpr const char* kName = "rrt-star";

  // storage: at least bytes_required(params) bytes, aligned to kStorageAlignment. On failure
  // nothing changes: a planner never initialised stays so (step() returns not_initialized), one
  // that was keeps its tree, world and parameters, and every query answers as before.
  [[nodiscard]] Status init(const Params& params, const World<Dim>& world, const Vec<Dim>& start,
                            const Vec<Dim>& goal, void* storage, std::size_t storage_bytes);
  // One iteration. ok, node_budget_reached (nothing done), not_initialized, or world_changed.
  [[nodiscard]] Status step();

 private:
  void try_connect_goal(NodeIndex x_new, Scalar r);
};

}  // namespace ibrrt::inline IBRRT_ABI
