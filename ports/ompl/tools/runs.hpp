// ibrrt-vs-ompl — one planner, one scene, one seed: the run and what it measures.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ibrrt/world.hpp"

namespace ibrrt::vs_ompl {

// The planners the tool knows: ibrrt's (run through its own API, as an embedding would) and
// OMPL's (run through ompl::base::Planner with the adapter's exact checks).
struct PlannerInfo {
  const char* name;       // command-line name
  const char* label;      // in tables and plots
  bool library;           // ibrrt's (true) or OMPL's
  bool first_solution;    // a feasible planner: the run stops at its first solution
  bool informed = false;  // ibrrt's Sampling::informed (default: uniform, the paper's)
  // ibrrt's best configuration, ibrrt plan's defaults: informed sampling, pruning, path bias
  // and recycling (docs/convergence.md).
  bool tuned = false;
  std::int32_t node_budget = 0;  // > 0: this node budget instead of RunSpec::max_nodes
};
const std::vector<PlannerInfo>& known_planners();
const PlannerInfo* find_planner(const std::string& name);

struct RunSpec {
  double budget_s = 10;                // wall-clock budget of the run
  std::vector<double> targets;         // costs (1 + eps) c*, descending; empty without c*
  double stop_cost = -1;               // stop once the best cost is <= this (-1: never)
  std::int32_t max_nodes = 4'000'000;  // ibrrt's node budget
  std::uint64_t seed = 1;              // ibrrt's seed (OMPL's come from its RNG sequence)
};

// The best cost from time t on (t from the start of the run).
struct CostEvent {
  double t;
  double cost;
};

struct RunResult {
  std::string planner;
  std::uint64_t seed = 0;
  std::string status;  // solved, timeout, node budget, ...
  double elapsed_s = 0;
  double cpu_s = 0;              // CPU time of the planning thread over the same span
  std::vector<CostEvent> trace;  // falls by >= 1e-5 relative per event (last one exact)
  double first_time_s = -1;      // -1: no solution
  double first_cost = -1;
  std::vector<double> reach_time_s;  // per target, -1 if not reached
  double final_cost = -1;            // length of the returned path, checked by the World
  bool path_ok = true;               // free, starts at start, ends exactly at the goal
  std::int64_t iterations = 0;
  std::int64_t vertices = 0;
  double worst_iteration_s = 0;
  std::uint64_t allocations = 0;  // heap allocations during the run
  double bytes_per_vertex = 0;
  // Best cost at time t (infinity before the first solution).
  double cost_at(double t) const;
};

template <int Dim>
RunResult run_planner(const PlannerInfo& planner, const World<Dim>& world, const Vec<Dim>& start,
                      const Vec<Dim>& goal, const RunSpec& spec);

}  // namespace ibrrt::vs_ompl
