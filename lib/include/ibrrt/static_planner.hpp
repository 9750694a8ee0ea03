// ibrrt — planners that own their storage inline, for users who do not want to size buffers.
//
//   ibrrt::StaticPlanner<ibrrt::IbRrtStar, 2, 4096> planner;   // storage sized at compile time
//   Status s = planner.init(params, world, start, goal);        // params.max_nodes <= 4096
#pragma once

#include <cstddef>
#include <cstdint>

#include "ibrrt/params.hpp"
#include "ibrrt/planner.hpp"

namespace ibrrt::inline IBRRT_ABI {

template <template <int> class Planner, int Dim, std::int32_t MaxNodes,
          std::int32_t MaxNeighbours = Params{}.max_neighbours>
class StaticPlanner : public Planner<Dim> {
 public:
  static constexpr Params capacity_params() {
    Params p;
    p.max_nodes = MaxNodes;
    p.max_neighbours = MaxNeighbours;
    return p;
  }
  static constexpr std::size_t kStorageBytes = PlannerBase<Dim>::bytes_required(capacity_params());
  static_assert(kStorageBytes > 0, "MaxNodes or MaxNeighbours out of range");

  // params.max_nodes <= MaxNodes and params.max_neighbours <= MaxNeighbours, else
  // storage_too_small.
  [[nodiscard]] Status init(const Params& params, const World<Dim>& world, const Vec<Dim>& start,
                            const Vec<Dim>& goal) {
    return Planner<Dim>::init(params, world, start, goal, storage_, sizeof(storage_));
  }

 private:
  alignas(kStorageAlignment) std::byte storage_[kStorageBytes];
};

}  // namespace ibrrt::inline IBRRT_ABI
