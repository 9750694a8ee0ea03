// ibrrt — B-RRT* (Algorithms 5-6). The algorithm, and where this implementation departs from the
// paper's pseudocode and why, are documented at the top of src/b_rrt_star.cpp.
#pragma once

#include <cstddef>

#include "ibrrt/planner.hpp"

namespace ibrrt {

template <int Dim>
class BRrtStar : public PlannerBase<Dim> {
 public:
  static constexpr PlannerKind kKind = PlannerKind::b_rrt_star;
  static constexpr const char* kName = "b-rrt-star";

  // storage: at least bytes_required(params) bytes, aligned to kStorageAlignment. On failure
  // the planner stays uninitialised (step() returns not_initialized) and nothing else changes.
  [[nodiscard]] Status init(const Params& params, const World<Dim>& world, const Vec<Dim>& start,
                            const Vec<Dim>& goal, void* storage, std::size_t storage_bytes);
  // One iteration. ok, node_budget_reached (nothing done), or not_initialized.
  [[nodiscard]] Status step();

  // The tree that extends in the next iteration (Algorithm 5 swaps T_a and T_b every iteration).
  std::uint8_t active_tree() const { return active_; }

 private:
  std::uint8_t active_ = kStartTree;
};

}  // namespace ibrrt
