// Params::prefault_storage: init() writes every byte of the planner's storage once, before
// anything else, and changes nothing the planner computes. The twin of "init with the option"
// is "zero the storage by hand, then init without it": the two must leave the same bytes.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ibrrt/ibrrt.hpp"
#include "support/run_hash.hpp"
#include "support/scenes.hpp"

using namespace ibrrt;
using namespace ibrrt::test;

namespace {

constexpr auto kGarbage = std::byte{0xA5};
constexpr std::size_t kGuard = 64;  // bytes past bytes_required(), which init must not write

// Storage of `bytes` plus a guard, aligned, every byte set to `fill`.
struct Buffer {
  std::vector<std::byte> raw;
  std::byte* data = nullptr;
  Buffer(std::size_t bytes, std::byte fill) : raw(bytes + kGuard + kStorageAlignment, fill) {
    auto p = reinterpret_cast<std::uintptr_t>(raw.data());
    p = (p + kStorageAlignment - 1) / kStorageAlignment * kStorageAlignment;
    data = reinterpret_cast<std::byte*>(p);
  }
};

// Every node's bits, the best path and cost, and every iteration's work counters.
template <template <int> class P, int Dim>
std::uint64_t run_and_hash(const World<Dim>& world, const Vec<Dim>& start, const Vec<Dim>& goal,
                           Params params, std::byte fill, bool* solved) {
  const std::size_t bytes = P<Dim>::bytes_required(params);
  Buffer buf(bytes, fill);
  P<Dim> planner;
  REQUIRE(planner.init(params, world, start, goal, buf.data, bytes) == Status::ok);
  Fnv f;
  for (int i = 0; i < 12000; ++i) {
    const Status s = planner.step();
    REQUIRE((s == Status::ok || s == Status::node_budget_reached));
    f.value(planner.last_iteration());
  }
  hash_result<Dim>(f, planner);
  *solved = planner.has_solution();
  return f.h;
}

template <template <int> class P, int Dim>
void check_same_planner(const World<Dim>& world, const Vec<Dim>& start, const Vec<Dim>& goal,
                        Params params) {
  CAPTURE(static_cast<int>(P<Dim>::kKind));
  CAPTURE(Dim);
  params.max_nodes = 12000;
  params.prefault_storage = false;
  bool solved_zero = false, solved_pre = false, solved_garbage = false;
  const std::uint64_t zeroed =
      run_and_hash<P, Dim>(world, start, goal, params, std::byte{0}, &solved_zero);
  // The planner reads no byte it has not written: garbage left in the storage changes nothing.
  const std::uint64_t garbage =
      run_and_hash<P, Dim>(world, start, goal, params, kGarbage, &solved_garbage);
  params.prefault_storage = true;
  const std::uint64_t prefaulted =
      run_and_hash<P, Dim>(world, start, goal, params, kGarbage, &solved_pre);
  CHECK(zeroed == prefaulted);
  CHECK(zeroed == garbage);
  // A run that plans nothing would hash equal whatever init did to the pool.
  CHECK(solved_zero);
  CHECK(solved_pre);
}

// Init with the option leaves exactly the bytes that zeroing by hand and init without it
// leave, and writes nothing past bytes_required().
template <template <int> class P, int Dim>
void check_bytes(const World<Dim>& world, const Vec<Dim>& start, const Vec<Dim>& goal,
                 Params params) {
  params.max_nodes = 5000;
  const std::size_t bytes = P<Dim>::bytes_required(params);

  Buffer twin(bytes, std::byte{0});
  std::fill(twin.data + bytes, twin.data + bytes + kGuard, kGarbage);
  params.prefault_storage = false;
  P<Dim> a;
  REQUIRE(a.init(params, world, start, goal, twin.data, bytes) == Status::ok);

  Buffer pre(bytes, kGarbage);
  params.prefault_storage = true;
  P<Dim> b;
  REQUIRE(b.init(params, world, start, goal, pre.data, bytes) == Status::ok);
  CHECK(std::equal(twin.data, twin.data + bytes + kGuard, pre.data));
  CHECK(std::count(pre.data, pre.data + bytes, kGarbage) == 0);
  CHECK(std::count(pre.data + bytes, pre.data + bytes + kGuard, kGarbage) ==
        static_cast<std::ptrdiff_t>(kGuard));

  // The flag is respected: without it, init writes only what it lays out (the roots, the
  // grid's cells), so most of the node pool still holds the garbage.
  Buffer lazy(bytes, kGarbage);
  params.prefault_storage = false;
  P<Dim> c;
  REQUIRE(c.init(params, world, start, goal, lazy.data, bytes) == Status::ok);
  const auto untouched = std::count(lazy.data, lazy.data + bytes, kGarbage);
  CHECK(untouched > static_cast<std::ptrdiff_t>(bytes / 2));
}

}  // namespace

