// The C API (ibrrt/ibrrt.h) against the C++ library it wraps: the same parameters, statuses,
// paths, costs, counters and bounds as a C++ twin built from the same input. tests/c_api/
// c_api_test.c tries every entry point from C, bad input included.
#include <doctest/doctest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "ibrrt/ibrrt.h"
#include "ibrrt/ibrrt.hpp"

using namespace ibrrt;

namespace {

struct alignas(16) Buffer {
  unsigned char bytes[1 << 20];
};
Buffer world_buffer;
Buffer planner_buffer;

// Every field of the two structs, compared.
void check_same(const ibrrt_params& c, const Params& p) {
#define IBRRT_SAME(f) CHECK_MESSAGE(c.f == p.f, #f);
#define IBRRT_SAME_SCALAR(f) CHECK_MESSAGE(c.f == static_cast<double>(p.f), #f);
  IBRRT_SAME(max_nodes)
  IBRRT_SAME_SCALAR(gamma)
  IBRRT_SAME(max_neighbours)
  IBRRT_SAME_SCALAR(max_edge_length)
  IBRRT_SAME_SCALAR(extend_step)
  IBRRT_SAME(seed)
  IBRRT_SAME(sample_attempts)
  CHECK(static_cast<int>(c.sampling) == static_cast<int>(p.sampling));
  IBRRT_SAME_SCALAR(path_bias)
  IBRRT_SAME_SCALAR(path_bias_radius)
  IBRRT_SAME(prune)
  IBRRT_SAME(prune_budget)
  CHECK(static_cast<int>(c.budget_policy) == static_cast<int>(p.budget_policy));
  IBRRT_SAME(recycle_candidates)
  IBRRT_SAME(max_near_cells)
  IBRRT_SAME(max_query_visits)
  IBRRT_SAME(max_nearest_cells)
  IBRRT_SAME(propagation_budget)
  IBRRT_SAME(max_unlink_steps)
  IBRRT_SAME(max_motion_checks)
  IBRRT_SAME(prefault_storage)
  IBRRT_SAME(extend_other_tree)
  IBRRT_SAME(path_opt)
  IBRRT_SAME(path_opt_checks)
  IBRRT_SAME(path_opt_vertices)
  IBRRT_SAME(max_path_points)
#undef IBRRT_SAME
#undef IBRRT_SAME_SCALAR
}

void check_same(const ibrrt_counters& c, const IterationCounters& k) {
  // The C struct mirrors the C++ one field for field (c_api.cpp asserts the count and size).
  static_assert(sizeof c == sizeof k);
  CHECK(std::memcmp(&c, &k, sizeof c) == 0);
  CHECK(c.samples == k.samples);
  CHECK(c.motion_checks == k.motion_checks);
  CHECK(c.path_opt_walk == k.path_opt_walk);
}

// The cluttered square of tests/test_misuse.cpp: [0, 10]^2, a wall across (1, 5) - (9, 5), a
// sphere, a capsule and a triangle; built twice, through C and in C++.
ibrrt_world* c_world() {
  ibrrt_world_def def = ibrrt_default_world_def();
  def.max_obstacles = 8;
  def.max_vertices = 8;
  def.hi[0] = 10;
  def.hi[1] = 10;
  ibrrt_world* w = nullptr;
  REQUIRE(ibrrt_world_init(&world_buffer, sizeof world_buffer, &def, &w) == IBRRT_OK);
  const double box_c[2] = {5, 5}, box_s[2] = {1, 6}, sphere_c[2] = {3, 2}, a[2] = {7, 7},
               b[2] = {7.5, 9}, tri[6] = {2.5, 7, 3.5, 7, 3, 8.5};
  REQUIRE(ibrrt_world_add_box(w, box_c, box_s) == IBRRT_OK);
  REQUIRE(ibrrt_world_add_sphere(w, sphere_c, 0.75) == IBRRT_OK);
  REQUIRE(ibrrt_world_add_capsule(w, a, b, 0.3) == IBRRT_OK);
  REQUIRE(ibrrt_world_add_polytope(w, tri, 3) == IBRRT_OK);
  REQUIRE(ibrrt_world_finalize(w) == IBRRT_OK);
  return w;
}

void cpp_world(StaticWorld<2, 8, 8>& w) {
  REQUIRE(w.init(Aabb<2>{Vec<2>(0, 0), Vec<2>(10, 10)}, Robot<2>::point()) == Status::ok);
  REQUIRE(w.add_box(Vec<2>(5, 5), Vec<2>(1, 6)) == Status::ok);
  REQUIRE(w.add_sphere(Vec<2>(3, 2), Scalar(0.75)) == Status::ok);
  REQUIRE(w.add_capsule(Vec<2>(7, 7), Vec<2>(Scalar(7.5), 9), Scalar(0.3)) == Status::ok);
  const Vec<2> tri[3] = {Vec<2>(Scalar(2.5), 7), Vec<2>(Scalar(3.5), 7), Vec<2>(3, Scalar(8.5))};
  REQUIRE(w.add_polytope(tri, 3) == Status::ok);
  REQUIRE(w.finalize() == Status::ok);
}

template <template <int> class P>
void same_run(ibrrt_planner_kind kind, const ibrrt_params& cp) {
  ibrrt_world* cw = c_world();
  static StaticWorld<2, 8, 8> world;
  cpp_world(world);
  Params params;
  params = Params{};
  // The C params as C++ ones, field by field (the C API's own conversion is what is tested).
  params.max_nodes = cp.max_nodes;
  params.max_neighbours = cp.max_neighbours;
  params.seed = cp.seed;
  params.sampling = static_cast<Sampling>(cp.sampling);
  params.prune = cp.prune;
  params.path_bias = static_cast<Scalar>(cp.path_bias);
  params.path_bias_radius = static_cast<Scalar>(cp.path_bias_radius);
  params.budget_policy = static_cast<BudgetPolicy>(cp.budget_policy);
  params.path_opt = cp.path_opt;
  params.extend_other_tree = cp.extend_other_tree;
  if (cp.max_near_cells > 0) params = bounded_params(params);
  check_same(cp, params);

  const double start[2] = {1, 5}, goal[2] = {9, 5};
  ibrrt_planner* cpl = nullptr;
  REQUIRE(ibrrt_planner_init(&planner_buffer, sizeof planner_buffer, kind, &cp, cw, start, goal,
                             &cpl) == IBRRT_OK);
  const std::size_t bytes = P<2>::bytes_required(params);
  std::vector<std::max_align_t> storage(bytes / sizeof(std::max_align_t) + 1);
  P<2> planner;
  REQUIRE(planner.init(params, world, Vec<2>(1, 5), Vec<2>(9, 5), storage.data(), bytes) ==
          Status::ok);

  ibrrt_counters bound{};
  REQUIRE(ibrrt_work_bound(kind, &cp, cw, &bound) == IBRRT_OK);
  check_same(bound, work_bound(P<2>::kKind, params, world));

  for (int i = 0; i < 600; ++i) {
    const ibrrt_status cs = ibrrt_planner_step(cpl);
    const Status s = planner.step();
    REQUIRE(static_cast<int>(cs) == static_cast<int>(s));
    ibrrt_counters counters{};
    REQUIRE(ibrrt_planner_last_iteration(cpl, &counters) == IBRRT_OK);
    check_same(counters, planner.last_iteration());
  }
  ibrrt_progress progress{};
  REQUIRE(ibrrt_planner_progress(cpl, &progress) == IBRRT_OK);
  CHECK(progress.iterations == planner.iterations());
  CHECK(progress.node_count == planner.node_count());
  CHECK(progress.has_solution == planner.has_solution());
  CHECK(progress.budget_reached == planner.budget_reached());
  CHECK(progress.first_solution_iteration == planner.first_solution_iteration());
  CHECK(progress.first_solution_cost == static_cast<double>(planner.first_solution_cost()));
  double cost = 0;
  REQUIRE(ibrrt_planner_best_cost(cpl, &cost) == IBRRT_OK);
  CHECK(cost == static_cast<double>(planner.best_cost()));
  REQUIRE(planner.has_solution());

  // The path, point for point: the C doubles are the C++ Scalars exactly.
  std::vector<Vec<2>> path(static_cast<std::size_t>(planner.best_path_size()));
  std::int32_t n = 0;
  REQUIRE(planner.best_path(path.data(), static_cast<std::int32_t>(path.size()), &n) == Status::ok);
  std::vector<double> points(2 * path.size() + 2, -1.0);
  std::int32_t cn = 0;
  REQUIRE(ibrrt_planner_best_path(cpl, points.data(), n + 1, &cn) == IBRRT_OK);
  REQUIRE(cn == n);
  for (std::int32_t i = 0; i < n; ++i) {
    CHECK(points[2 * static_cast<std::size_t>(i)] == static_cast<double>(path[i].x()));
    CHECK(points[2 * static_cast<std::size_t>(i) + 1] == static_cast<double>(path[i].y()));
  }
  CHECK(points[2 * static_cast<std::size_t>(n)] == -1.0);  // nothing past the path
  CHECK(ibrrt_planner_check_invariants(cpl, true) == IBRRT_OK);
  CHECK(ibrrt_planner_destroy(cpl) == IBRRT_OK);
  CHECK(ibrrt_world_destroy(cw) == IBRRT_OK);
}

ibrrt_params base_params() {
  ibrrt_params p = ibrrt_default_params();
  p.max_nodes = 1500;
  p.seed = 5;
  return p;
}

}  // namespace

