// ibrrt — BiRRT (RRT-Connect, Kuffner & LaValle 2000): the plain bidirectional RRT with the greedy
// connect heuristic. Not asymptotically optimal; the fast feasible planner, and the baseline of
// the paper's Figure 10 and Theorem 3. Documented at the top of src/birrt.cpp.
#pragma once

#include <cstddef>

#include "ibrrt/planner.hpp"

namespace ibrrt::inline IBRRT_ABI {

template <int Dim>
class BiRrt : public PlannerBase<Dim> {
 public:
  static constexpr PlannerKind kKind = PlannerKind::birrt;
  static constexpr const char* kName = "birrt";

  // As the other planners' init(): on failure nothing changes.
  [[nodiscard]] Status init(const Params& params, const World<Dim>& world, const Vec<Dim>& start,
                            const Vec<Dim>& goal, void* storage, std::size_t storage_bytes);
  // One iteration: extend the active tree towards a sample, then greedily connect the other
  // tree to the new vertex, then swap. ok, node_budget_reached, not_initialized, or
  // world_changed.
  [[nodiscard]] Status step();

 private:
  std::uint8_t active_ = kStartTree;
};

}  // namespace ibrrt::inline IBRRT_ABI
