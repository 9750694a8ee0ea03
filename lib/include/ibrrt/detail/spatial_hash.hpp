// ibrrt — the grid spatial hash over the node pool.
//
// A dense uniform grid over the bounds; each cell heads a singly linked chain of nodes threaded
// through NodePool::hash_next. The cell size is chosen at init from the bounds and the budget
// (choose_cell_size): about the near radius the tree will have at its full budget, and never so
// small that the grid exceeds cell_capacity(max_nodes) cells.
//
// Cost bounds (c = cells overlapping the query's bounding cube, m = nodes in those cells):
//   for_each_in_ball(x, r): visits c <= (2 ceil(r / s) + 2)^Dim cells and exactly their m nodes.
//   nearest(x): Chebyshev rings around x's cell until the ring's distance exceeds the best found;
//     at worst every cell of the grid (a sparse tree far from x).
// Both are exact: the ball test is |p - x|^2 <= r^2 in Scalar arithmetic, the same predicate a
// brute-force scan uses; cell pruning is conservative (widened by a relative 1e-5).
//   remove(node) (pruning, recycling): walks node's cell chain up to node. The chain is singly
//     linked, so the predecessor is found by walking; a cell holds a few nodes (the grid is sized
//     so), and a doubly linked chain would cost 4 more bytes per node.
#pragma once

#include <cmath>
#include <cstdint>

#include "ibrrt/config.hpp"
#include "ibrrt/detail/node_pool.hpp"
#include "ibrrt/world.hpp"

namespace ibrrt::inline IBRRT_ABI::detail {

template <int Dim>
class SpatialHash {
 public:
  // Sets up a grid of cells of side >= min_cell_size over bounds, with at most cell_capacity
  // cells, using heads (cell_capacity entries).
  void init(const Aabb<Dim>& bounds, Scalar min_cell_size, NodeIndex* heads,
            std::int32_t cell_capacity) {
    lo_ = bounds.lo;
    heads_ = heads;
    const Vec<Dim> extent = bounds.hi - bounds.lo;
    Scalar s = min_cell_size;
    // The smallest side for which the grid fits: (prod extent / cap)^(1/Dim), then grow until
    // the rounded-up counts fit too.
    Scalar volume = 1;
    for (int i = 0; i < Dim; ++i) volume *= extent[i];
    const Scalar fit = std::pow(volume / static_cast<Scalar>(cell_capacity), Scalar(1) / Dim);
    if (!(s >= fit)) s = fit;
    for (;;) {
      // Counts are clamped before any integer conversion, so extreme aspect ratios cannot
      // overflow (found by fuzz/fuzz_planner). An axis that alone needs more than the capacity
      // clamps to capacity + 1, so the total exceeds it and the side keeps growing: a clamp to
      // the capacity itself would accept a grid that stops short of the bounds (found by
      // fuzz/fuzz_spatial_hash).
      std::int64_t total = 1;
      for (int i = 0; i < Dim; ++i) {
        const Scalar q = std::ceil(extent[i] / s);
        const auto cap = static_cast<Scalar>(cell_capacity);
        const auto n = q > cap ? std::int64_t{cell_capacity} + 1 : static_cast<std::int64_t>(q);
        dims_[i] = static_cast<std::int32_t>(n < 1 ? 1 : n);
        total *= dims_[i];
        if (total > cell_capacity) break;
      }
      if (total <= cell_capacity) {
        cell_count_ = static_cast<std::int32_t>(total);
        break;
      }
      s *= Scalar(1.0625);
    }
    cell_size_ = s;
    inv_cell_size_ = Scalar(1) / s;
    for (std::int32_t c = 0; c < cell_count_; ++c) heads_[c] = kNoNode;
  }

  Scalar cell_size() const { return cell_size_; }
  std::int32_t cell_count() const { return cell_count_; }
  const std::int32_t* dims() const { return dims_; }

  std::int32_t axis_cell(int axis, Scalar v) const {
    const Scalar f = std::floor((v - lo_[axis]) * inv_cell_size_);
    if (!(f >= 0)) return 0;  // also catches NaN
    const auto c = static_cast<std::int64_t>(f);
    return c >= dims_[axis] ? dims_[axis] - 1 : static_cast<std::int32_t>(c);
  }

