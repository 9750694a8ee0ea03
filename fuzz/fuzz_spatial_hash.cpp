// ibrrt fuzz — the grid spatial hash (detail/spatial_hash.hpp) against its brute-force twin, a
// linear scan over the same node pool.
//
// The input picks the bounds (2^-12 to 2^12 units; or axes from 2^-30 to 2^30 units each, for
// extreme aspect ratios), the minimum cell side and the
// cell capacity, then a sequence of operations: insert a node (anywhere in the closed bounds,
// on a face, or on top of an earlier node; either tree), a ball query, a nearest query for a tree
// mask, and the bounded-mode variants of both. Exact queries must return exactly what the scan
// returns (the same |p - x|^2 in the same arithmetic, ties to the lower index); bounded ones a
// subset of the ball, and a nearest candidate of the right tree at its true distance. Nodes and
// query points stay in the bounds, as every planner's do (samples, steered and extended points
// are all in bounds).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "fuzz_input.hpp"
#include "fuzz_world_input.hpp"
#include "ibrrt/detail/node_pool.hpp"
#include "ibrrt/detail/spatial_hash.hpp"

namespace {

using namespace ibrrt;
using fuzz::Input;

constexpr std::int32_t kMaxNodes = 512;
constexpr std::int32_t kMaxCells = 4096;

template <int Dim>
struct Fixture {
  Scalar positions[kMaxNodes * Dim];
  Scalar costs[kMaxNodes];
  NodeIndex parents[kMaxNodes], first_child[kMaxNodes], next_sibling[kMaxNodes];
  NodeIndex hash_next[kMaxNodes];
  std::uint8_t tree[kMaxNodes];
  NodeIndex heads[kMaxCells];
  detail::NodePool<Dim> pool;
  detail::SpatialHash<Dim> hash;
};

// The ball predicate exactly as for_each_in_ball computes it.
template <int Dim>
Scalar ball_d2(const detail::NodePool<Dim>& pool, NodeIndex n, const Vec<Dim>& x) {
  const Scalar* p = pool.positions + Dim * n;
  Scalar d2 = 0;
  for (int i = 0; i < Dim; ++i) d2 += (p[i] - x[i]) * (p[i] - x[i]);
  return d2;
}

// The nearest predicate exactly as nearest() computes it.
template <int Dim>
Scalar nearest_d2(const detail::NodePool<Dim>& pool, NodeIndex n, const Vec<Dim>& x) {
  return (pool.position(n) - x).squaredNorm();
}

template <int Dim>
void check_structure(const Fixture<Dim>& f) {
  std::int32_t total = 0;
  for (std::int32_t c = 0; c < f.hash.cell_count(); ++c) {
    for (NodeIndex n = f.hash.head(c); n != kNoNode; n = f.pool.hash_next[n]) {
      FUZZ_CHECK(n >= 0 && n < f.pool.size, "chain entry %d", n);
      FUZZ_CHECK(f.hash.cell_of(f.pool.position(n)) == c, "node %d chained in cell %d", n, c);
      FUZZ_CHECK(++total <= f.pool.size, "chain cycle");
    }
  }
  FUZZ_CHECK(total == f.pool.size, "%d of %d nodes chained", total, f.pool.size);
}

template <int Dim>
void run(Input& in) {
  static Fixture<Dim> f;
  const bool elongated = in.byte() % 8 == 0;  // axes of very different lengths, up to 2^60
  const float scale = in.power_of_two(-12, 12);
  Aabb<Dim> bounds;
  bounds.lo = fuzz::uniform_vec<Dim>(in, -4, 4) * scale;
  bounds.hi = bounds.lo + fuzz::uniform_vec<Dim>(in, 0.001f, 2) * scale;
  if (elongated) {
    for (int i = 0; i < Dim; ++i) bounds.hi[i] = bounds.lo[i] + in.power_of_two(-30, 30);
  }
  for (int i = 0; i < Dim; ++i) {
    if (!(bounds.lo[i] < bounds.hi[i])) return;  // the World rejects such bounds
  }
  const Scalar extent = (bounds.hi - bounds.lo).maxCoeff();
  Scalar min_cell = 0;
  switch (in.byte() % 4) {
    case 0:
      min_cell = 0;
      break;
    case 1:
      min_cell = in.uniform(0, 1) * extent;
      break;
    case 2:
      min_cell = in.uniform(0, 0.01f) * extent;
      break;
    default:
      min_cell = in.power_of_two(-20, 4) * extent;
      break;
  }
  const std::int32_t cell_cap = in.flag() ? in.range(1, 64) : in.range(1, kMaxCells);
  const std::int32_t capacity = in.range(1, kMaxNodes);
  f.pool = detail::NodePool<Dim>{f.positions,   f.costs,        f.parents,
                                 f.first_child, f.next_sibling, f.hash_next,
                                 f.tree,        capacity,       0};
  f.hash.init(bounds, min_cell, f.heads, cell_cap);
  FUZZ_CHECK(f.hash.cell_count() >= 1 && f.hash.cell_count() <= cell_cap, "%d cells, cap %d",
             f.hash.cell_count(), cell_cap);
  FUZZ_CHECK(f.hash.cell_size() >= min_cell, "cell side %g below the minimum %g",
             static_cast<double>(f.hash.cell_size()), static_cast<double>(min_cell));
  for (int i = 0; i < Dim; ++i) {
    // The grid covers the bounds: dims * side >= extent.
    FUZZ_CHECK(static_cast<double>(f.hash.dims()[i]) * static_cast<double>(f.hash.cell_size()) >=
                   static_cast<double>(bounds.hi[i] - bounds.lo[i]) * (1 - 1e-6),
               "axis %d: %d cells of %g do not cover %g", i, f.hash.dims()[i],
               static_cast<double>(f.hash.cell_size()),
               static_cast<double>(bounds.hi[i] - bounds.lo[i]));
  }

  if (std::getenv("IBRRT_FUZZ_VERBOSE") != nullptr) {
    std::fprintf(stderr, "%dD bounds", Dim);
    for (int i = 0; i < Dim; ++i) {
      std::fprintf(stderr, " [%.9g, %.9g]", static_cast<double>(bounds.lo[i]),
                   static_cast<double>(bounds.hi[i]));
    }
    std::fprintf(stderr, ", min cell %.9g, cell cap %d: %d cells of %.9g (",
                 static_cast<double>(min_cell), cell_cap, f.hash.cell_count(),
                 static_cast<double>(f.hash.cell_size()));
    for (int i = 0; i < Dim; ++i) std::fprintf(stderr, "%s%d", i ? " x " : "", f.hash.dims()[i]);
    std::fprintf(stderr, ")\n");
  }
  std::vector<NodeIndex> got, want;
  for (int op = 0; op < 400 && !in.empty(); ++op) {
    const int kind = in.byte() % 6;
    if (kind <= 1) {  // insert
      if (f.pool.full()) continue;
      Vec<Dim> x = fuzz::point_in<Dim>(in, bounds);
      if (f.pool.size > 0 && in.byte() % 8 == 0) {
        x = f.pool.position(static_cast<NodeIndex>(in.range(0, f.pool.size - 1)));
      }
      f.hash.insert(f.pool, f.pool.allocate(x, 0, static_cast<std::uint8_t>(in.byte() & 1u)));
      continue;
    }
    const Vec<Dim> x = fuzz::point_in<Dim>(in, bounds);
    if (kind == 2 || kind == 4) {  // ball
      Scalar r = 0;
      switch (in.byte() % 4) {
        case 0:
          r = 0;
          break;
        case 1:
          r = in.uniform(0, 0.1f) * extent;
          break;
        case 2:
          r = in.uniform(0, 2) * extent;
          break;
        default:  // exactly the distance to an existing node: the closed-ball edge
          r = f.pool.size > 0
                  ? std::sqrt(ball_d2<Dim>(f.pool,
                                           static_cast<NodeIndex>(in.range(0, f.pool.size - 1)), x))
                  : 0;
          break;
      }
      const std::uint32_t cap = kind == 4 ? static_cast<std::uint32_t>(in.range(1, 64)) : 0;
      got.clear();
      std::uint32_t visited = 0;
      f.hash.for_each_in_ball(
          f.pool, x, r, visited,
          [&](NodeIndex n, Scalar d2) {
            FUZZ_CHECK(d2 == ball_d2<Dim>(f.pool, n, x), "node %d: d2 differs", n);
            got.push_back(n);
          },
          cap);
      want.clear();
      for (NodeIndex n = 0; n < f.pool.size; ++n) {
        if (ball_d2<Dim>(f.pool, n, x) <= r * r) want.push_back(n);
      }
      std::sort(got.begin(), got.end());
      FUZZ_CHECK(std::adjacent_find(got.begin(), got.end()) == got.end(), "a node twice");
      FUZZ_CHECK(visited >= got.size(), "visited %u < found %zu", visited, got.size());
      if (cap == 0 && got != want && std::getenv("IBRRT_FUZZ_VERBOSE") != nullptr) {
        std::fprintf(stderr, "ball at");
        for (int i = 0; i < Dim; ++i) std::fprintf(stderr, " %.9g", static_cast<double>(x[i]));
        std::fprintf(stderr, ", r %.9g; the scan's nodes:\n", static_cast<double>(r));
        for (const NodeIndex n : want) {
          std::fprintf(stderr, "  node %d at", n);
          for (int i = 0; i < Dim; ++i) {
            std::fprintf(stderr, " %.9g", static_cast<double>(f.pool.position(n)[i]));
          }
          std::fprintf(stderr, " (cell %d)\n", f.hash.cell_of(f.pool.position(n)));
        }
      }
      if (cap == 0) {
        FUZZ_CHECK(got == want, "ball r=%.9g: %zu found, the scan finds %zu",
                   static_cast<double>(r), got.size(), want.size());
      } else {
        FUZZ_CHECK(std::includes(want.begin(), want.end(), got.begin(), got.end()),
                   "bounded ball returned a node outside the ball");
        FUZZ_CHECK(visited <= cap, "visited %u > cap %u", visited, cap);
      }
      continue;
    }
    // nearest
    const unsigned mask = static_cast<unsigned>(in.range(1, 3));
    const std::uint32_t max_cells = kind == 5 ? static_cast<std::uint32_t>(in.range(0, 64)) : 0;
    const std::uint32_t max_visits = kind == 5 ? static_cast<std::uint32_t>(in.range(0, 64)) : 0;
    NodeIndex best[2];
    Scalar best_d2[2];
    std::uint32_t visited = 0;
    f.hash.nearest(f.pool, x, mask, best, best_d2, visited, max_cells, max_visits);
    for (unsigned t = 0; t < 2; ++t) {
      if (!(mask & (1u << t))) continue;
      NodeIndex b = kNoNode;
      Scalar bd = kInfinity;
      for (NodeIndex n = 0; n < f.pool.size; ++n) {
        if (f.pool.tree[n] != t) continue;
        const Scalar d2 = nearest_d2<Dim>(f.pool, n, x);
        if (d2 < bd) {
          bd = d2;
          b = n;
        }
      }
      if (max_cells == 0 && max_visits == 0) {
        FUZZ_CHECK(best[t] == b && (b == kNoNode || best_d2[t] == bd),
                   "nearest of tree %u: %d (d2 %.9g), the scan finds %d (d2 %.9g)", t, best[t],
                   static_cast<double>(best_d2[t]), b, static_cast<double>(bd));
      } else if (best[t] != kNoNode) {
        FUZZ_CHECK(best[t] >= 0 && best[t] < f.pool.size && f.pool.tree[best[t]] == t,
                   "bounded nearest: node %d of the wrong tree", best[t]);
        FUZZ_CHECK(best_d2[t] == nearest_d2<Dim>(f.pool, best[t], x) && best_d2[t] >= bd,
                   "bounded nearest: wrong distance");
      }
    }
  }
  check_structure<Dim>(f);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  if (in.flag()) {
    run<3>(in);
  } else {
    run<2>(in);
  }
  return 0;
}
