// ibrrt fuzz — API call sequences: two worlds and two planners (of one kind) driven by a random
// sequence of calls (World::init, add_*, finalize, set_force_ccd, set_ccd_max_iterations,
// planner init on either world with good or bad input, step, solve with any count, queries),
// checked after every call against a model of what each object's state must be.
//
// The model is written apart from the library: it tracks, for each planner, whether an init()
// succeeded and whether its world changed since (by the calls this driver made and saw succeed),
// never World::generation(). After every call, for both planners:
//   - initialized() and world_current() are what the model says;
//   - has_solution() <=> best_cost() finite <=> best_path() ok <=> best_path_size() > 0;
//   - a planner never initialised answers not_initialized, one whose world changed
//     world_changed (step, solve, best_path, check_invariants), one that is current ok /
//     no_solution_yet / node_budget_reached, and its path (if any) runs start to goal through
//     free segments of its world with check_invariants(true) ok;
//   - a failed init() changes nothing the queries can see (cost, node count, iterations).
// Destroying a world under a planner is left out: it is noticed only while the memory is not
// reused (planner.hpp), and a new World in the same place starts its generation afresh.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>

#include "fuzz_input.hpp"
#include "fuzz_world_input.hpp"
#include "ibrrt/ibrrt.hpp"

namespace {

using namespace ibrrt;
using fuzz::Input;

constexpr std::int32_t kMaxNodes = 64;
constexpr std::int32_t kMaxNeighbours = 16;
constexpr int kMaxObstacles = 6;
constexpr int kMaxVertices = kMaxObstacles * 8;
constexpr int kMaxCalls = 96;
constexpr std::int32_t kPathCapacity = kMaxNodes + 2;

template <int Dim>
struct WorldSlot {
  World<Dim> world;
  alignas(
      kStorageAlignment) std::byte storage[World<Dim>::bytes_required(kMaxObstacles, kMaxVertices)];
  // The model: what this driver did to the world and saw succeed.
  bool initialized = false;
  bool finalized = false;
  bool force_ccd = false;
  std::uint32_t ccd_cap = 100;
  std::int32_t obstacles = 0;
  std::uint64_t changes = 0;  // successful changing calls so far
  Aabb<Dim> bounds{};
};

template <template <int> class P, int Dim>
struct PlannerSlot {
  P<Dim> planner;
  alignas(kStorageAlignment) std::byte storage[64 * 1024];
  // The model.
  bool initialized = false;
  int world = -1;                // which WorldSlot init() succeeded on
  std::uint64_t changes_at = 0;  // that world's `changes` then
  Vec<Dim> start = Vec<Dim>::Zero(), goal = Vec<Dim>::Zero();
};

template <int Dim>
Aabb<Dim> fuzz_bounds(Input& in) {
  Aabb<Dim> b;
  b.lo = fuzz::uniform_vec<Dim>(in, -8, 8);
  b.hi = b.lo + fuzz::uniform_vec<Dim>(in, 0.5f, 16);
  if (in.byte() % 16 == 0) b.hi[0] = in.raw_float();  // sometimes NaN, infinite or empty
  return b;
}

template <int Dim>
bool bounds_valid(const Aabb<Dim>& b) {
  for (int i = 0; i < Dim; ++i) {
    if (!std::isfinite(b.lo[i]) || !std::isfinite(b.hi[i]) || !(b.lo[i] < b.hi[i])) return false;
  }
  return true;
}

Params fuzz_params(Input& in) {
  Params p;
  p.max_nodes = in.range(kMinNodes, kMaxNodes);
  p.max_neighbours = in.range(1, kMaxNeighbours);
  p.seed = in.u32();
  const std::uint8_t mode = in.byte();
  if ((mode & 1) != 0) p = tuned_params(p);
  if ((mode & 2) != 0) p = bounded_params(p);
  if ((mode & 0x30) == 0x30) p.max_neighbours = 0;  // invalid: init() must refuse it
  return p;
}

template <template <int> class P, int Dim>
struct Driver {
  WorldSlot<Dim> worlds[2];
  PlannerSlot<P, Dim> planners[2];

  bool current(const PlannerSlot<P, Dim>& s) const {
    return s.initialized && worlds[s.world].changes == s.changes_at;
  }