TEST_CASE("C API: statuses are the C++ statuses, with the same names") {
  for (int s = 0; s <= static_cast<int>(Status::world_changed); ++s) {
    CHECK(std::strcmp(ibrrt_status_to_string(static_cast<ibrrt_status>(s)),
                      to_string(static_cast<Status>(s))) == 0);
  }
  CHECK(ibrrt_scalar_size() == sizeof(Scalar));
}

TEST_CASE("C API: default, bounded and tuned params are the C++ ones, field for field") {
  check_same(ibrrt_default_params(), Params{});
  check_same(ibrrt_bounded_params(ibrrt_default_params()), bounded_params(Params{}));
  check_same(ibrrt_tuned_params(ibrrt_default_params()), tuned_params(Params{}));
  check_same(ibrrt_tuned_params(ibrrt_bounded_params(ibrrt_default_params())),
             tuned_params(bounded_params(Params{})));
  // Fields the transformation leaves alone keep the caller's double exactly (no float round
  // trip), the ones it sets are its values.
  ibrrt_params p = ibrrt_default_params();
  p.gamma = 0.1;
  p.max_edge_length = 0.3;
  CHECK(ibrrt_bounded_params(p).gamma == 0.1);
  CHECK(ibrrt_tuned_params(p).max_edge_length == 0.3);
  CHECK(ibrrt_bounded_params(p).max_query_visits == 16 * 32);
}

