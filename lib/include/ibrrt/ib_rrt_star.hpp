// ibrrt — IB-RRT* (Algorithms 7-9). The algorithm, and where this implementation departs from the
// paper's pseudocode and why, are documented at the top of src/ib_rrt_star.cpp.
#pragma once

#include <cstddef>

#include "ibrrt/planner.hpp"

namespace ibrrt::inline IBRRT_ABI {

template <int Dim>
class IbRrtStar : public PlannerBase<Dim> {
 public:
  static constexpr PlannerKind kKind = PlannerKind::ib_rrt_star;
  static constexpr const char* kName = "ib-rrt-star";

  // storage: at least bytes_required(params) bytes, aligned to kStorageAlignment. On failure
  // nothing changes: a planner never initialised stays so (step() returns not_initialized), one
  // that was keeps its tree, world and parameters, and every query answers as before.
  [[nodiscard]] Status init(const Params& params, const World<Dim>& world, const Vec<Dim>& start,
                            const Vec<Dim>& goal, void* storage, std::size_t storage_bytes);
  // One iteration. ok, node_budget_reached (nothing done), not_initialized, or world_changed.
  [[nodiscard]] Status step();

 private:
  // Params::extend_other_tree: tree o takes one step from its nearest vertex towards x (which
  // joined the other tree as x_new, or was dropped: kNoNode).
  void extend_other(const Vec<Dim>& x, std::uint8_t o, NodeIndex x_new);
};

}  // namespace ibrrt::inline IBRRT_ABI
