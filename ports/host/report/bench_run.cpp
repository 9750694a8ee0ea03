// ibrrt host port — one bench run (see bench.hpp): a planner on a scene with a seed, stepped
// until its target, its first solution (BiRRT), or a cap; events, trace and work recorded.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "report/bench.hpp"
#include "scene/world_builder.hpp"

namespace ibrrt::host {
namespace {

using Clock = std::chrono::steady_clock;

// The clock is read for the time limit once per this many iterations.
constexpr std::int64_t kClockStride = 256;

template <template <int> class P, int Dim>
RunRecord run_planner(const SceneDesc& scene, const World<Dim>& world, std::uint64_t seed,
                      double optimum, const BenchRunConfig& config) {
  RunRecord r;
  r.scene = scene.name;
  r.planner = P<Dim>::kName;
  r.seed = seed;
  r.dim = Dim;
  r.optimum = optimum;
  r.targets.assign(config.eps.size(), TargetHit{});
  Params params = config.params;
  params.seed = seed;
  if (Dim == 3 && config.max_nodes_3d > 0) params.max_nodes = config.max_nodes_3d;
  if (r.planner == "birrt" && config.birrt_step > 0) params.extend_step = config.birrt_step;
  AlignedBuffer storage(P<Dim>::bytes_required(params));
  r.storage_bytes = storage.size();
  P<Dim> planner;
  const Status init = planner.init(params, world, to_vec<Dim>(scene.start), to_vec<Dim>(scene.goal),
                                   storage.data(), storage.size());
  if (init != Status::ok) {
    r.status = to_string(init);
    r.stop_reason = "error";
    return r;
  }
  const bool optimal = bench_planner_optimal(r.planner);
  std::vector<double> target_cost;
  for (double e : config.eps) {
    target_cost.push_back(optimum > 0 ? (1 + e) * optimum : -1.0);
  }
  auto memory_at = [&params](std::int32_t nodes) {
    Params p = params;
    p.max_nodes = std::max(nodes, kMinNodes);
    return P<Dim>::bytes_required(p);
  };

  const auto t0 = Clock::now();
  auto seconds = [&t0] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  std::int64_t next_trace = next_trace_iteration(0, config.trace_per_octave);
  auto record_trace = [&](double t) {
    TracePoint p;
    p.iteration = planner.iterations();
    p.time_s = t;
    p.cost = planner.has_solution() ? static_cast<double>(planner.best_cost()) : -1.0;
    p.nodes = planner.node_count();
    r.trace.push_back(p);
  };
  // Records the first solution and the targets reached; true when every target is. now < 0:
  // the clock is read only if something happened. (Called once before the first iteration too:
  // RRT* joins the goal at init when the start sees it.)
  auto check_events = [&](double now_unknown) {
    if (!planner.has_solution()) return false;
    const double cost = static_cast<double>(planner.best_cost());
    double now = now_unknown;
    auto now_s = [&] {
      if (now < 0) now = seconds();
      return now;
    };
    if (r.first_iteration < 0) {
      r.first_iteration = planner.iterations();
      r.first_time_s = now_s();
      r.first_cost = cost;
      r.first_nodes = planner.node_count();
    }
    bool all = !target_cost.empty() && optimum > 0;
    for (std::size_t k = 0; k < target_cost.size(); ++k) {
      TargetHit& h = r.targets[k];
      if (h.iteration < 0 && optimum > 0 && cost <= target_cost[k]) {
        h.iteration = planner.iterations();
        h.time_s = now_s();
        h.nodes = planner.node_count();
        h.cost = cost;
        h.memory_bytes = memory_at(h.nodes);
        h.rate =
            h.time_s > r.first_time_s ? (r.first_cost - cost) / (h.time_s - r.first_time_s) : -1.0;
      }
      all = all && h.iteration >= 0;
    }
    return all;
  };

  std::string stop = "nodes";
  bool done = check_events(0.0) && config.stop_at_target && optimal;
  if (done) stop = "target";
  while (!done) {
    if (config.iterations > 0 && planner.iterations() >= config.iterations) {
      stop = "iterations";
      break;
    }
    if (config.time_s > 0 && planner.iterations() % kClockStride == 0 &&
        seconds() > config.time_s) {
      stop = "time";
      break;
    }
    const Status s = planner.step();
    if (s != Status::ok) {
      stop = s == Status::node_budget_reached ? "nodes" : "error";
      break;
    }
    const IterationCounters& c = planner.last_iteration();
    WorkTotals& w = r.work;
    w.samples += c.samples;
    w.state_checks += c.state_checks;
    w.motion_checks += c.motion_checks;
    w.near_entries += c.near_entries;
    w.inserted += c.inserted;
    w.rewired += c.rewired;
    w.propagation_steps += c.propagation_steps;
    w.connections += c.connections;
    w.hash_nodes += c.hash_nodes;
    w.inserted_goal_tree += c.inserted_goal_tree;
    double now = -1;
    if (planner.iterations() >= next_trace) {
      now = seconds();
      record_trace(now);
      next_trace = next_trace_iteration(planner.iterations(), config.trace_per_octave);
    }
    if (planner.has_solution()) {
      const bool all = check_events(now);
      if (config.stop_at_target) {
        if (optimal && all) {
          stop = "target";
          break;
        }
        if (!optimal && r.first_iteration >= 0) {
          stop = "first_solution";
          break;
        }
      }
    }
  }
  r.elapsed_s = seconds();
  if (r.trace.empty() || r.trace.back().iteration != planner.iterations())
    record_trace(r.elapsed_s);
  r.iterations = planner.iterations();
  r.nodes = planner.node_count();
  r.final_cost = planner.has_solution() ? static_cast<double>(planner.best_cost()) : -1.0;
  r.stop_reason = stop;
  r.status = planner.has_solution()     ? "solved"
             : planner.budget_reached() ? "node_budget_reached"
                                        : "no_solution_yet";
  return r;
}

template <int Dim>
RunRecord dispatch(const std::string& planner, const SceneDesc& scene, const World<Dim>& world,
                   std::uint64_t seed, double optimum, const BenchRunConfig& config) {
  if (planner == "rrt-star") return run_planner<RrtStar, Dim>(scene, world, seed, optimum, config);
  if (planner == "b-rrt-star")
    return run_planner<BRrtStar, Dim>(scene, world, seed, optimum, config);
  if (planner == "birrt") return run_planner<BiRrt, Dim>(scene, world, seed, optimum, config);
  return run_planner<IbRrtStar, Dim>(scene, world, seed, optimum, config);
}

}  // namespace

const std::vector<std::string>& bench_planners() {
  static const std::vector<std::string> kNames{"ib-rrt-star", "b-rrt-star", "rrt-star", "birrt"};
  return kNames;
}

bool bench_planner_known(const std::string& name) {
  const auto& p = bench_planners();
  return std::find(p.begin(), p.end(), name) != p.end();
}

bool bench_planner_optimal(const std::string& name) { return name != "birrt"; }

std::int64_t next_trace_iteration(std::int64_t i, int per_octave) {
  const int n = std::max(1, per_octave);
  for (int k = 0; k < 62; ++k) {
    const double base = std::ldexp(1.0, k);
    if (2 * base <= static_cast<double>(i)) continue;  // this octave lies at or before i
    for (int j = 0; j < n; ++j) {
      const auto p =
          static_cast<std::int64_t>(std::llround(base * std::exp2(static_cast<double>(j) / n)));
      if (p > i) return p;
    }
  }
  return std::numeric_limits<std::int64_t>::max();
}

std::vector<std::int64_t> trace_iterations(std::int64_t last, int per_octave) {
  std::vector<std::int64_t> out;
  for (std::int64_t i = next_trace_iteration(0, per_octave); i <= last;
       i = next_trace_iteration(i, per_octave)) {
    out.push_back(i);
  }
  return out;
}

RunRecord bench_run(const std::string& planner, const SceneDesc& scene, const World<2>& world,
                    std::uint64_t seed, double optimum, const BenchRunConfig& config) {
  return dispatch<2>(planner, scene, world, seed, optimum, config);
}

RunRecord bench_run(const std::string& planner, const SceneDesc& scene, const World<3>& world,
                    std::uint64_t seed, double optimum, const BenchRunConfig& config) {
  return dispatch<3>(planner, scene, world, seed, optimum, config);
}

}  // namespace ibrrt::host
