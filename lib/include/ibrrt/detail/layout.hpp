// ibrrt — how a planner carves its caller's buffer. One function of Params decides every size,
// so bytes_required() is exact, constexpr, and independent of the world.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "ibrrt/config.hpp"
#include "ibrrt/params.hpp"

namespace ibrrt::inline IBRRT_ABI::detail {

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

constexpr std::uint64_t align_up(std::uint64_t n) {
  return (n + kStorageAlignment - 1) / kStorageAlignment * kStorageAlignment;
}

// Offsets and total in bytes, as Size (size_t on the target). Every size is computed in 64 bits
// whatever Size is: max_nodes up to 2^28 needs several GB, which a 32-bit size_t would wrap into
// a small total that an undersized buffer passes. A layout whose total Size cannot hold (more
// than the target's address space) is rejected like invalid params: total == 0. Size is a
// parameter so that the host tests can run the 32-bit arithmetic (Layout<Dim, std::uint32_t>).
template <int Dim, class Size = std::size_t>
struct Layout {
  Size positions = 0, costs = 0, parents = 0, first_child = 0, next_sibling = 0, hash_next = 0,
       tree = 0, cells = 0, near_lists = 0, path = 0, total = 0;

  static constexpr Layout make(const Params& p) {
    Layout l;
    if (p.max_nodes < kMinNodes || p.max_nodes > kMaxNodesLimit || p.max_neighbours < 1 ||
        p.max_neighbours > kMaxNeighboursLimit) {
      return l;  // total == 0: invalid params need no storage
    }
    const auto n = static_cast<std::uint64_t>(p.max_nodes);
    std::uint64_t at = 0;
    std::uint64_t offsets[10] = {};
    int next = 0;
    auto take = [&](std::uint64_t bytes) {
      offsets[next++] = at;
      at += align_up(bytes);
    };
    take(n * Dim * sizeof(Scalar));  // positions
    take(n * sizeof(Scalar));        // costs
    take(n * sizeof(NodeIndex));     // parents
    take(n * sizeof(NodeIndex));     // first_child
    take(n * sizeof(NodeIndex));     // next_sibling
    take(n * sizeof(NodeIndex));     // hash_next
    take(n * sizeof(std::uint8_t));  // tree
    take(static_cast<std::uint64_t>(cell_capacity(p.max_nodes)) * sizeof(NodeIndex));  // cells
    // Two near lists (one per tree) of K entries, plus one K-entry scratch list.
    take(3 * static_cast<std::uint64_t>(p.max_neighbours) * sizeof(NearEntry));  // near_lists
    // Path optimisation: the optimised best path, max_path_points points (none when off).
    const bool path =
        p.path_opt && p.max_path_points >= kMinPathPoints && p.max_path_points <= kMaxPathPoints;
    // (Its points, Dim scalars each, then two level bytes per point: path_optimizer.hpp.)
    take(path ? static_cast<std::uint64_t>(p.max_path_points) * (Dim * sizeof(Scalar) + 2) : 0);
    // At most 2^28 nodes of at most 3 doubles and 4 int32s: far below 2^64, no 64-bit wrap.
    if (at > static_cast<std::uint64_t>(std::numeric_limits<Size>::max())) return l;
    // Every offset is below the total, so each fits Size too.
    l.positions = static_cast<Size>(offsets[0]);
    l.costs = static_cast<Size>(offsets[1]);
    l.parents = static_cast<Size>(offsets[2]);
    l.first_child = static_cast<Size>(offsets[3]);
    l.next_sibling = static_cast<Size>(offsets[4]);
    l.hash_next = static_cast<Size>(offsets[5]);
    l.tree = static_cast<Size>(offsets[6]);
    l.cells = static_cast<Size>(offsets[7]);
    l.near_lists = static_cast<Size>(offsets[8]);
    l.path = path ? static_cast<Size>(offsets[9]) : 0;
    l.total = static_cast<Size>(at);
    return l;
  }
};

}  // namespace ibrrt::inline IBRRT_ABI::detail
