// Compile-time rules of the misuse contract that must hold on every target: included by
// tests/test_misuse.cpp (the host) and compiled alone for the Cortex-M4 by tests/misuse.cmake
// (test misuse_static_checks_cortex_m, arm-none-eabi-g++, where size_t has 32 bits).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "ibrrt/ibrrt.hpp"

namespace ibrrt::misuse_checks {

// Planners and worlds point into storage (StaticPlanner and StaticWorld into their own): a copy
// would share it, a move would leave the new object pointing into the old one.
template <class T>
constexpr bool pinned = !std::is_copy_constructible_v<T> && !std::is_copy_assignable_v<T> &&
                        !std::is_move_constructible_v<T> && !std::is_move_assignable_v<T>;

static_assert(pinned<PlannerBase<2>> && pinned<PlannerBase<3>>);
static_assert(pinned<RrtStar<2>> && pinned<BRrtStar<2>> && pinned<IbRrtStar<2>> &&
              pinned<BiRrt<2>>);
static_assert(pinned<RrtStar<3>> && pinned<BRrtStar<3>> && pinned<IbRrtStar<3>> &&
              pinned<BiRrt<3>>);
static_assert(pinned<StaticPlanner<IbRrtStar, 2, 64>> && pinned<StaticPlanner<BiRrt, 3, 64>>);
static_assert(pinned<World<2>> && pinned<World<3>>);
static_assert(pinned<StaticWorld<2, 4>> && pinned<StaticWorld<3, 4, 8>>);
// A TreeView is a view (a pointer to its planner's pool, which cannot move): copying one is
// copying the pointer, and it is valid while its planner lives.
static_assert(std::is_trivially_copyable_v<TreeView<2>> && sizeof(TreeView<2>) == sizeof(void*));

// Layout sizes are computed in 64 bits and refused when the target's size_t cannot hold them.
constexpr Params nodes(std::int32_t n) {
  Params p;
  p.max_nodes = n;
  return p;
}
// The largest budget in 64 bits: several GB, more than any 32-bit address space.
static_assert(detail::Layout<2, std::uint64_t>::make(nodes(kMaxNodesLimit)).total >
              std::numeric_limits<std::uint32_t>::max());
static_assert(detail::Layout<3, std::uint64_t>::make(nodes(kMaxNodesLimit)).total >
              std::numeric_limits<std::uint32_t>::max());
// ... and with a 32-bit size type the same layout is refused, not wrapped.
static_assert(detail::Layout<2, std::uint32_t>::make(nodes(kMaxNodesLimit)).total == 0);
static_assert(detail::Layout<3, std::uint32_t>::make(nodes(kMaxNodesLimit)).total == 0);
// A budget that fits is the same in either size type.
static_assert(detail::Layout<3, std::uint32_t>::make(nodes(100'000)).total ==
              detail::Layout<3, std::uint64_t>::make(nodes(100'000)).total);
// This target: with a 32-bit size_t bytes_required() is 0 (init() says invalid_argument); with
// a 64-bit one it is the full 64-bit total.
static_assert(sizeof(std::size_t) != 4 ||
              PlannerBase<2>::bytes_required(nodes(kMaxNodesLimit)) == 0);
static_assert(sizeof(std::size_t) != 4 ||
              PlannerBase<3>::bytes_required(nodes(kMaxNodesLimit)) == 0);
static_assert(sizeof(std::size_t) != 8 ||
              PlannerBase<3>::bytes_required(nodes(kMaxNodesLimit)) ==
                  detail::Layout<3, std::uint64_t>::make(nodes(kMaxNodesLimit)).total);

// The scalar is in the ABI: the library's types live in the inline namespace of their scalar.
#ifndef IBRRT_SCALAR
static_assert(std::is_same_v<World<2>, scalar_float::World<2>>);
static_assert(std::is_same_v<Params, scalar_float::Params>);
#endif

}  // namespace ibrrt::misuse_checks
