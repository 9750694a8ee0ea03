// Same seed, same tree, same path: a hash over every node's bits and the path. Two runs in one
// process must agree, and every run must agree with a hash recorded here, so that a change of a
// planner's behaviour (or of the float arithmetic a build produces) cannot pass unnoticed: it
// has to update the table below, knowingly.
//
// Regenerating the recorded hashes (after a change that is meant to change behaviour):
//   IBRRT_PRINT_HASHES=1 build/release/tests/test_determinism -tc='determinism: recorded*'
// prints the table's rows as they are now; paste them over kRecorded and say in the commit
// why the trees changed. Both presets (release -O2, asan-ubsan -O1) must print the same rows
// (they did when these were recorded): the project compiles with -ffp-contract=off, the near
// radius's log and roots are its own (detail/portable_math.hpp), and what else lib/ takes from
// libm is sqrt, which IEEE 754 rounds exactly, and pow, from the same libm in both builds.
#include <doctest/doctest.h>

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "ibrrt/ibrrt.hpp"
#include "support/run_hash.hpp"
#include "support/scenes.hpp"

using namespace ibrrt;
using namespace ibrrt::test;

namespace {

// The configurations hashed: the paper's planners (Params{}), the tuned defaults of `ibrrt plan`
// with a budget small enough that recycling and pruning act, and the bounded mode.
enum class Mode { paper, tuned, bounded };
constexpr const char* kModeName[] = {"paper", "tuned", "bounded"};

Params mode_params(Mode mode, std::uint64_t seed) {
  Params p;
  if (mode == Mode::tuned) {
    p = tuned_params(p);
    p.max_nodes = 2500;  // below the iteration count: the budget fills and recycling runs
  } else {
    if (mode == Mode::bounded) p = bounded_params(p);
    p.max_nodes = 8000;
  }
  p.seed = seed;
  return p;
}

// Iterations per run. BiRRT's first path through 2D-Cluttered (A) takes longer than the RRT*
// family's (near iteration 13,000), and its iterations are cheap.
template <template <int> class P>
constexpr std::int64_t kIterations = P<2>::kKind == PlannerKind::birrt ? 15000 : 5000;
// The seeds, 2D-Cluttered (A) and the 3D walls: ones with which every mode finds a path within
// kIterations (within 5000 iterations most seeds leave one of RRT* and B-RRT* without a path
// in 2D, and within 15,000 most leave BiRRT without one).
template <template <int> class P>
constexpr std::uint64_t kSeed2 = P<2>::kKind == PlannerKind::birrt ? 6 : 5;
constexpr std::uint64_t kSeed3 = 9;

struct Hashed {
  std::uint64_t hash = 0;
  bool solved = false;
};

// Runs kIterations<P> (fewer if a stop-policy budget fills) and hashes the whole tree (every slot:
// position bits, parent, cost bits, tree tag, liveness), the best path and the run's counters.
template <template <int> class P, int Dim>
Hashed run_and_hash(const World<Dim>& world, const Vec<Dim>& start, const Vec<Dim>& goal,
                    const Params& params) {
  Storage storage;
  const std::size_t need = P<Dim>::bytes_required(params);
  P<Dim> planner;
  REQUIRE(planner.init(params, world, start, goal, storage.aligned(need), need) == Status::ok);
  (void)solve(planner, kIterations<P>);
  Fnv f;
  hash_result<Dim>(f, planner);
  f.value(planner.iterations());
  f.value(planner.node_count());
  f.value(planner.first_solution_iteration());
  f.value(planner.first_solution_cost());
  return {f.h, planner.has_solution()};
}

struct Recorded {
  const char* planner;
  int dim;
  Mode mode;
  std::uint64_t hash;
};

// Recorded on 2026-12-21 (x86-64, GCC 12, release and asan-ubsan presets alike): 2D-Cluttered
// (A) with kSeed2<P> and the 3D walls with kSeed3 (tests/support/scenes.hpp), kIterations<P>
// iterations.
constexpr Recorded kRecorded[] = {
    {"rrt-star", 2, Mode::paper, 0xcef96c56aafbd909ULL},
    {"rrt-star", 3, Mode::paper, 0xaea937c5383cf21eULL},
    {"rrt-star", 2, Mode::tuned, 0xcc09c8d882cabf40ULL},
    {"rrt-star", 3, Mode::tuned, 0x4362ff105ae9ccb9ULL},
    {"rrt-star", 2, Mode::bounded, 0x910509de821dd9faULL},
    {"rrt-star", 3, Mode::bounded, 0x662dfcb8a502c0baULL},
    {"b-rrt-star", 2, Mode::paper, 0xd8031130a5649888ULL},
    {"b-rrt-star", 3, Mode::paper, 0x6139bdc133c45f90ULL},
    {"b-rrt-star", 2, Mode::tuned, 0x947509349a86d1b6ULL},
    {"b-rrt-star", 3, Mode::tuned, 0xbf113365ae5a1305ULL},
    {"b-rrt-star", 2, Mode::bounded, 0x93f4b5e2d97928e7ULL},
    {"b-rrt-star", 3, Mode::bounded, 0xba470164cb072234ULL},
    {"ib-rrt-star", 2, Mode::paper, 0x005eeb7f4ea48076ULL},
    {"ib-rrt-star", 3, Mode::paper, 0x8c92ef6ccc1c93e9ULL},
    {"ib-rrt-star", 2, Mode::tuned, 0xaebda3d43d72a2c0ULL},
    {"ib-rrt-star", 3, Mode::tuned, 0x68b3c6f8086d0f35ULL},
    {"ib-rrt-star", 2, Mode::bounded, 0x2acfd12206821506ULL},
    {"ib-rrt-star", 3, Mode::bounded, 0xbead04d7becaf883ULL},
    {"birrt", 2, Mode::paper, 0x7653697f46b90e25ULL},
    {"birrt", 3, Mode::paper, 0x1a169374161d2608ULL},
    {"birrt", 2, Mode::tuned, 0x44b9ea20694c0d9fULL},
    {"birrt", 3, Mode::tuned, 0xde290aab6db0f273ULL},
    {"birrt", 2, Mode::bounded, 0x942b8be24deb34dcULL},
    {"birrt", 3, Mode::bounded, 0xb05786a806ea7eb8ULL},
};

template <template <int> class P>
void check_recorded(const char* name) {
  const bool print = std::getenv("IBRRT_PRINT_HASHES") != nullptr;
  Query2 q2;
  const auto& w2 = cluttered_a(q2);
  Query3 q3;
  const auto& w3 = walls_3d(q3);
  for (const Mode mode : {Mode::paper, Mode::tuned, Mode::bounded}) {
    for (const int dim : {2, 3}) {
      const std::string planner = name, mode_name = kModeName[static_cast<int>(mode)];
      CAPTURE(planner);
      CAPTURE(dim);
      CAPTURE(mode_name);
      const Hashed got =
          dim == 2 ? run_and_hash<P, 2>(w2, q2.start, q2.goal, mode_params(mode, kSeed2<P>))
                   : run_and_hash<P, 3>(w3, q3.start, q3.goal, mode_params(mode, kSeed3));
      // A run without a path hashes only a tree: require the path, so the hash covers it.
      CHECK_MESSAGE(got.solved, "no path within the iterations");
      if (print) {
        std::printf("    {\"%s\", %d, Mode::%s, 0x%016" PRIx64 "ULL},\n", name, dim,
                    kModeName[static_cast<int>(mode)], got.hash);
      }
      const Recorded* want = nullptr;
      for (const Recorded& r : kRecorded) {
        if (std::strcmp(r.planner, name) == 0 && r.dim == dim && r.mode == mode) want = &r;
      }
      CHECK_MESSAGE(want != nullptr, "no recorded hash (see the top of this file)");
      if (want == nullptr) continue;
      CHECK_MESSAGE(got.hash == want->hash,
                    "the tree changed: if that is meant, regenerate kRecorded (top of this file)");
    }
  }
}

template <template <int> class P>
void check_deterministic() {
  Query2 q2;
  const auto& w2 = cluttered_a(q2);
  const Hashed a = run_and_hash<P, 2>(w2, q2.start, q2.goal, mode_params(Mode::paper, kSeed2<P>));
  const Hashed b = run_and_hash<P, 2>(w2, q2.start, q2.goal, mode_params(Mode::paper, kSeed2<P>));
  const Hashed c =
      run_and_hash<P, 2>(w2, q2.start, q2.goal, mode_params(Mode::paper, kSeed2<P> + 1));
  CHECK(a.solved);
  CHECK(a.hash == b.hash);
  CHECK(a.hash != c.hash);  // the seed matters (solved or not)
  Query3 q3;
  const auto& w3 = walls_3d(q3);
  const Hashed d = run_and_hash<P, 3>(w3, q3.start, q3.goal, mode_params(Mode::paper, kSeed3));
  const Hashed e = run_and_hash<P, 3>(w3, q3.start, q3.goal, mode_params(Mode::paper, kSeed3));
  CHECK(d.solved);
  CHECK(d.hash == e.hash);
}

}  // namespace

TEST_CASE("determinism: RRT*") { check_deterministic<RrtStar>(); }
TEST_CASE("determinism: B-RRT*") { check_deterministic<BRrtStar>(); }
TEST_CASE("determinism: IB-RRT*") { check_deterministic<IbRrtStar>(); }
TEST_CASE("determinism: BiRRT") { check_deterministic<BiRrt>(); }

TEST_CASE("determinism: recorded hashes, RRT*") { check_recorded<RrtStar>("rrt-star"); }
TEST_CASE("determinism: recorded hashes, B-RRT*") { check_recorded<BRrtStar>("b-rrt-star"); }
TEST_CASE("determinism: recorded hashes, IB-RRT*") { check_recorded<IbRrtStar>("ib-rrt-star"); }
TEST_CASE("determinism: recorded hashes, BiRRT") { check_recorded<BiRrt>("birrt"); }