  std::int32_t cell_of(const Vec<Dim>& x) const {
    std::int32_t c = 0;
    for (int i = Dim - 1; i >= 0; --i) c = c * dims_[i] + axis_cell(i, x[i]);
    return c;
  }

  void insert(NodePool<Dim>& pool, NodeIndex node) {
    const std::int32_t c = cell_of(pool.position(node));
    pool.hash_next[node] = heads_[c];
    heads_[c] = node;
  }

  // Unlinks node from its cell's chain. With max_visits > 0, gives up (false, nothing changed)
  // after walking that many entries without meeting it; steps counts the entries walked.
  bool remove(NodePool<Dim>& pool, NodeIndex node, std::uint32_t max_visits, std::uint32_t& steps) {
    NodeIndex* link = &heads_[cell_of(pool.position(node))];
    for (std::uint32_t walked = 0; *link != kNoNode; link = &pool.hash_next[*link]) {
      if (max_visits > 0 && walked == max_visits) return false;
      ++walked;
      ++steps;
      if (*link == node) {
        *link = pool.hash_next[node];
        pool.hash_next[node] = kNoNode;
        return true;
      }
    }
    IBRRT_ASSERT(false);  // every live node is in its cell's chain
    return false;
  }

  NodeIndex head(std::int32_t cell) const { return heads_[cell]; }

  // Calls visit(node, squared_distance) for every node with |p - x|^2 <= r^2.
  // Returns the number of cells visited; nodes_visited counts every chain entry walked.
  // With max_visits > 0 the walk stops after that many chain entries (bounded mode: the result
  // is then a subset of the ball, the entries of the cells nearest x first).
  //
  // Cells are visited in Chebyshev rings around x's cell, nearest first. bound2() may shrink
  // the ball as the walk goes: a caller keeping the K nearest returns the K-th squared distance
  // once it has K, and the walk skips every cell, and stops at the first ring, that lies wholly
  // beyond it (a node there could not displace one it keeps). Nodes are still offered whenever
  // d2 <= r^2; the caller filters against its own bound. The default never shrinks.
  template <class Visit, class Bound>
  std::uint32_t for_each_in_ball(const NodePool<Dim>& pool, const Vec<Dim>& x, Scalar r,
                                 std::uint32_t& nodes_visited, Visit&& visit, Bound&& bound2,
                                 std::uint32_t max_visits = 0) const {
    const Scalar r2 = r * r;
    const Scalar widened = r * Scalar(1.00001) + Scalar(1e-6) * cell_size_;
    const Scalar w2 = widened * widened;
    // A squared gap of a cell or ring is compared with the current bound widened alike, so
    // that rounding in the gap can only keep a cell, never skip one holding a candidate.
    auto limit2 = [&] {
      const Scalar b = bound2();
      if (!(b < r2)) return w2;
      const Scalar w = std::sqrt(b) * Scalar(1.00001) + Scalar(1e-6) * cell_size_;
      return w * w;
    };
    std::int32_t centre[3] = {0, 0, 0};
    std::int32_t max_ring = 0;
    for (int i = 0; i < Dim; ++i) {
      centre[i] = axis_cell(i, x[i]);
      // Rings beyond the cells the widened ball touches hold nothing to visit.
      const std::int32_t lo = axis_cell(i, x[i] - widened), hi = axis_cell(i, x[i] + widened);
      if (centre[i] - lo > max_ring) max_ring = centre[i] - lo;
      if (hi - centre[i] > max_ring) max_ring = hi - centre[i];
    }
    std::uint32_t cells = 0;
    std::uint32_t visited = 0;
    const std::uint32_t cap = max_visits > 0 ? max_visits : ~std::uint32_t{0};
    Scalar l2 = w2;
    // One cell: skipped if its nearest point lies beyond the (widened) bound, else its chain is
    // walked with the exact ball predicate.
    auto scan = [&](std::int32_t c, const std::int32_t* idx) {
      if (heads_[c] == kNoNode) return;  // (most cells of a young tree's ball)
      Scalar g2 = 0;
      for (int i = 0; i < Dim; ++i) {
        const Scalar g = axis_gap(i, idx[i], x[i]);
        g2 += g * g;
      }
      if (g2 > l2) return;
      ++cells;
      for (NodeIndex n = heads_[c]; n != kNoNode && visited < cap; n = pool.hash_next[n]) {
        ++visited;
        const Scalar* p = pool.positions + Dim * n;
        Scalar d2 = 0;
        for (int i = 0; i < Dim; ++i) d2 += (p[i] - x[i]) * (p[i] - x[i]);
        if (d2 <= r2) visit(n, d2);
      }
      l2 = limit2();
    };
    for (std::int32_t k = 0; k <= max_ring && visited < cap; ++k) {
      if (k > 0) {
        const Scalar gap = block_gap(centre, k - 1, x);
        if (gap * gap > l2) break;
      }
      for_each_ring_cell(centre, k, scan);
    }
    nodes_visited += visited;
    return cells;
  }
  template <class Visit>
  std::uint32_t for_each_in_ball(const NodePool<Dim>& pool, const Vec<Dim>& x, Scalar r,
                                 std::uint32_t& nodes_visited, Visit&& visit,
                                 std::uint32_t max_visits = 0) const {
    return for_each_in_ball(
        pool, x, r, nodes_visited, visit, [] { return kInfinity; }, max_visits);
  }