  // Every query of planner k agrees with the model and with the others.
  void check(int k, const char* after, int call) {
    PlannerSlot<P, Dim>& s = planners[k];
    const P<Dim>& p = s.planner;
    FUZZ_CHECK(p.initialized() == s.initialized, "call %d (%s): planner %d initialized() %d", call,
               after, k, p.initialized());
    const bool cur = current(s);
    FUZZ_CHECK(p.world_current() == cur, "call %d (%s): planner %d world_current() %d, model %d",
               call, after, k, p.world_current(), cur);
    static Vec<Dim> path[kPathCapacity];
    std::int32_t n = -1;
    const Status bp = p.best_path(path, kPathCapacity, &n);
    const bool solved = p.has_solution();
    const Scalar cost = p.best_cost();
    FUZZ_CHECK(solved == (cost < kInfinity), "call %d (%s): has_solution %d, best cost %g", call,
               after, solved, static_cast<double>(cost));
    FUZZ_CHECK(solved == (bp == Status::ok), "call %d (%s): has_solution %d, best_path %s", call,
               after, solved, to_string(bp));
    FUZZ_CHECK(solved == (p.best_path_size() > 0), "call %d (%s): best_path_size %d", call, after,
               p.best_path_size());
    FUZZ_CHECK(bp == Status::ok ? n == p.best_path_size() : n == 0, "best_path count %d", n);
    const InvariantReport rep = p.check_invariants(cur);
    if (!s.initialized) {
      FUZZ_CHECK(bp == Status::not_initialized, "call %d: best_path %s before init", call,
                 to_string(bp));
      FUZZ_CHECK(rep.status == Status::not_initialized, "check_invariants %s before init",
                 to_string(rep.status));
      return;
    }
    if (!cur) {
      FUZZ_CHECK(bp == Status::world_changed, "call %d (%s): best_path %s on a changed world", call,
                 after, to_string(bp));
      FUZZ_CHECK(rep.status == Status::world_changed, "check_invariants %s on a changed world",
                 to_string(rep.status));
      return;
    }
    FUZZ_CHECK(bp == Status::ok || bp == Status::no_solution_yet, "best_path %s", to_string(bp));
    FUZZ_CHECK(rep.status == Status::ok, "call %d (%s): invariant '%s' at node %d", call, after,
               rep.what, rep.node);
    if (bp != Status::ok) return;
    const World<Dim>& w = worlds[s.world].world;
    FUZZ_CHECK(n >= 2 && path[0] == s.start && path[n - 1] == s.goal, "path ends (%d vertices)", n);
    for (std::int32_t i = 1; i < n; ++i) {
      FUZZ_CHECK(w.motion_free(path[i - 1], path[i]), "call %d: path segment %d in collision", call,
                 i);
    }
  }

  void world_init(Input& in, int w) {
    WorldSlot<Dim>& s = worlds[w];
    const Aabb<Dim> b = fuzz_bounds<Dim>(in);
    const Status st = s.world.init(b, Robot<Dim>::point(), s.storage, sizeof(s.storage),
                                   kMaxObstacles, kMaxVertices);
    FUZZ_CHECK(st == (bounds_valid<Dim>(b) ? Status::ok : Status::invalid_argument),
               "World::init: %s", to_string(st));
    if (st != Status::ok) return;  // unchanged, as the model
    s.initialized = true;
    s.finalized = false;
    s.obstacles = 0;
    s.bounds = b;
    ++s.changes;
  }

  void world_add(Input& in, int w) {
    WorldSlot<Dim>& s = worlds[w];
    if (!s.initialized) {
      FUZZ_CHECK(s.world.add_sphere(Vec<Dim>::Zero(), 1) == Status::not_initialized,
                 "add before World::init");
      return;
    }
    const float scale = (s.bounds.hi - s.bounds.lo).maxCoeff();
    const Status st = fuzz::add_obstacle<Dim>(in, s.world, s.bounds, scale, in.byte() % 8 == 0);
    if (s.finalized) {
      FUZZ_CHECK(st == Status::world_not_finalized, "add after finalize: %s", to_string(st));
      return;
    }
    // (capacity_exceeded also before kMaxObstacles: a polytope's vertices may not fit.)
    FUZZ_CHECK(
        st == Status::ok || st == Status::invalid_argument || st == Status::capacity_exceeded,
        "add: %s", to_string(st));
    FUZZ_CHECK(st != Status::capacity_exceeded || s.obstacles > 0, "capacity_exceeded when empty");
    if (st != Status::ok) return;
    ++s.obstacles;
    ++s.changes;
  }

  void world_finalize(int w) {
    WorldSlot<Dim>& s = worlds[w];
    const Status st = s.world.finalize();
    FUZZ_CHECK(st == (s.initialized ? Status::ok : Status::not_initialized), "finalize: %s",
               to_string(st));
    if (st != Status::ok || s.finalized) return;  // finalizing twice changes nothing
    s.finalized = true;
    ++s.changes;
  }