TEST_CASE("C API: bytes_required is the header plus the C++ storage, for every kind and dim") {
  const ibrrt_params cp = base_params();
  Params p;
  p.max_nodes = cp.max_nodes;
  p.seed = cp.seed;
  const std::size_t head2 =
      ibrrt_planner_bytes_required(IBRRT_PLANNER_RRT_STAR, 2, &cp) - RrtStar<2>::bytes_required(p);
  CHECK(head2 > 0);
  CHECK(head2 % 16 == 0);
  CHECK(head2 < 4096);  // the planner object itself, in front of its storage
  CHECK(ibrrt_planner_bytes_required(IBRRT_PLANNER_IB_RRT_STAR, 3, &cp) >
        IbRrtStar<3>::bytes_required(p));
  CHECK(ibrrt_world_bytes_required(2, 8, 8) > World<2>::bytes_required(8, 8));
}

TEST_CASE("C API: every misalignment and a one-byte-short buffer are statuses") {
  ibrrt_world* cw = c_world();
  const ibrrt_params cp = base_params();
  const double start[2] = {1, 5}, goal[2] = {9, 5};
  for (int kind = IBRRT_PLANNER_RRT_STAR; kind <= IBRRT_PLANNER_BIRRT; ++kind) {
    const auto k = static_cast<ibrrt_planner_kind>(kind);
    const std::size_t need = ibrrt_planner_bytes_required(k, 2, &cp);
    ibrrt_planner* pl = nullptr;
    for (std::size_t off = 1; off < 16; ++off) {
      CHECK(ibrrt_planner_init(planner_buffer.bytes + off, need, k, &cp, cw, start, goal, &pl) ==
            IBRRT_STORAGE_MISALIGNED);
    }
    CHECK(ibrrt_planner_init(&planner_buffer, need - 1, k, &cp, cw, start, goal, &pl) ==
          IBRRT_STORAGE_TOO_SMALL);
    CHECK(pl == nullptr);
    CHECK(ibrrt_planner_init(&planner_buffer, need, k, &cp, cw, start, goal, &pl) == IBRRT_OK);
    CHECK(ibrrt_planner_destroy(pl) == IBRRT_OK);
  }
  for (int dim = 2; dim <= 3; ++dim) {
    ibrrt_world_def def = ibrrt_default_world_def();
    def.dim = dim;
    def.max_obstacles = 3;
    def.max_vertices = 5;
    const std::size_t need = ibrrt_world_bytes_required(dim, 3, 5);
    unsigned char* buf = planner_buffer.bytes;
    ibrrt_world* w = nullptr;
    for (std::size_t off = 1; off < 16; ++off) {
      CHECK(ibrrt_world_init(buf + off, need, &def, &w) == IBRRT_STORAGE_MISALIGNED);
    }
    CHECK(ibrrt_world_init(buf, need - 1, &def, &w) == IBRRT_STORAGE_TOO_SMALL);
    CHECK(ibrrt_world_init(buf, need, &def, &w) == IBRRT_OK);
    CHECK(ibrrt_world_destroy(w) == IBRRT_OK);
  }
  CHECK(ibrrt_world_destroy(cw) == IBRRT_OK);
}

