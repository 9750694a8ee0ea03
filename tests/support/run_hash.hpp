// Test support: a fingerprint of a planner's result, for the tests that compare runs (same seed
// twice, a hash recorded in the test, prefaulted storage against zeroed storage).
#pragma once

#include <doctest/doctest.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ibrrt/ibrrt.hpp"

namespace ibrrt::test {

// FNV-1a over raw bytes.
struct Fnv {
  std::uint64_t h = 1469598103934665603ULL;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ULL;
  }
  template <class T>
  void value(const T& v) {
    bytes(&v, sizeof(v));
  }
};

// Every node (liveness; for a live node its position bits, parent, cost bits and tree tag), the
// best path (its point count and points) and the best cost.
template <int Dim, class Planner>
void hash_result(Fnv& f, const Planner& planner) {
  const TreeView<Dim> view = planner.tree_view();
  f.value(view.size());
  for (NodeIndex i = 0; i < view.size(); ++i) {
    const bool alive = view.alive(i);
    f.value(alive);
    if (!alive) continue;
    const Vec<Dim> p = view.position(i);
    f.bytes(p.data(), sizeof(Scalar) * Dim);
    f.value(view.parent(i));
    f.value(view.cost(i));
    f.value(view.tree(i));
  }
  std::vector<Vec<Dim>> path(static_cast<std::size_t>(planner.best_path_size()));
  std::int32_t n = 0;
  if (!path.empty()) {
    REQUIRE(planner.best_path(path.data(), static_cast<std::int32_t>(path.size()), &n) ==
            Status::ok);
  }
  f.value(n);
  for (const auto& p : path) f.bytes(p.data(), sizeof(Scalar) * Dim);
  f.value(planner.best_cost());
}

}  // namespace ibrrt::test