  void world_force_ccd(Input& in, int w) {
    WorldSlot<Dim>& s = worlds[w];
    const bool on = in.flag();
    s.world.set_force_ccd(on);
    if (on != s.force_ccd) ++s.changes;
    s.force_ccd = on;
  }

  void world_ccd_cap(Input& in, int w) {
    WorldSlot<Dim>& s = worlds[w];
    const std::uint32_t cap = static_cast<std::uint32_t>(in.range(0, 3)) * 40;  // 0, 40, 80, 120
    const Status st = s.world.set_ccd_max_iterations(cap);
    const Status want = s.finalized                           ? Status::world_not_finalized
                        : cap < World<Dim>::kMinCcdIterations ? Status::invalid_argument
                                                              : Status::ok;
    FUZZ_CHECK(st == want, "set_ccd_max_iterations(%u): %s, want %s", cap, to_string(st),
               to_string(want));
    if (st == Status::ok) s.ccd_cap = cap;
    FUZZ_CHECK(s.world.ccd_max_iterations() == s.ccd_cap, "ccd cap %u, model %u",
               s.world.ccd_max_iterations(), s.ccd_cap);
  }

  Vec<Dim> query_point(Input& in, const WorldSlot<Dim>& s) {
    if (in.byte() % 16 == 0) return fuzz::raw_vec<Dim>(in);
    if (!s.initialized) return fuzz::uniform_vec<Dim>(in, -8, 8);
    return fuzz::point_in<Dim>(in, s.bounds);
  }

  void planner_init(Input& in, int k) {
    PlannerSlot<P, Dim>& s = planners[k];
    const int w = in.byte() % 2;
    const WorldSlot<Dim>& ws = worlds[w];
    const Params params = fuzz_params(in);
    const Vec<Dim> start = query_point(in, ws);
    const Vec<Dim> goal = in.byte() % 8 == 0 ? start : query_point(in, ws);
    const std::size_t need = P<Dim>::bytes_required(params);
    std::byte* buffer = s.storage;
    std::size_t bytes = need;
    const int storage_mode = in.byte() % 16;
    if (storage_mode == 1 && need > 0) bytes = need - 1;
    if (storage_mode == 2) buffer += 8;
    // What the queries say before: a failed init() must leave all of it.
    const P<Dim>& p = s.planner;
    const Scalar cost = p.best_cost();
    const std::int32_t nodes = p.node_count();
    const std::int64_t iterations = p.iterations();
    const bool was_current = p.world_current();

    const Status st = s.planner.init(params, ws.world, start, goal, buffer, bytes);
    if (st == Status::ok) {
      FUZZ_CHECK(
          validate(params) == Status::ok && ws.finalized && storage_mode != 1 && storage_mode != 2,
          "init accepted bad input");
      FUZZ_CHECK(ws.world.state_free(start) && ws.world.state_free(goal),
                 "init accepted a blocked query");
      s.initialized = true;
      s.world = w;
      s.changes_at = ws.changes;
      s.start = start;
      s.goal = goal;
      return;
    }
    const bool params_ok = validate(params) == Status::ok;
    FUZZ_CHECK(st != Status::invalid_argument || !params_ok, "invalid_argument for valid params");
    FUZZ_CHECK(st != Status::world_not_finalized || !ws.finalized, "world_not_finalized");
    FUZZ_CHECK(st != Status::invalid_start || !ws.finalized || !ws.world.state_free(start),
               "invalid_start for a free start");
    FUZZ_CHECK(st != Status::invalid_goal || !ws.finalized || !ws.world.state_free(goal),
               "invalid_goal for a free goal");
    FUZZ_CHECK(st == Status::invalid_argument || st == Status::world_not_finalized ||
                   st == Status::invalid_start || st == Status::invalid_goal ||
                   st == Status::storage_too_small || st == Status::storage_misaligned,
               "init returned %s", to_string(st));
    // Bitwise the same (NaN never arises: a cost is finite or kInfinity).
    FUZZ_CHECK(p.best_cost() == cost && p.node_count() == nodes && p.iterations() == iterations &&
                   p.world_current() == was_current,
               "a failed init (%s) changed the planner", to_string(st));
  }

  void planner_step(int k) {
    PlannerSlot<P, Dim>& s = planners[k];
    const std::int64_t before = s.planner.iterations();
    const Status st = s.planner.step();
    if (!s.initialized) {
      FUZZ_CHECK(st == Status::not_initialized, "step before init: %s", to_string(st));
    } else if (!current(s)) {
      FUZZ_CHECK(st == Status::world_changed, "step on a changed world: %s", to_string(st));
      FUZZ_CHECK(s.planner.iterations() == before, "a stale step counted");
    } else {
      FUZZ_CHECK(st == Status::ok || st == Status::node_budget_reached, "step: %s", to_string(st));
    }
  }