  // Exact nearest node of each tree selected by tree_mask (bit t for tree t, t in {0, 1}).
  // best[t] / best_d2[t] receive the node (kNoNode if the tree is empty) and squared distance;
  // ties go to the lower index. Returns cells visited; nodes_visited counts chain entries.
  // With max_cells / max_visits > 0 the search stops after that many cells / chain entries and
  // returns the nearest found so far (bounded mode: possibly none, possibly not the nearest).
  std::uint32_t nearest(const NodePool<Dim>& pool, const Vec<Dim>& x, unsigned tree_mask,
                        NodeIndex best[2], Scalar best_d2[2], std::uint32_t& nodes_visited,
                        std::uint32_t max_cells = 0, std::uint32_t max_visits = 0) const {
    best[0] = best[1] = kNoNode;
    best_d2[0] = best_d2[1] = kInfinity;
    std::int32_t centre[3] = {0, 0, 0};
    std::int32_t max_ring = 0;
    for (int i = 0; i < Dim; ++i) {
      centre[i] = axis_cell(i, x[i]);
      const std::int32_t reach =
          centre[i] > dims_[i] - 1 - centre[i] ? centre[i] : dims_[i] - 1 - centre[i];
      if (reach > max_ring) max_ring = reach;
    }
    std::uint32_t cells = 0;
    std::uint32_t visited = 0;
    const std::uint32_t cell_cap = max_cells > 0 ? max_cells : ~std::uint32_t{0};
    const std::uint32_t visit_cap = max_visits > 0 ? max_visits : ~std::uint32_t{0};
    auto scan_cell = [&](std::int32_t c, const std::int32_t*) {
      if (cells >= cell_cap) return;
      ++cells;
      for (NodeIndex n = heads_[c]; n != kNoNode && visited < visit_cap; n = pool.hash_next[n]) {
        ++visited;
        const unsigned t = pool.tree[n];
        if (t > 1 || !(tree_mask & (1u << t))) continue;
        const Scalar d2 = (pool.position(n) - x).squaredNorm();
        if (d2 < best_d2[t] || (d2 == best_d2[t] && n < best[t])) {
          best_d2[t] = d2;
          best[t] = n;
        }
      }
    };
    for (std::int32_t k = 0; k <= max_ring; ++k) {
      if (k > 0) {
        // Every point in ring k lies outside the block of cells centre +- (k - 1), so at least
        // this far from x; once that exceeds the best distance of every requested tree, stop.
        const Scalar gap = block_gap(centre, k - 1, x);
        bool done = true;
        for (unsigned t = 0; t < 2; ++t) {
          if (!(tree_mask & (1u << t))) continue;
          if (best[t] == kNoNode || gap * gap <= best_d2[t]) done = false;
        }
        if (done) break;
      }
      if (cells >= cell_cap || visited >= visit_cap) break;
      for_each_ring_cell(centre, k, scan_cell);
    }
    nodes_visited += visited;
    return cells;
  }