TEST_CASE("C API: a run is the C++ planner's run, step for step (every planner)") {
  ibrrt_params p = base_params();
  SUBCASE("the paper's planners") {}
  SUBCASE("bounded") { p = ibrrt_bounded_params(p); }
  SUBCASE("tuned, path optimisation") {
    p = ibrrt_tuned_params(p);
    p.path_opt = true;
  }
  same_run<RrtStar>(IBRRT_PLANNER_RRT_STAR, p);
  same_run<BRrtStar>(IBRRT_PLANNER_B_RRT_STAR, p);
  same_run<IbRrtStar>(IBRRT_PLANNER_IB_RRT_STAR, p);
  same_run<BiRrt>(IBRRT_PLANNER_BIRRT, p);
}

TEST_CASE("C API: coordinates beyond the scalar's range are refused, not undefined") {
  ibrrt_world_def def = ibrrt_default_world_def();
  def.max_obstacles = 2;
  def.hi[0] = 1e300;  // an infinity in float: refused; fine in double
  ibrrt_world* w = nullptr;
  const ibrrt_status s = ibrrt_world_init(&world_buffer, sizeof world_buffer, &def, &w);
  CHECK(s == (sizeof(Scalar) == 4 ? IBRRT_INVALID_ARGUMENT : IBRRT_OK));
  def.hi[0] = 10;
  REQUIRE(ibrrt_world_init(&world_buffer, sizeof world_buffer, &def, &w) == IBRRT_OK);
  const double c[2] = {5, 0.5}, huge[2] = {-1e300, 1};
  CHECK(ibrrt_world_add_sphere(w, c, 1e300) ==
        (sizeof(Scalar) == 4 ? IBRRT_INVALID_ARGUMENT : IBRRT_OK));
  CHECK(ibrrt_world_add_box(w, huge, c) ==
        (sizeof(Scalar) == 4 ? IBRRT_INVALID_ARGUMENT : IBRRT_OK));
  CHECK(ibrrt_world_destroy(w) == IBRRT_OK);
}

namespace {

// A model of what the C API should answer, kept apart from the library: for each world slot its
// state and the list of what built it; for each planner slot whether it lives, its world and
// that list as it was at the planner's init.
enum class WorldState { none, open, final };
struct WorldModel {
  WorldState state = WorldState::none;
  std::vector<int> log;  // init variant, then obstacles and finalize
  int obstacles = 0;
};
struct PlannerModel {
  bool live = false;
  int world = 0;
  std::vector<int> snapshot;
};

struct alignas(16) SlotBuffer {
  unsigned char bytes[256 * 1024];
};
SlotBuffer world_slots[2];
SlotBuffer planner_slots[2];

}  // namespace

