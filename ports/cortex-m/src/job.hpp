// ibrrt cortex-m port — one planning job and the lines that report it. The firmware runs it on
// the target; ibrrt_cm_host (host/) runs the very same code on the host build of lib/, so the
// two outputs can be compared line for line: same seed, same answer.
//
// Output lines (each written without a newline to a LineSink):
//   job SCENE dim D planner P seed S iterations N max_nodes M
//   result STATUS iterations I nodes K first_solution_iteration F
//   first_solution_cost DEC HEX
//   cost DEC HEX                          best_cost(): the planner's own float path cost
//   path COUNT
//   point J X Y [Z] XHEX YHEX [ZHEX]      start first, goal last
//   note radius DEC HEX                   near_radius() at the end
//   note libm HASH                        logf/powf agreement (see libm_hash())
// DEC is the value rounded to 4 decimals, HEX its IEEE-754 single-precision bits: the bits are
// the comparison, the decimals are for people. Lines that begin with "target " depend on the
// machine (clock ticks, stack, sizes); "note " lines may differ between C libraries (the radius
// comes from logf and powf, which picolibc and glibc round differently for some n). Both are
// left out of the comparison.
#pragma once

#include <cstddef>
#include <cstdint>

#include "ibrrt/ibrrt.hpp"
#include "scenes.hpp"

namespace ibrrt::cm {

using LineSink = void (*)(const char* line);

// A line of at most kCapacity - 1 characters, built without printf: integers and floats are
// formatted by the routines below, identical on every target (longer text is cut).
class Line {
 public:
  static constexpr std::size_t kCapacity = 256;
  Line& str(const char* s);
  Line& i64(std::int64_t v);
  Line& u64(std::uint64_t v);
  Line& hex32(std::uint32_t v);            // 8 lower-case hex digits
  Line& fixed(float v, int decimals = 4);  // exact value, rounded half up to `decimals`
  Line& bits(float v);                     // hex32 of the IEEE-754 bits
  Line& sp() { return str(" "); }
  void emit(LineSink out) const { out(buf_); }
  const char* c_str() const { return buf_; }