  void planner_solve(Input& in, int k) {
    PlannerSlot<P, Dim>& s = planners[k];
    std::int64_t count = 0;
    switch (in.byte() % 6) {
      case 0:
        count = -1 - in.byte();
        break;
      case 1:
        count = std::numeric_limits<std::int64_t>::min();
        break;
      case 2:
        // "Until stopped": only where the budget surely stops it, a current planner with the
        // stop policy in an empty world (every sample is free and connects, so every iteration
        // inserts); elsewhere (recycling, pruning, a start boxed in) it could run forever.
        count = current(s) && worlds[s.world].obstacles == 0 &&
                        s.planner.params().budget_policy == BudgetPolicy::stop &&
                        !s.planner.params().prune
                    ? std::numeric_limits<std::int64_t>::max()
                    : 8;
        break;
      default:
        count = in.range(0, 24);
        break;
    }
    const std::int64_t before = s.planner.iterations();
    const Status st = solve(s.planner, count);
    if (count < 0) {
      FUZZ_CHECK(st == Status::invalid_argument, "solve(%lld): %s", static_cast<long long>(count),
                 to_string(st));
      FUZZ_CHECK(s.planner.iterations() == before, "a refused solve ran");
    } else if (!s.initialized) {
      FUZZ_CHECK(st == Status::not_initialized, "solve before init: %s", to_string(st));
    } else if (!current(s)) {
      FUZZ_CHECK(st == Status::world_changed, "solve on a changed world: %s", to_string(st));
    } else {
      FUZZ_CHECK(st == Status::solved || st == Status::no_solution_yet ||
                     st == Status::node_budget_reached,
                 "solve: %s", to_string(st));
      FUZZ_CHECK((st == Status::solved) == s.planner.has_solution(), "solve said %s",
                 to_string(st));
      FUZZ_CHECK(s.planner.iterations() - before <= count, "solve ran %lld of %lld",
                 static_cast<long long>(s.planner.iterations() - before),
                 static_cast<long long>(count));
      if (count == std::numeric_limits<std::int64_t>::max()) {
        FUZZ_CHECK(s.planner.budget_full(), "solve(INT64_MAX) stopped before the budget");
      }
    }
  }

  void run(Input& in) {
    // A prologue that makes both planners live, so that random calls start from a rich state.
    for (int w = 0; w < 2; ++w) {
      world_init(in, w);
      if (worlds[w].initialized) {
        for (int i = in.range(0, 3); i > 0; --i) world_add(in, w);
      }
      world_finalize(w);
    }
    for (int k = 0; k < 2; ++k) planner_init(in, k);
    for (int k = 0; k < 2; ++k) check(k, "prologue", -1);
    for (int call = 0; call < kMaxCalls && !in.empty(); ++call) {
      const int op = in.byte() % 12;
      const int which = in.byte() % 2;
      const char* what = "";
      switch (op) {
        case 0:
          what = "World::init";
          world_init(in, which);
          break;
        case 1:
          what = "World::add";
          world_add(in, which);
          break;
        case 2:
          what = "World::finalize";
          world_finalize(which);
          break;
        case 3:
          what = "World::set_force_ccd";
          world_force_ccd(in, which);
          break;
        case 4:
          what = "World::set_ccd_max_iterations";
          world_ccd_cap(in, which);
          break;
        case 5:
          what = "init";
          planner_init(in, which);
          break;
        case 6:
          what = "solve";
          planner_solve(in, which);
          break;
        default:
          what = "step";
          planner_step(which);
          break;
      }
      for (int k = 0; k < 2; ++k) check(k, what, call);
    }
  }
};

template <template <int> class P, int Dim>
void drive(Input& in) {
  // Static: the worlds and planners with their storage are large for a stack; placement-new
  // gives each input fresh objects.
  alignas(Driver<P, Dim>) static std::byte place[sizeof(Driver<P, Dim>)];
  auto* d = new (place) Driver<P, Dim>;
  d->run(in);
  d->~Driver();
}

template <int Dim>
void pick_planner(Input& in) {
  switch (in.byte() % 4) {
    case 0:
      drive<RrtStar, Dim>(in);
      break;
    case 1:
      drive<BRrtStar, Dim>(in);
      break;
    case 2:
      drive<IbRrtStar, Dim>(in);
      break;
    default:
      drive<BiRrt, Dim>(in);
      break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  if (in.flag()) {
    pick_planner<3>(in);
  } else {
    pick_planner<2>(in);
  }
  return 0;
}