 private:
  // A lower bound on the distance from x to any point outside the block of cells centre +- m.
  // A face of the block on the grid's edge bounds nothing: no cell lies beyond it (what lies
  // beyond the bounds is clamped into the edge cells, which the block holds).
  Scalar block_gap(const std::int32_t centre[3], std::int32_t m, const Vec<Dim>& x) const {
    Scalar gap = kInfinity;
    for (int i = 0; i < Dim; ++i) {
      if (centre[i] - m > 0) {
        const Scalar blo = lo_[i] + static_cast<Scalar>(centre[i] - m) * cell_size_;
        const Scalar g = x[i] - blo;
        if (g < gap) gap = g > 0 ? g : Scalar(0);
      }
      if (centre[i] + m < dims_[i] - 1) {
        const Scalar bhi = lo_[i] + static_cast<Scalar>(centre[i] + m + 1) * cell_size_;
        const Scalar g = bhi - x[i];
        if (g < gap) gap = g > 0 ? g : Scalar(0);
      }
    }
    return gap;
  }

  // Distance along one axis from v to cell index c's slab (0 inside it).
  // The distance along one axis from v to cell c's slab. The first and last cells are open
  // towards the outside: axis_cell clamps into them whatever lies beyond the grid, and the
  // grid's far edge lo + dims * side can round to just short of the bounds (a node on the
  // upper face would otherwise be skipped by a radius-0 ball; found by fuzz/fuzz_spatial_hash).
  Scalar axis_gap(int axis, std::int32_t c, Scalar v) const {
    const Scalar clo = lo_[axis] + static_cast<Scalar>(c) * cell_size_;
    if (v < clo) return c == 0 ? Scalar(0) : clo - v;
    const Scalar chi = clo + cell_size_;
    return v > chi && c != dims_[axis] - 1 ? v - chi : Scalar(0);
  }

  // Visits every in-grid cell at Chebyshev distance exactly k from centre, once each:
  // f(cell index, cell coordinates).
  template <class F>
  void for_each_ring_cell(const std::int32_t centre[3], std::int32_t k, F&& f) const {
    if (k == 0) {
      std::int32_t c = 0;
      for (int i = Dim - 1; i >= 0; --i) c = c * dims_[i] + centre[i];
      f(c, centre);
      return;
    }
    // For each axis j and side, the face where coordinate j is centre[j] +- k; axes below j are
    // restricted to the open range (so edges and corners are visited by the lowest axis only).
    for (int j = 0; j < Dim; ++j) {
      for (int side = -1; side <= 1; side += 2) {
        const std::int32_t fixed = centre[j] + side * k;
        if (fixed < 0 || fixed >= dims_[j]) continue;
        std::int32_t lo[3], hi[3], idx[3];
        bool empty = false;
        for (int i = 0; i < Dim; ++i) {
          if (i == j) {
            lo[i] = hi[i] = fixed;
          } else {
            const std::int32_t reach = i < j ? k - 1 : k;
            lo[i] = centre[i] - reach < 0 ? 0 : centre[i] - reach;
            hi[i] = centre[i] + reach > dims_[i] - 1 ? dims_[i] - 1 : centre[i] + reach;
          }
          if (lo[i] > hi[i]) empty = true;
          idx[i] = lo[i];
        }
        if (empty) continue;
        for (;;) {
          std::int32_t c = 0;
          for (int i = Dim - 1; i >= 0; --i) c = c * dims_[i] + idx[i];
          f(c, idx);
          int a = 0;
          while (a < Dim && ++idx[a] > hi[a]) {
            idx[a] = lo[a];
            ++a;
          }
          if (a == Dim) break;
        }
      }
    }
  }

  Vec<Dim> lo_ = Vec<Dim>::Zero();
  NodeIndex* heads_ = nullptr;
  std::int32_t dims_[3] = {1, 1, 1};
  std::int32_t cell_count_ = 0;
  Scalar cell_size_ = 1;
  Scalar inv_cell_size_ = 1;
};

}  // namespace ibrrt::inline IBRRT_ABI::detail