TEST_CASE("prefault_storage: off by default, and bounded_params() keeps it off") {
  CHECK_FALSE(Params{}.prefault_storage);
  CHECK_FALSE(bounded_params(Params{}).prefault_storage);
  CHECK_FALSE(tuned_params(Params{}).prefault_storage);
}

TEST_CASE("prefault_storage: init writes every byte of the storage and none past it") {
  Query2 q2;
  const auto& w2 = cluttered_a(q2);
  check_bytes<IbRrtStar, 2>(w2, q2.start, q2.goal, Params{});
  check_bytes<RrtStar, 2>(w2, q2.start, q2.goal, bounded_params(Params{}));
  Query3 q3;
  const auto& w3 = walls_3d(q3);
  check_bytes<BRrtStar, 3>(w3, q3.start, q3.goal, Params{});
  check_bytes<BiRrt, 3>(w3, q3.start, q3.goal, bounded_params(Params{}));
}

TEST_CASE("prefault_storage: a refused init writes nothing") {
  Query2 q2;
  const auto& w2 = cluttered_a(q2);
  Params params;
  params.max_nodes = 5000;
  params.prefault_storage = true;
  const std::size_t bytes = IbRrtStar<2>::bytes_required(params);
  IbRrtStar<2> planner;
  // Too small: the check comes before the pass, which would otherwise write past the buffer.
  Buffer small(bytes, kGarbage);
  CHECK(planner.init(params, w2, q2.start, q2.goal, small.data, bytes - 1) ==
        Status::storage_too_small);
  CHECK(std::count(small.raw.begin(), small.raw.end(), kGarbage) ==
        static_cast<std::ptrdiff_t>(small.raw.size()));
  // Invalid params and an invalid start: nothing written either.
  Params bad = params;
  bad.max_neighbours = 0;
  Buffer b2(bytes, kGarbage);
  CHECK(planner.init(bad, w2, q2.start, q2.goal, b2.data, bytes) == Status::invalid_argument);
  CHECK(planner.init(params, w2, v<2>(1e9, 1e9), q2.goal, b2.data, bytes) == Status::invalid_start);
  CHECK(std::count(b2.raw.begin(), b2.raw.end(), kGarbage) ==
        static_cast<std::ptrdiff_t>(b2.raw.size()));
}

TEST_CASE("prefault_storage: the same tree, path and work, every planner, both modes") {
  Query2 q2;
  const auto& w2 = cluttered_a(q2);
  Query3 q3;
  const auto& w3 = walls_3d(q3);
  for (const Params& base : {Params{}, bounded_params(Params{})}) {
    CAPTURE(base.bounded());
    check_same_planner<RrtStar, 2>(w2, q2.start, q2.goal, base);
    check_same_planner<BRrtStar, 2>(w2, q2.start, q2.goal, base);
    check_same_planner<IbRrtStar, 2>(w2, q2.start, q2.goal, base);
    check_same_planner<IbRrtStar, 3>(w3, q3.start, q3.goal, base);
    check_same_planner<BiRrt, 3>(w3, q3.start, q3.goal, base);
  }
}