TEST_CASE("C API: random call sequences answer as a model of the rules says") {
  std::uint64_t state = 12345;
  auto next = [&state](std::uint32_t n) {
    state = state * 6364136223846793005u + 1442695040888963407u;
    return static_cast<std::uint32_t>(state >> 33) % n;
  };
  const double start[2] = {1, 5}, goal[2] = {9, 5};
  // Boxes clear of the start and goal: a wall across the straight line, two small ones.
  const double centers[3][2] = {{5, 5}, {5, 1.5}, {5, 8.5}};
  const double sizes[3][2] = {{1, 6}, {1, 1}, {1, 1}};
  int calls = 0, solved = 0, changed = 0;
  for (int run = 0; run < 40; ++run) {
    WorldModel worlds[2];
    PlannerModel planners[2];
    ibrrt_world* wh[2] = {nullptr, nullptr};
    ibrrt_planner* ph[2] = {nullptr, nullptr};
    // Handles as the buffers would give them (valid or not, the API must answer).
    for (int i = 0; i < 2; ++i) {
      wh[i] = reinterpret_cast<ibrrt_world*>(world_slots[i].bytes);
      ph[i] = reinterpret_cast<ibrrt_planner*>(planner_slots[i].bytes);
      std::memset(world_slots[i].bytes, 0, 4096);
      std::memset(planner_slots[i].bytes, 0, 4096);
    }
    auto current = [&](int p) {
      const WorldModel& w = worlds[planners[p].world];
      return w.state == WorldState::final && w.log == planners[p].snapshot;
    };
    for (int call = 0; call < 80; ++call, ++calls) {
      const int wi = static_cast<int>(next(2)), pi = static_cast<int>(next(2));
      WorldModel& w = worlds[wi];
      PlannerModel& p = planners[pi];
      const auto op = next(10);
      INFO("run ", run, " call ", call, " op ", op);
      if (op == 0) {  // world init: variant 0 or 1 (other bounds), 2 is refused (NaN bounds)
        const int variant = static_cast<int>(next(3));
        ibrrt_world_def def = ibrrt_default_world_def();
        def.max_obstacles = 3;
        def.hi[0] = 10;
        def.hi[1] = variant == 1 ? 12 : 10;
        if (variant == 2) def.lo[0] = std::numeric_limits<double>::quiet_NaN();
        ibrrt_world* got = nullptr;
        const ibrrt_status s =
            ibrrt_world_init(world_slots[wi].bytes, sizeof world_slots[wi], &def, &got);
        if (variant == 2) {
          CHECK(s == IBRRT_INVALID_ARGUMENT);
          w = WorldModel{};
        } else {
          CHECK(s == IBRRT_OK);
          CHECK(got == wh[wi]);
          w = WorldModel{WorldState::open, {variant}, 0};
        }
      } else if (op == 1) {  // add a box
        const int b = static_cast<int>(next(3));
        const ibrrt_status s = ibrrt_world_add_box(wh[wi], centers[b], sizes[b]);
        if (w.state == WorldState::none) {
          CHECK(s == IBRRT_INVALID_HANDLE);
        } else if (w.state == WorldState::final) {
          CHECK(s == IBRRT_WORLD_NOT_FINALIZED);
        } else if (w.obstacles == 3) {
          CHECK(s == IBRRT_CAPACITY_EXCEEDED);
        } else {
          CHECK(s == IBRRT_OK);
          w.log.push_back(10 + b);
          ++w.obstacles;
        }
      } else if (op == 2) {  // finalize (again: ok, no change)
        const ibrrt_status s = ibrrt_world_finalize(wh[wi]);
        CHECK(s == (w.state == WorldState::none ? IBRRT_INVALID_HANDLE : IBRRT_OK));
        if (w.state == WorldState::open) {
          w.state = WorldState::final;
          w.log.push_back(99);
        }
      } else if (op == 3 && next(3) == 0) {  // destroy, now and then
        CHECK(ibrrt_world_destroy(wh[wi]) ==
              (w.state == WorldState::none ? IBRRT_INVALID_HANDLE : IBRRT_OK));
        w = WorldModel{};
      } else if (op == 4) {  // planner init (kind at random, the world's buffer checked first)
        ibrrt_params params = ibrrt_default_params();
        params.max_nodes = 400;
        params.seed = next(1000) + 1;
        if (next(2) == 0) params = ibrrt_tuned_params(params);
        const auto kind = static_cast<ibrrt_planner_kind>(next(4));
        ibrrt_planner* got = nullptr;
        const ibrrt_status s = ibrrt_planner_init(planner_slots[pi].bytes, sizeof planner_slots[pi],
                                                  kind, &params, wh[wi], start, goal, &got);
        if (w.state == WorldState::none) {
          CHECK(s == IBRRT_INVALID_HANDLE);  // refused before the buffer: the planner stays
        } else if (w.state == WorldState::open) {
          CHECK(s == IBRRT_WORLD_NOT_FINALIZED);
          p = PlannerModel{};
        } else {
          CHECK(s == IBRRT_OK);
          p = PlannerModel{true, wi, w.log};
        }
      } else if (op == 5) {  // reinit on a world of the same dimension
        ibrrt_params params = ibrrt_default_params();
        params.max_nodes = 400;
        const ibrrt_status s = ibrrt_planner_reinit(ph[pi], &params, wh[wi], start, goal);
        if (!p.live) {
          CHECK(s == IBRRT_INVALID_HANDLE);
        } else if (w.state == WorldState::none) {
          CHECK(s == IBRRT_INVALID_HANDLE);
        } else if (w.state == WorldState::open) {
          CHECK(s == IBRRT_WORLD_NOT_FINALIZED);
        } else {
          CHECK(s == IBRRT_OK);
          p.world = wi;
          p.snapshot = w.log;
        }
      } else if (op == 6 || op == 7) {  // step or solve
        const ibrrt_status s =
            op == 6 ? ibrrt_planner_step(ph[pi]) : ibrrt_planner_solve(ph[pi], next(200));
        if (!p.live) {
          CHECK(s == IBRRT_INVALID_HANDLE);
        } else if (!current(pi)) {
          CHECK(s == IBRRT_WORLD_CHANGED);
          ++changed;
        } else if (op == 6) {
          CHECK((s == IBRRT_OK || s == IBRRT_NODE_BUDGET_REACHED));
        } else {
          CHECK(
              (s == IBRRT_SOLVED || s == IBRRT_NO_SOLUTION_YET || s == IBRRT_NODE_BUDGET_REACHED));
          solved += s == IBRRT_SOLVED;
        }
      } else if (op == 8 || op == 3) {  // queries agree with one another
        double cost = 0;
        std::int32_t n = -1;
        std::vector<double> points(2 * 512);
        ibrrt_progress progress{};
        const ibrrt_status sc = ibrrt_planner_best_cost(ph[pi], &cost);
        const ibrrt_status sp = ibrrt_planner_best_path(ph[pi], points.data(), 512, &n);
        const ibrrt_status sg = ibrrt_planner_progress(ph[pi], &progress);
        const ibrrt_status si = ibrrt_planner_check_invariants(ph[pi], true);
        if (!p.live) {
          CHECK(sc == IBRRT_INVALID_HANDLE);
          CHECK(sp == IBRRT_INVALID_HANDLE);
          CHECK(sg == IBRRT_INVALID_HANDLE);
          CHECK(si == IBRRT_INVALID_HANDLE);
        } else if (!current(pi)) {
          CHECK(sc == IBRRT_WORLD_CHANGED);
          CHECK(sp == IBRRT_WORLD_CHANGED);
          CHECK(sg == IBRRT_WORLD_CHANGED);
          CHECK(si == IBRRT_WORLD_CHANGED);
          CHECK(std::isinf(cost));
          CHECK(n == 0);
          CHECK_FALSE(progress.has_solution);
        } else {
          CHECK(sc == IBRRT_OK);
          CHECK(sg == IBRRT_OK);
          CHECK(si == IBRRT_OK);
          CHECK(progress.has_solution == std::isfinite(cost));
          CHECK(progress.has_solution == (sp == IBRRT_OK));
          if (sp == IBRRT_OK) {
            CHECK(n >= 2);
            CHECK(points[0] == 1);
            CHECK(points[2 * static_cast<std::size_t>(n) - 2] == 9);
            for (std::int32_t i = 0; i + 1 < n; ++i) {
              bool is_free = false;
              CHECK(ibrrt_world_motion_free(wh[p.world], &points[2 * static_cast<std::size_t>(i)],
                                            &points[2 * static_cast<std::size_t>(i) + 2],
                                            &is_free) == IBRRT_OK);
              CHECK(is_free);
            }
          } else {
            CHECK(sp == IBRRT_NO_SOLUTION_YET);
          }
        }
      } else if (op == 9 && next(4) == 0) {
        CHECK(ibrrt_planner_destroy(ph[pi]) == (p.live ? IBRRT_OK : IBRRT_INVALID_HANDLE));
        p = PlannerModel{};
      }
    }
  }
  MESSAGE(calls, " calls, ", solved, " solves that found a path, ", changed,
          " calls on a changed world");
  CHECK(solved > 20);
  CHECK(changed > 20);
}
