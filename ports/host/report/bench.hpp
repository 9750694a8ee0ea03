// ibrrt host port — the measurement behind `ibrrt bench`: one run of a planner on a scene with
// a seed (bench_run.cpp), the statistics and tables over many runs (bench_report.cpp), and the
// charts (bench_plots.cpp). cmd_bench.cpp parses the command line and schedules the runs.
//
// A run records, as it happens: the iteration, time and node count of the first solution and of
// the first cost <= (1 + eps) c* for each eps; a cost trace at log-spaced iterations (the same
// iterations in every run, so traces can be combined across seeds); and the work counters of
// every iteration summed. The clock is read at those events and every 256 iterations (for the
// time limit), so timing costs nothing measurable.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ibrrt/ibrrt.hpp"
#include "scene/scene.hpp"

namespace ibrrt::host {

// The planners bench knows, in table order, and whether each is asymptotically optimal (BiRRT
// is not: it is run to its first solution only, unless the run has no target to stop at).
const std::vector<std::string>& bench_planners();
bool bench_planner_known(const std::string& name);
bool bench_planner_optimal(const std::string& name);

struct BenchRunConfig {
  Params params{};                // max_nodes is the node cap; seed is set per run
  std::int32_t max_nodes_3d = 0;  // the node cap of 3D scenes; 0: params.max_nodes
  std::int64_t iterations = 0;    // 0: no iteration cap
  double time_s = 0;              // 0: no time limit
  std::vector<double> eps{0.01};
  bool stop_at_target = true;  // stop when the smallest target is reached
  int trace_per_octave = 4;    // trace points per doubling of the iteration count
  // BiRRT's extend step (Params::extend_step for BiRRT runs only, so that B-RRT*'s stays r(n));
  // 0: the library's default, a fifth of the bounds' diagonal.
  Scalar birrt_step = 0;
};

struct TracePoint {
  std::int64_t iteration = 0;
  double time_s = 0;
  double cost = -1;  // -1: no solution yet
  std::int32_t nodes = 0;
};

// Per-iteration work, summed over a run (IterationCounters of every step), plus where the
// inserted vertices went.
struct WorkTotals {
  std::uint64_t samples = 0, state_checks = 0, motion_checks = 0, near_entries = 0;
  std::uint64_t inserted = 0, inserted_goal_tree = 0, rewired = 0, propagation_steps = 0;
  std::uint64_t connections = 0, hash_nodes = 0;
  // Iterations that inserted a vertex whose near list (in its own tree) held > 1 entry.
  std::uint64_t near_iterations = 0;
};

struct TargetHit {
  std::int64_t iteration = -1;  // -1: not reached
  double time_s = -1;
  std::int32_t nodes = -1;
  double cost = -1;
  std::size_t memory_bytes = 0;  // bytes_required with max_nodes = nodes (see docs/results.md)
  double rate = -1;              // (first cost - cost) / (time - first time); -1 if undefined
};

struct RunRecord {
  std::string scene, planner;
  std::uint64_t seed = 0;
  int dim = 2;
  std::string status;       // solved, no_solution_yet, node_budget_reached, or an init error
  std::string stop_reason;  // target, first_solution, nodes, iterations, time, error
  std::int64_t iterations = 0;
  std::int32_t nodes = 0;
  double elapsed_s = 0;
  std::int64_t first_iteration = -1;
  double first_time_s = -1, first_cost = -1;
  std::int32_t first_nodes = -1;
  double final_cost = -1;
  double optimum = -1;
  std::size_t storage_bytes = 0;
  std::vector<TargetHit> targets;  // one per eps
  std::vector<TracePoint> trace;
  WorkTotals work;
};

// The iterations at which every run records a trace point: round(2^(k + j / per_octave)) for
// k = 0, 1, ... and j = 0 .. per_octave - 1, without repeats (so every power of two is one).
// next_trace_iteration(i) is the first of them > i; trace_iterations lists those <= last.
std::int64_t next_trace_iteration(std::int64_t i, int per_octave);
std::vector<std::int64_t> trace_iterations(std::int64_t last, int per_octave);

// One run on the World built for scene. optimum <= 0: no target (the run stops by the caps).
RunRecord bench_run(const std::string& planner, const SceneDesc& scene, const World<2>& world,
                    std::uint64_t seed, double optimum, const BenchRunConfig& config);
RunRecord bench_run(const std::string& planner, const SceneDesc& scene, const World<3>& world,
                    std::uint64_t seed, double optimum, const BenchRunConfig& config);

// ---- statistics (bench_report.cpp)

struct BenchSummary {
  std::string scene, planner;
  int runs = 0;
  int fail = 0;  // runs that did not reach the target
  double optimum = -1;
  // Over the runs that reached the target (NaN when none did):
  double i_min, i_max, i_avg, i_med, t_min, t_max, t_avg, t_med;
  double cost_avg;    // mean cost at the moment the target was reached
  double memory_med;  // median bytes at the target
  double rate_med;    // median convergence rate
  // Over the runs with a solution:
  int solved = 0;
  double first_i_med, first_t_med, first_cost_med, first_memory_med;
  double final_cost_med;
  double iterations_per_s_med;  // over all runs
  BenchSummary();
};

BenchSummary summarize(const std::vector<RunRecord>& runs, const std::string& scene,
                       const std::string& planner, std::size_t eps_index);

struct BenchReportOptions {
  std::vector<std::string> scenes, planners;  // the order of the tables
  std::vector<double> eps;
  std::int32_t nodes = 0;
  std::int32_t nodes_3d = 0;  // 0: the same as nodes
  std::int64_t iterations = 0;
  double time_s = 0;
  bool stop_at_target = true;
};

// The Markdown report: Table 1 (per eps), the Figure 9 quantities, BiRRT beside the others,
// the work per iteration, and (when traces allow) the Figure 10 running-time ratios.
std::string bench_markdown(const BenchReportOptions& o, const std::vector<RunRecord>& runs);
std::string bench_csv(const BenchReportOptions& o, const std::vector<RunRecord>& runs);
std::string bench_trace_csv(const std::vector<RunRecord>& runs);
std::string bench_json(const BenchReportOptions& o, const std::vector<RunRecord>& runs);
// Reads bench_json's output back (runs, eps, caps; scenes and planners in order of first
// appearance), so reports and charts can be redrawn without running again. false and a message
// when the text is not such a document.
bool bench_from_json(const std::string& text, BenchReportOptions& o, std::vector<RunRecord>& runs,
                     std::string& err);

// Figure 10: at each trace iteration i where every run of both planners on the scene is still
// running, the mean over seeds of the cumulative time of `num` divided by that of `den`.
struct TimeRatio {
  std::vector<double> iteration, ratio;
};
TimeRatio time_ratio(const std::vector<RunRecord>& runs, const std::string& scene,
                     const std::string& num, const std::string& den);

// ---- charts (bench_plots.cpp)

// A file-name-friendly form of a scene name: builtin:cluttered-a -> cluttered-a,
// ports/host/scenes/3d-maze.scene -> 3d-maze.
std::string scene_slug(const std::string& scene);

// Writes the charts of the runs under prefix (PREFIX<slug>-cost-iterations.svg, ...); returns
// the files written, or an error message in err.
std::vector<std::string> write_bench_plots(const BenchReportOptions& o,
                                           const std::vector<RunRecord>& runs,
                                           const std::string& prefix, std::string& err);

}  // namespace ibrrt::host
