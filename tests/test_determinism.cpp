// Same seed, same tree, same path: a hash over every node's bits and the path.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "ibrrt/ibrrt.hpp"
#include "scenes.hpp"

using namespace ibrrt;
using namespace ibrrt::test;

namespace {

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

template <template <int> class P, int Dim>
std::uint64_t run_and_hash(const World<Dim>& world, const Vec<Dim>& start, const Vec<Dim>& goal,
                           std::uint64_t seed) {
  Params params;
  params.seed = seed;
  params.max_nodes = 8000;
  std::vector<std::byte> buf(P<Dim>::bytes_required(params) + kStorageAlignment);
  auto addr = reinterpret_cast<std::uintptr_t>(buf.data());
  void* storage = reinterpret_cast<void*>((addr + 15) / 16 * 16);
  P<Dim> planner;
  REQUIRE(planner.init(params, world, start, goal, storage, P<Dim>::bytes_required(params)) ==
          Status::ok);
  (void)solve(planner, 5000);
  Fnv f;
  const TreeView<Dim> view = planner.tree_view();
  for (NodeIndex i = 0; i < view.size(); ++i) {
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
  for (const auto& p : path) f.bytes(p.data(), sizeof(Scalar) * Dim);
  f.value(planner.best_cost());
  return f.h;
}

template <template <int> class P>
void check_deterministic() {
  Query2 q2;
  const auto& w2 = cluttered_a(q2);
  CHECK(run_and_hash<P, 2>(w2, q2.start, q2.goal, 5) ==
        run_and_hash<P, 2>(w2, q2.start, q2.goal, 5));
  CHECK(run_and_hash<P, 2>(w2, q2.start, q2.goal, 5) !=
        run_and_hash<P, 2>(w2, q2.start, q2.goal, 6));
  Query3 q3;
  const auto& w3 = walls_3d(q3);
  CHECK(run_and_hash<P, 3>(w3, q3.start, q3.goal, 9) ==
        run_and_hash<P, 3>(w3, q3.start, q3.goal, 9));
}

}  // namespace

TEST_CASE("determinism: RRT*") { check_deterministic<RrtStar>(); }
TEST_CASE("determinism: B-RRT*") { check_deterministic<BRrtStar>(); }
TEST_CASE("determinism: IB-RRT*") { check_deterministic<IbRrtStar>(); }
