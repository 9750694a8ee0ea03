// ibrrt — how a planner carves its caller's buffer. One function of Params decides every size,
// so bytes_required() is exact, constexpr, and independent of the world.
#pragma once

#include <cstddef>
#include <cstdint>

#include "ibrrt/config.hpp"
#include "ibrrt/params.hpp"

namespace ibrrt::detail {

// One entry of a near list: a node, its distance to the query point, and the sort key
// c(x_init, x') + c(x', x) (Algorithm 2's C').
struct NearEntry {
  NodeIndex node;
  Scalar dist;
  Scalar key;
};

// The grid never has more cells than this: at most one 4-byte cell head per 4 nodes.
constexpr std::int32_t cell_capacity(std::int32_t max_nodes) {
  return max_nodes / 4 > 64 ? max_nodes / 4 : 64;
}

constexpr std::size_t align_up(std::size_t n) {
  return (n + kStorageAlignment - 1) / kStorageAlignment * kStorageAlignment;
}

template <int Dim>
struct Layout {
  std::size_t positions = 0, costs = 0, parents = 0, first_child = 0, next_sibling = 0,
              hash_next = 0, tree = 0, cells = 0, near_lists = 0, path = 0, total = 0;

  static constexpr Layout make(const Params& p) {
    Layout l;
    if (p.max_nodes < kMinNodes || p.max_nodes > kMaxNodesLimit || p.max_neighbours < 1 ||
        p.max_neighbours > kMaxNeighboursLimit) {
      return l;  // total == 0: invalid params need no storage
    }
    const auto n = static_cast<std::size_t>(p.max_nodes);
    std::size_t at = 0;
    auto take = [&at](std::size_t bytes) {
      const std::size_t here = at;
      at += align_up(bytes);
      return here;
    };
    l.positions = take(n * Dim * sizeof(Scalar));
    l.costs = take(n * sizeof(Scalar));
    l.parents = take(n * sizeof(NodeIndex));
    l.first_child = take(n * sizeof(NodeIndex));
    l.next_sibling = take(n * sizeof(NodeIndex));
    l.hash_next = take(n * sizeof(NodeIndex));
    l.tree = take(n * sizeof(std::uint8_t));
    l.cells = take(static_cast<std::size_t>(cell_capacity(p.max_nodes)) * sizeof(NodeIndex));
    // Two near lists (one per tree) of K entries, plus one K-entry scratch list.
    l.near_lists = take(3 * static_cast<std::size_t>(p.max_neighbours) * sizeof(NearEntry));
    // Path optimisation: the optimised best path, max_path_points points (none when off).
    if (p.path_opt && p.max_path_points >= kMinPathPoints && p.max_path_points <= kMaxPathPoints) {
      // (Its points, Dim scalars each, then a byte per point: path_optimizer.hpp.)
      l.path = take(static_cast<std::size_t>(p.max_path_points) * (Dim * sizeof(Scalar) + 1));
    }
    l.total = at;
    return l;
  }
};

}  // namespace ibrrt::detail