 private:
  void put(char c);
  char buf_[kCapacity] = {};
  std::size_t size_ = 0;
};

std::uint32_t float_bits(float v);

// FNV-1a over the bits of pow(log(n) / n, 1 / d) for d in {2, 3} and n in [2, 16385]: the
// near-radius expression that lib evaluates with the platform's logf and powf. Equal hashes on
// host and target mean those two functions round alike over the whole range the jobs use.
std::uint32_t libm_hash();

// The longest path a job reports; a longer one is reported as buffer_too_small.
inline constexpr std::int32_t kPathCapacity = 256;

// What to run.
struct JobSpec {
  std::uint64_t seed = 1;
  std::int64_t iterations = 0;
  std::int32_t max_nodes = 0;
};

// Per-iteration timing (target only): a tick source, one 16-bit count per iteration (saturated),
// and how many instructions a tick is.
struct Timing {
  std::uint64_t (*ticks)() = nullptr;
  std::uint16_t* per_iteration = nullptr;
  std::int64_t capacity = 0;
  std::uint32_t instructions_per_tick = 0;
};

// What a job measured, for the caller's summary.
struct JobResult {
  Status status = Status::no_solution_yet;
  float cost = 0;
  std::uint32_t median_ticks = 0;
  std::uint32_t max_ticks = 0;
  std::uint64_t total_ticks = 0;
};

void report_timing(const Timing& timing, std::int64_t iterations, std::uint32_t max_ticks,
                   std::uint32_t max_steady_ticks, std::int64_t slowest,
                   const IterationCounters& slowest_counters, std::uint64_t total_ticks,
                   LineSink out, JobResult& result);

// Initialises planner on world with start and goal, runs spec.iterations iterations (fewer if
// the node budget fills), and reports. Returns init's status if init fails.
template <class PlannerT, int Dim>
Status run_job(PlannerT& planner, const char* scene_name, const World<Dim>& world,
               const Vec<Dim>& start, const Vec<Dim>& goal, const JobSpec& spec,
               const Timing& timing, LineSink out, JobResult& result) {
  Params params;
  params.seed = spec.seed;
  params.max_nodes = spec.max_nodes;
  Line()
      .str("job ")
      .str(scene_name)
      .str(" dim ")
      .i64(Dim)
      .str(" planner ")
      .str(PlannerT::kName)
      .str(" seed ")
      .u64(spec.seed)
      .str(" iterations ")
      .i64(spec.iterations)
      .str(" max_nodes ")
      .i64(spec.max_nodes)
      .emit(out);
  const Status init = planner.init(params, world, start, goal);
  if (init != Status::ok) {
    Line().str("result ").str(to_string(init)).emit(out);
    return init;
  }

  // The loop of ibrrt::solve(), unrolled so that each step() can be timed.
  std::uint32_t max_ticks = 0;
  std::uint32_t max_steady_ticks = 0;
  std::int64_t slowest = -1;
  IterationCounters slowest_counters{};
  const std::uint64_t begin = timing.ticks ? timing.ticks() : 0;
  Status s = Status::ok;
  for (std::int64_t i = 0; i < spec.iterations; ++i) {
    const std::uint64_t t0 = timing.ticks ? timing.ticks() : 0;
    s = planner.step();
    const std::uint64_t t1 = timing.ticks ? timing.ticks() : 0;
    if (s != Status::ok) break;
    const std::uint64_t dt = t1 - t0;
    const auto dt32 = static_cast<std::uint32_t>(dt > 0xFFFF'FFFFu ? 0xFFFF'FFFFu : dt);
    if (i < timing.capacity) {
      timing.per_iteration[i] = static_cast<std::uint16_t>(dt32 > 0xFFFFu ? 0xFFFFu : dt32);
    }
    if (slowest < 0 || dt32 > max_ticks) {
      max_ticks = dt32;
      slowest = i;
      slowest_counters = planner.last_iteration();
    }
    // The grid rebuilds at doublings of the node count are rare and known; the worst of the
    // other iterations is the bound a control loop sees between them.
    if (planner.last_iteration().hash_rebuild_nodes == 0 && dt32 > max_steady_ticks) {
      max_steady_ticks = dt32;
    }
  }
  const std::uint64_t total = timing.ticks ? timing.ticks() - begin : 0;
  result.status =
      (s == Status::ok || s == Status::node_budget_reached) ? finish_status(planner) : s;
  result.cost = planner.best_cost();

  Line()
      .str("result ")
      .str(to_string(result.status))
      .str(" iterations ")
      .i64(planner.iterations())
      .str(" nodes ")
      .i64(planner.node_count())
      .str(" first_solution_iteration ")
      .i64(planner.first_solution_iteration())
      .emit(out);
  Line()
      .str("first_solution_cost ")
      .fixed(planner.first_solution_cost())
      .sp()
      .bits(planner.first_solution_cost())
      .emit(out);
  Line().str("cost ").fixed(result.cost).sp().bits(result.cost).emit(out);

  const std::int32_t size = planner.best_path_size();
  Line().str("path ").i64(size).emit(out);
  if (size > 0) {
    // A static buffer: paths through these scenes have tens of vertices, not thousands.
    static Vec<Dim> points[kPathCapacity];
    std::int32_t count = 0;
    const Status copied = planner.best_path(points, kPathCapacity, &count);
    if (copied != Status::ok) {
      Line().str("point error ").str(to_string(copied)).emit(out);
      result.status = copied;
    } else {
      for (std::int32_t j = 0; j < count; ++j) {
        Line l;
        l.str("point ").i64(j);
        for (int k = 0; k < Dim; ++k) l.sp().fixed(points[j][k]);
        for (int k = 0; k < Dim; ++k) l.sp().bits(points[j][k]);
        l.emit(out);
      }
    }
  }
  Line()
      .str("note radius ")
      .fixed(planner.near_radius())
      .sp()
      .bits(planner.near_radius())
      .emit(out);
  Line().str("note libm ").hex32(libm_hash()).emit(out);
  if (timing.ticks) {
    report_timing(timing, planner.iterations(), max_ticks, max_steady_ticks, slowest,
                  slowest_counters, total, out, result);
  }
  return Status::ok;
}

// The firmware's jobs and their defaults, shared with ibrrt_cm_host so both run the same thing.
// 2D: nearly the whole 4,096-node budget (each IB-RRT* iteration inserts at most one node).
inline constexpr std::int64_t kDefaultIterations2d = 4000;
inline constexpr std::int64_t kDefaultIterations3d = 3000;

// Builds world from scene and runs one job on it. Returns the exit status the job asks for:
// 0 solved, 1 no path, 2 the world or the planner rejected the job.
template <class PlannerT, int Dim, std::int32_t MaxObstacles>
int plan_scene(const SceneTable& scene, StaticWorld<Dim, MaxObstacles>& world, PlannerT& planner,
               const JobSpec& spec, const Timing& timing, LineSink out) {
  if (build_world(scene, world) != Status::ok) {
    Line().str("result world_rejected ").str(scene.name).emit(out);
    return 2;
  }
  if (timing.ticks) {
    Line()
        .str("target storage ")
        .str(scene.name)
        .str(" planner_object ")
        .u64(sizeof(planner))
        .str(" bytes_required ")
        .u64(PlannerT::kStorageBytes)
        .str(" world_object ")
        .u64(sizeof(world))
        .emit(out);
  }
  JobResult result;
  const Status s = run_job(planner, scene.name, world, to_vec<Dim>(scene.start),
                           to_vec<Dim>(scene.goal), spec, timing, out, result);
  if (s != Status::ok) return 2;
  return result.status == Status::solved ? 0 : 1;
}

}  // namespace ibrrt::cm
