// ibrrt — the node pool: struct-of-arrays behind integer indices, shared by both trees.
//
// Per node: position (Dim Scalars), cost-to-come, parent, first child and next sibling (the
// child links that cost propagation walks), the spatial hash's chain link, and a tree tag.
// 2D float: 8 + 4 + 4*4 + 1 = 29 bytes; 3D float: 33 bytes (see docs/design.md).
//
// Removed nodes (pruning, recycling) go on a free list threaded through hash_next (a free node is
// in no grid chain, so the link is unused) and are tagged kFreeTree; allocate() takes from the
// free list first. So ids lie in [0, size) but are not dense: live counts the nodes in use, and
// the free list costs no byte per node.
#pragma once

#include <cstdint>

#include "ibrrt/config.hpp"

namespace ibrrt::inline IBRRT_ABI::detail {

template <int Dim>
struct NodePool {
  Scalar* positions = nullptr;  // Dim per node, interleaved
  Scalar* costs = nullptr;
  NodeIndex* parents = nullptr;
  NodeIndex* first_child = nullptr;
  NodeIndex* next_sibling = nullptr;
  NodeIndex* hash_next = nullptr;
  std::uint8_t* tree = nullptr;
  std::int32_t capacity = 0;
  std::int32_t size = 0;  // one past the highest id ever allocated
  // (After size, with defaults, so that {arrays..., capacity, size} still initialises a pool.)
  std::int32_t live = 0;          // nodes in use: size minus the free list's length
  NodeIndex free_head = kNoNode;  // the last node released (its hash_next: the one before)
  // Nodes in use per tree (kStartTree, kGoalTree; a tag above 1 is counted in neither).
  std::int32_t tree_live[2] = {0, 0};

  static constexpr std::uint8_t kFreeTree = 0xFF;  // the tree tag of a free slot

  Eigen::Map<Vec<Dim>> position(NodeIndex i) { return Eigen::Map<Vec<Dim>>(positions + Dim * i); }
  Eigen::Map<const Vec<Dim>> position(NodeIndex i) const {
    return Eigen::Map<const Vec<Dim>>(positions + Dim * i);
  }
  bool full() const { return live >= capacity; }
  bool alive(NodeIndex i) const { return tree[i] != kFreeTree; }

  // A new parentless, childless node; the caller links it. Requires !full(). Reuses the most
  // recently released slot if there is one (LIFO: deterministic, and the slot is warm in cache).
  NodeIndex allocate(const Vec<Dim>& x, Scalar cost, std::uint8_t tree_id) {
    IBRRT_ASSERT(!full());
    NodeIndex i = free_head;
    if (i != kNoNode) {
      free_head = hash_next[i];
    } else {
      i = size++;
    }
    ++live;
    if (tree_id < 2) ++tree_live[tree_id];
    position(i) = x;
    costs[i] = cost;
    parents[i] = kNoNode;
    first_child[i] = kNoNode;
    next_sibling[i] = kNoNode;
    hash_next[i] = kNoNode;
    tree[i] = tree_id;
    return i;
  }

  void link_child(NodeIndex parent, NodeIndex child) {
    parents[child] = parent;
    next_sibling[child] = first_child[parent];
    first_child[parent] = child;
  }

  // Visits root's descendants in pre-order without a stack: down first_child, across
  // next_sibling, back up through parents (the tree links are the traversal state). visit(n)
  // returns false to stop early. Returns the number of descendants visited.
  template <class Visit>
  std::int32_t for_each_descendant(NodeIndex root, Visit&& visit) const {
    std::int32_t visited = 0;
    NodeIndex n = first_child[root];
    while (n != kNoNode) {
      if (!visit(n)) break;
      ++visited;
      if (first_child[n] != kNoNode) {
        n = first_child[n];
        continue;
      }
      while (n != root && next_sibling[n] == kNoNode) n = parents[n];
      if (n == root) break;
      n = next_sibling[n];
    }
    return visited;
  }

  // The link that points at child in its parent's child list, found by walking at most
  // max_steps entries (0: no limit); nullptr if not found within the limit. steps counts the walk.
  NodeIndex* find_child_link(NodeIndex child, std::uint32_t max_steps, std::uint32_t& steps) {
    const NodeIndex p = parents[child];
    IBRRT_ASSERT(p != kNoNode);
    NodeIndex* link = &first_child[p];
    for (std::uint32_t walked = 1;; ++walked) {
      ++steps;
      if (*link == child) return link;
      if (*link == kNoNode || (max_steps > 0 && walked >= max_steps)) return nullptr;
      link = &next_sibling[*link];
    }
  }

  // Removes child from its parent's child list, given the link find_child_link returned.
  void unlink_child(NodeIndex child, NodeIndex* link) {
    *link = next_sibling[child];
    next_sibling[child] = kNoNode;
    parents[child] = kNoNode;
  }

  // Returns a node that is in no child list, no grid chain and has no children to the free list.
  void release(NodeIndex i) {
    IBRRT_ASSERT(alive(i) && parents[i] == kNoNode && first_child[i] == kNoNode);
    if (tree[i] < 2) --tree_live[tree[i]];
    tree[i] = kFreeTree;
    next_sibling[i] = kNoNode;
    hash_next[i] = free_head;
    free_head = i;
    --live;
  }
};

}  // namespace ibrrt::inline IBRRT_ABI::detail
