// ibrrt-vs-ompl — statistics over seeds, Markdown tables and SVG convergence plots.
#pragma once

#include <string>
#include <vector>

#include "runs.hpp"

namespace ibrrt::vs_ompl {

struct SceneRuns {
  std::string name;    // short name (file stem or builtin name)
  std::string source;  // as given on the command line
  int dim = 2;
  int obstacles = 0;
  double optimum = -1;        // c*, from the scene's "# optimum" line (-1: unknown)
  double ibrrt_budget_s = 0;  // per run, optimising planners
  double ompl_budget_s = 0;
  double first_budget_s = 0;  // feasible planners
  std::vector<const PlannerInfo*> planners;
  std::vector<std::vector<RunResult>> runs;  // [planner][seed]
};

struct ReportOptions {
  std::vector<double> eps;      // targets (1 + eps) c*, descending
  std::vector<double> budgets;  // "cost at time" columns, seconds
  int seeds = 0;
  bool stop_at_target = true;
  std::string img_link;  // how the Markdown refers to the plots: img_link + name + ".svg"
};

// Median and range over seeds; missing values (no solution, target not reached) are +infinity.
struct Spread {
  double median = 0, lo = 0, hi = 0;
  int finite = 0, n = 0;
};
Spread spread(std::vector<double> values);

// The comparison the issue asks for, per scene.
struct Verdict {
  const PlannerInfo* ibrrt_best = nullptr;  // least median time to 1 % among ibrrt's optimisers
  double ibrrt_time = -1;                   // that median (-1: none reached 1 %)
  const PlannerInfo* ompl_best = nullptr;   // least median time to 1 % among OMPL's optimisers,
  double ompl_time = -1;                    // or, when none gets there, the least median cost
  double ompl_cost_at_40x = -1;             // at 40 x ibrrt_time (or its budget, if shorter)
  double at_time = -1;                      // the time that cost was read at
  // Both sides at ibrrt's budget: the least median cost of each side's optimisers then.
  const PlannerInfo* ibrrt_cheapest = nullptr;
  double ibrrt_cost_at_budget = -1;
  const PlannerInfo* ompl_cheapest = nullptr;
  double ompl_cost_at_budget = -1;
  // Median first-solution time of ibrrt_best (of ibrrt_cheapest when none reached 1 %).
  double ibrrt_first = -1;
  const PlannerInfo* ibrrt_fastest = nullptr;  // least median first-solution time in ibrrt
  double ibrrt_fastest_first = -1;
  double rrtconnect_first = -1;  // OMPL RRTConnect's
};
Verdict verdict(const SceneRuns& scene, const ReportOptions& options);

std::string summary_markdown(const std::vector<SceneRuns>& scenes, const ReportOptions& options);
std::string scene_markdown(const SceneRuns& scene, const ReportOptions& options);
// Cost / c* - 1 (log scale) against time (log scale): the median over seeds of every optimising
// planner as a line, the feasible planners' median first solution as a marker.
std::string convergence_svg(const SceneRuns& scene, const ReportOptions& options);

std::string format_seconds(double s);

}  // namespace ibrrt::vs_ompl
