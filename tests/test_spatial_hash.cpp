// The grid spatial hash against its brute-force twin: a linear scan over the same points.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "ibrrt/detail/node_pool.hpp"
#include "ibrrt/detail/rng.hpp"
#include "ibrrt/detail/spatial_hash.hpp"

using namespace ibrrt;

namespace {

template <int Dim>
struct Fixture {
  std::vector<Scalar> positions, costs;
  std::vector<NodeIndex> parents, first_child, next_sibling, hash_next, heads;
  std::vector<std::uint8_t> tree;
  detail::NodePool<Dim> pool;
  detail::SpatialHash<Dim> hash;
  Aabb<Dim> bounds;

  Fixture(std::int32_t capacity, Scalar cell, std::int32_t cell_cap) {
    positions.resize(static_cast<std::size_t>(capacity) * Dim);
    costs.resize(static_cast<std::size_t>(capacity));
    parents = first_child = next_sibling = hash_next =
        std::vector<NodeIndex>(static_cast<std::size_t>(capacity));
    tree.resize(static_cast<std::size_t>(capacity));
    heads.resize(static_cast<std::size_t>(cell_cap));
    pool = detail::NodePool<Dim>{positions.data(),
                                 costs.data(),
                                 parents.data(),
                                 first_child.data(),
                                 next_sibling.data(),
                                 hash_next.data(),
                                 tree.data(),
                                 capacity,
                                 0};
    bounds.lo = Vec<Dim>::Constant(-50);
    bounds.hi = Vec<Dim>::Constant(50);
    bounds.hi[0] = 150;  // not a cube
    hash.init(bounds, cell, heads.data(), cell_cap);
  }

  void add(const Vec<Dim>& x, std::uint8_t t) { hash.insert(pool, pool.allocate(x, 0, t)); }
};

template <int Dim>
Vec<Dim> random_point(detail::Pcg32& rng, const Aabb<Dim>& b) {
  Vec<Dim> x;
  for (int i = 0; i < Dim; ++i) x[i] = rng.uniform(b.lo[i], b.hi[i]);
  return x;
}

template <int Dim>
void check_against_linear_scan(std::int32_t n, Scalar cell, std::int32_t cell_cap,
                               std::uint64_t seed) {
  Fixture<Dim> f(n, cell, cell_cap);
  detail::Pcg32 rng(seed, 1);
  CHECK(f.hash.cell_count() <= cell_cap);
  for (std::int32_t i = 0; i < n; ++i) {
    Vec<Dim> x = random_point<Dim>(rng, f.bounds);
    if (i % 7 == 0) x[0] = f.bounds.hi[0];        // points on the boundary
    if (i % 11 == 0) x = f.pool.position(i / 2);  // duplicates
    f.add(x, static_cast<std::uint8_t>(rng.next_u32() & 1u));
  }
  for (int q = 0; q < 300; ++q) {
    const Vec<Dim> x = random_point<Dim>(rng, f.bounds);
    const Scalar r = rng.uniform(0, 40);
    std::vector<NodeIndex> got, want;
    std::uint32_t visited = 0;
    f.hash.for_each_in_ball(f.pool, x, r, visited,
                            [&](NodeIndex id, Scalar) { got.push_back(id); });
    for (NodeIndex id = 0; id < f.pool.size; ++id) {
      if ((f.pool.position(id) - x).squaredNorm() <= r * r) want.push_back(id);
    }
    std::sort(got.begin(), got.end());
    REQUIRE(got == want);
    CHECK(visited >= got.size());

    // The shrinking walk (the planners' K nearest): a max-heap of K by (d2, id), the bound its
    // top once full. The K kept must be the K smallest (d2, id) of the ball, and the walk no
    // longer than the full one.
    for (const std::size_t k : {std::size_t{1}, std::size_t{5}, std::size_t{40}}) {
      std::vector<std::pair<Scalar, NodeIndex>> heap, all;
      std::uint32_t shrunk = 0;
      f.hash.for_each_in_ball(
          f.pool, x, r, shrunk,
          [&](NodeIndex id, Scalar d2) {
            const std::pair<Scalar, NodeIndex> e{d2, id};
            if (heap.size() < k) {
              heap.push_back(e);
              std::push_heap(heap.begin(), heap.end());
            } else if (e < heap.front()) {
              std::pop_heap(heap.begin(), heap.end());
              heap.back() = e;
              std::push_heap(heap.begin(), heap.end());
            }
          },
          [&] { return heap.size() < k ? kInfinity : heap.front().first; });
      for (NodeIndex id : want) {
        Scalar d2 = 0;  // summed as the hash sums it, so that ties and values agree exactly
        for (int i = 0; i < Dim; ++i) {
          d2 += (f.pool.position(id)[i] - x[i]) * (f.pool.position(id)[i] - x[i]);
        }
        all.emplace_back(d2, id);
      }
      std::sort(all.begin(), all.end());
      if (all.size() > k) all.resize(k);
      std::sort(heap.begin(), heap.end());
      REQUIRE(heap == all);
      CHECK(shrunk <= visited);
    }

    for (unsigned mask = 1; mask <= 3; ++mask) {
      NodeIndex best[2];
      Scalar d2[2];
      std::uint32_t nv = 0;
      f.hash.nearest(f.pool, x, mask, best, d2, nv);
      for (unsigned t = 0; t < 2; ++t) {
        if (!(mask & (1u << t))) continue;
        NodeIndex bf = kNoNode;
        Scalar bd = kInfinity;
        for (NodeIndex id = 0; id < f.pool.size; ++id) {
          if (f.pool.tree[id] != t) continue;
          const Scalar d = (f.pool.position(id) - x).squaredNorm();
          if (d < bd) {
            bd = d;
            bf = id;
          }
        }
        REQUIRE(best[t] == bf);
        REQUIRE(d2[t] == bd);
      }
    }
  }
}

}  // namespace

TEST_CASE("near(x, r) returns exactly the nodes in the closed ball; nearest is exact") {
  SUBCASE("2D, cells about the radius") { check_against_linear_scan<2>(3000, 4, 2000, 1); }
  SUBCASE("2D, coarse grid (cell cap binds)") { check_against_linear_scan<2>(3000, 0.01f, 16, 2); }
  SUBCASE("2D, sparse") { check_against_linear_scan<2>(5, 1, 4000, 3); }
  SUBCASE("3D, cells about the radius") { check_against_linear_scan<3>(3000, 6, 4000, 4); }
  SUBCASE("3D, sparse") { check_against_linear_scan<3>(7, 2, 8000, 5); }
}

TEST_CASE("a query exactly at radius distance is inside (closed ball)") {
  Fixture<2> f(4, 1, 64);
  f.add(Vec<2>(3, 4), 0);
  std::uint32_t visited = 0;
  int hits = 0;
  f.hash.for_each_in_ball(f.pool, Vec<2>(0, 0), 5, visited, [&](NodeIndex, Scalar) { ++hits; });
  CHECK(hits == 1);
}

TEST_CASE("nearest on an empty tree reports none") {
  Fixture<3> f(4, 1, 64);
  f.add(Vec<3>(1, 1, 1), 0);
  NodeIndex best[2];
  Scalar d2[2];
  std::uint32_t nv = 0;
  f.hash.nearest(f.pool, Vec<3>(0, 0, 0), 3, best, d2, nv);
  CHECK(best[0] == 0);
  CHECK(best[1] == kNoNode);
}
