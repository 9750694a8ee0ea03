// ibrrt-vs-ompl — running one planner once, and what is measured while it runs.
//
// Both kinds of planner are timed alike. The clock is read once per iteration: ibrrt's after each
// step(), OMPL's in the termination condition, which OMPL's planners evaluate once per pass of
// their main loop. The interval between two readings is one iteration (for OMPL: one loop pass,
// BIT*'s batch starts included), so the worst iteration is the longest interval; the planner's
// initialisation before the first reading is not an iteration. The best cost is read at the same
// moments (ibrrt: best_cost(); OMPL's optimising planners: bestCost(), a field), so a cost is
// seen at most one iteration late and nothing is allocated to observe it. Heap allocations are
// counted by the process-wide counter of alloc_counter.cpp from just before the planner starts
// to just after it stops; recording allocates nothing (the trace is reserved beforehand).
#include "runs.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/AnytimePathShortening.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include "alloc_counter.hpp"
#include "ibrrt/ibrrt.hpp"
#include "ibrrt_ompl/adapter.hpp"
#include "scene/world_builder.hpp"

namespace ibrrt::vs_ompl {
namespace {

namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;
using Clock = std::chrono::steady_clock;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kTraceCapacity = std::size_t{1} << 16;
constexpr double kTraceStep = 1e-5;      // relative fall that makes a new trace event
constexpr double kCostAgreement = 1e-4;  // reported cost vs. the path's own length

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// CPU time of this thread: against the wall-clock time of a run it shows how much of a core the
// run got on a shared machine.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Keeps the trace, the first solution and the target crossings of one run.
class Recorder {
 public:
  Recorder(const RunSpec& spec, RunResult& r) : spec_(spec), r_(r) {
    r_.trace.reserve(kTraceCapacity);
    r_.reach_time_s.assign(spec.targets.size(), -1);
  }

  void offer(double t, double cost) {
    if (!(cost < best_)) return;
    best_ = cost;
    best_t_ = t;
    if (r_.first_time_s < 0) {
      r_.first_time_s = t;
      r_.first_cost = cost;
      push(t, cost);
    } else if (cost < r_.trace.back().cost * (1 - kTraceStep)) {
      push(t, cost);
    }
    while (next_ < spec_.targets.size() && cost <= spec_.targets[next_]) {
      r_.reach_time_s[next_++] = t;
    }
  }
  // The last fall, exactly (it may be smaller than kTraceStep).
  void finish() {
    if (!r_.trace.empty() && best_ < r_.trace.back().cost) push(best_t_, best_);
  }
  double best() const { return best_; }

 private:
  void push(double t, double cost) {
    if (r_.trace.size() < kTraceCapacity) {
      r_.trace.push_back({t, cost});
    } else {
      r_.trace.back() = {t, cost};
    }
  }

  const RunSpec& spec_;
  RunResult& r_;
  double best_ = kInf;
  double best_t_ = 0;
  std::size_t next_ = 0;
};

template <int Dim>
double path_length(const std::vector<Vec<Dim>>& p) {
  double length = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    double d2 = 0;
    for (int k = 0; k < Dim; ++k) {
      const double d = static_cast<double>(p[i][k]) - static_cast<double>(p[i - 1][k]);
      d2 += d * d;
    }
    length += std::sqrt(d2);
  }
  return length;
}

template <template <int> class P, int Dim>
RunResult run_library(const PlannerInfo& info, const World<Dim>& world, const Vec<Dim>& start,
                      const Vec<Dim>& goal, const RunSpec& spec) {
  RunResult r;
  r.planner = info.name;
  r.seed = spec.seed;
  Params params;
  params.max_nodes = info.node_budget > 0 ? info.node_budget : spec.max_nodes;
  params.seed = spec.seed;
  params.sampling = info.informed ? Sampling::informed : Sampling::uniform;
  if (info.tuned) params = tuned_params(params);
  host::AlignedBuffer storage(P<Dim>::bytes_required(params));  // zeroed: no page faults later
  P<Dim> planner;
  Recorder rec(spec, r);
  r.status = "time";

  const HeapCounts h0 = heap_counts();
  const double cpu0 = thread_cpu_seconds();
  const Clock::time_point t0 = Clock::now();
  Status s = planner.init(params, world, start, goal, storage.data(), storage.size());
  Clock::time_point prev = Clock::now();
  if (s != Status::ok) {
    r.status = to_string(s);
    return r;
  }
  for (;;) {
    s = planner.step();
    const Clock::time_point now = Clock::now();
    r.worst_iteration_s = std::max(r.worst_iteration_s, seconds(now - prev));
    prev = now;
    if (s != Status::ok) {
      r.status = s == Status::node_budget_reached ? "node budget" : to_string(s);
      break;
    }
    const double t = seconds(now - t0);
    if (planner.has_solution()) {
      const double cost = static_cast<double>(planner.best_cost());
      rec.offer(t, cost);
      if (info.first_solution) {
        r.status = "solved";
        break;
      }
      if (spec.stop_cost > 0 && cost <= spec.stop_cost) {
        r.status = "target";
        break;
      }
    }
    if (t >= spec.budget_s) break;
  }
  const HeapCounts h1 = heap_counts();
  r.cpu_s = thread_cpu_seconds() - cpu0;
  r.elapsed_s = seconds(prev - t0);
  r.allocations = h1.allocations - h0.allocations;
  r.iterations = planner.iterations();
  r.vertices = planner.node_count();
  r.bytes_per_vertex = static_cast<double>(storage.size()) / params.max_nodes;
  rec.finish();

  if (planner.has_solution()) {
    std::vector<Vec<Dim>> path(static_cast<std::size_t>(planner.best_path_size()));
    std::int32_t n = 0;
    (void)planner.best_path(path.data(), static_cast<std::int32_t>(path.size()), &n);
    path.resize(static_cast<std::size_t>(n));
    r.path_ok = n >= 2 && path.front() == start && path.back() == goal;
    for (std::size_t i = 1; i < path.size(); ++i) {
      r.path_ok = r.path_ok && world.motion_free(path[i - 1], path[i]);
    }
    r.final_cost = path_length<Dim>(path);
    r.path_ok = r.path_ok && std::abs(r.final_cost - rec.best()) <= kCostAgreement * r.final_cost;
  }
  return r;
}

// An OMPL planner and how to read its best cost and iteration count while it runs.
struct OmplPlanner {
  ob::PlannerPtr planner;
  std::function<double()> best_cost;         // infinity before the first solution
  std::function<std::int64_t()> iterations;  // empty: count loop passes
  // AnytimePathShortening evaluates the termination condition from two threads at once (its own
  // shortcutting loop and the thread of the planner inside it): the condition then takes a lock.
  bool concurrent_ptc = false;
  // RRTConnect+simplify: after the first solution, PathSimplifier::simplifyMax on it.
  bool simplify_max = false;
};

// The best solution an AnytimePathShortening run has published (its problem definition keeps the
// paths sorted by cost, behind its own lock); infinity before the first.
double published_cost(const ob::ProblemDefinitionPtr& pdef) {
  if (pdef->getSolutionCount() == 0) return kInf;
  const ob::PathPtr path = pdef->getSolutionPath();
  return path ? path->cost(pdef->getOptimizationObjective()).value() : kInf;
}

OmplPlanner make_ompl_planner(const std::string& name, const ob::SpaceInformationPtr& si,
                              const ob::ProblemDefinitionPtr& pdef) {
  OmplPlanner p;
  auto rrt_star = [&p](std::shared_ptr<og::RRTstar> planner) {
    p.planner = planner;
    p.best_cost = [planner] {
      const double c = planner->bestCost().value();
      return std::isfinite(c) ? c : kInf;
    };
    p.iterations = [planner] { return static_cast<std::int64_t>(planner->numIterations()); };
  };
  if (name == "RRTstar") {
    rrt_star(std::make_shared<og::RRTstar>(si));  // k-nearest, OMPL's default
  } else if (name == "RRTstar-rdisc") {
    auto planner = std::make_shared<og::RRTstar>(si);
    planner->setKNearest(false);
    rrt_star(planner);
  } else if (name == "InformedRRTstar") {
    rrt_star(std::make_shared<og::InformedRRTstar>(si));
  } else if (name == "BITstar") {
    auto planner = std::make_shared<og::BITstar>(si);
    p.planner = planner;
    p.best_cost = [planner] {
      const double c = planner->bestCost().value();
      return std::isfinite(c) ? c : kInf;
    };
    p.iterations = [planner] { return static_cast<std::int64_t>(planner->numIterations()); };
  } else if (name == "RRTConnect") {
    p.planner = std::make_shared<og::RRTConnect>(si);
  } else if (name == "RRTConnect+simplify") {
    // MoveIt's pipeline taken to its limit: RRTConnect's first path, then simplifyMax.
    p.planner = std::make_shared<og::RRTConnect>(si);
    p.simplify_max = true;
  } else if (name == "APS") {
    // AnytimePathShortening with one RRTConnect inside, OMPL's defaults otherwise (shortcutting
    // and hybridisation on): RRTConnect re-solves from scratch, each path is shortcut and
    // hybridised with the best ones, for the whole budget. It runs two threads; vs-ompl.sh pins
    // each process to one core, so they share it.
    auto aps = std::make_shared<og::AnytimePathShortening>(si);
    ob::PlannerPtr inner = std::make_shared<og::RRTConnect>(si);
    aps->addPlanner(inner);
    p.planner = aps;
    p.best_cost = [pdef] { return published_cost(pdef); };
    p.concurrent_ptc = true;
  } else if (name == "BiTRRT") {
    p.planner = std::make_shared<og::BiTRRT>(si);
  }
  return p;
}

template <int Dim>
RunResult run_ompl(const PlannerInfo& info, const World<Dim>& world, const Vec<Dim>& start,
                   const Vec<Dim>& goal, const RunSpec& spec) {
  RunResult r;
  r.planner = info.name;
  r.seed = spec.seed;
  const ob::SpaceInformationPtr si = ompl_port::make_space_information(world);
  const ob::ProblemDefinitionPtr pdef = ompl_port::make_problem<Dim>(si, start, goal);
  OmplPlanner p = make_ompl_planner(info.name, si, pdef);
  if (!p.best_cost) {  // the feasible planners: a solution ends the run
    p.best_cost = [pdef] { return pdef->hasExactSolution() ? 0.0 : kInf; };
  }
  p.planner->setProblemDefinition(pdef);
  p.planner->setup();
  Recorder rec(spec, r);

  Clock::time_point t0;
  Clock::time_point prev;
  std::int64_t checks = 0;
  bool target = false;
  bool solved_feasible = false;
  std::mutex ptc_lock;
  const ob::PlannerTerminationCondition ptc([&] {
    std::unique_lock<std::mutex> held(ptc_lock, std::defer_lock);
    if (p.concurrent_ptc) held.lock();
    const Clock::time_point now = Clock::now();
    if (checks > 0) r.worst_iteration_s = std::max(r.worst_iteration_s, seconds(now - prev));
    prev = now;
    ++checks;
    const double t = seconds(now - t0);
    const double cost = p.best_cost();
    if (cost < kInf) {
      if (info.first_solution || p.simplify_max) {
        solved_feasible = true;
        return true;
      }
      rec.offer(t, cost);
      if (spec.stop_cost > 0 && cost <= spec.stop_cost) {
        target = true;
        return true;
      }
    }
    return t >= spec.budget_s;
  });

  const HeapCounts h0 = heap_counts();
  const double cpu0 = thread_cpu_seconds();
  t0 = Clock::now();
  prev = t0;
  const ob::PlannerStatus status = p.planner->solve(ptc);
  Clock::time_point t_end = Clock::now();
  // RRTConnect+simplify: its first path is a point of the trace; the simplified one another,
  // at the moment simplifyMax returns (it is part of the run's time).
  if (p.simplify_max && status == ob::PlannerStatus::EXACT_SOLUTION) {
    auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
    if (path) {
      rec.offer(seconds(t_end - t0), path->length());
      og::PathSimplifier simplifier(si, pdef->getGoal(), pdef->getOptimizationObjective());
      simplifier.simplifyMax(*path);
      t_end = Clock::now();
      rec.offer(seconds(t_end - t0), path->length());
    }
  }
  // APS's planner thread may publish a last path after the condition's final reading.
  if (p.concurrent_ptc) rec.offer(seconds(t_end - t0), published_cost(pdef));
  const HeapCounts h1 = heap_counts();
  r.cpu_s = thread_cpu_seconds() - cpu0;
  (void)solved_feasible;

  r.elapsed_s = seconds(t_end - t0);
  r.allocations = h1.allocations - h0.allocations;
  r.iterations = p.iterations ? p.iterations() : checks;
  ob::PlannerData data(si);
  p.planner->getPlannerData(data);
  r.vertices = static_cast<std::int64_t>(data.numVertices());
  r.bytes_per_vertex = r.vertices > 0 ? static_cast<double>(h1.live_bytes - h0.live_bytes) /
                                            static_cast<double>(r.vertices)
                                      : 0;
  r.status = target ? "target" : status.asString();
  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    const auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
    const ompl_port::PathCheck check =
        path ? ompl_port::check_path<Dim>(world, *path, start, goal) : ompl_port::PathCheck{};
    r.final_cost = check.length;
    // RRTConnect and BiTRRT return at their first solution: that is when it was found.
    if (rec.best() == kInf) rec.offer(r.elapsed_s, check.length);
    rec.finish();
    r.path_ok = check.free && check.starts_at_start && check.ends_at_goal &&
                std::abs(check.length - rec.best()) <= kCostAgreement * check.length;
  } else {
    rec.finish();
    r.path_ok = rec.best() == kInf;  // an optimiser that saw a solution must return it
  }
  return r;
}

}  // namespace

const std::vector<PlannerInfo>& known_planners() {
  static const std::vector<PlannerInfo> planners = {
      {"ib-rrt-star", "ibrrt IB-RRT*", true, false},
      {"b-rrt-star", "ibrrt B-RRT*", true, false},
      {"rrt-star", "ibrrt RRT*", true, false},
      {"birrt", "ibrrt BiRRT", true, true},
      {"ib-rrt-star-informed", "ibrrt IB-RRT* (informed)", true, false, true},
      {"b-rrt-star-informed", "ibrrt B-RRT* (informed)", true, false, true},
      {"rrt-star-informed", "ibrrt RRT* (informed)", true, false, true},
      {"ib-rrt-star-tuned", "ibrrt IB-RRT* (tuned)", true, false, true, true},
      {"rrt-star-tuned", "ibrrt RRT* (tuned)", true, false, true, true},
      {"ib-rrt-star-4096", "ibrrt IB-RRT* (tuned, 4096 nodes)", true, false, true, true, 4096},
      {"rrt-star-4096", "ibrrt RRT* (tuned, 4096 nodes)", true, false, true, true, 4096},
      {"RRTstar", "OMPL RRT* (k-nearest)", false, false},
      {"RRTstar-rdisc", "OMPL RRT* (r-disc)", false, false},
      {"InformedRRTstar", "OMPL Informed RRT*", false, false},
      {"BITstar", "OMPL BIT*", false, false},
      {"RRTConnect", "OMPL RRTConnect", false, true},
      {"RRTConnect+simplify", "OMPL RRTConnect + simplifyMax", false, false},
      {"APS", "OMPL APS (RRTConnect)", false, false},
      {"BiTRRT", "OMPL BiTRRT", false, true},
  };
  return planners;
}

const PlannerInfo* find_planner(const std::string& name) {
  for (const PlannerInfo& p : known_planners()) {
    if (name == p.name) return &p;
  }
  return nullptr;
}

double RunResult::cost_at(double t) const {
  double c = kInf;
  for (const CostEvent& e : trace) {
    if (e.t > t) break;
    c = e.cost;
  }
  return c;
}

template <int Dim>
RunResult run_planner(const PlannerInfo& planner, const World<Dim>& world, const Vec<Dim>& start,
                      const Vec<Dim>& goal, const RunSpec& spec) {
  if (!planner.library) return run_ompl<Dim>(planner, world, start, goal, spec);
  std::string name = planner.name;
  // Drop -informed, -tuned, -4096.
  if (const auto at = name.find("-star"); at != std::string::npos) name.resize(at + 5);
  if (name == "ib-rrt-star") return run_library<IbRrtStar, Dim>(planner, world, start, goal, spec);
  if (name == "b-rrt-star") return run_library<BRrtStar, Dim>(planner, world, start, goal, spec);
  if (name == "rrt-star") return run_library<RrtStar, Dim>(planner, world, start, goal, spec);
  return run_library<BiRrt, Dim>(planner, world, start, goal, spec);
}

template RunResult run_planner<2>(const PlannerInfo&, const World<2>&, const Vec<2>&, const Vec<2>&,
                                  const RunSpec&);
template RunResult run_planner<3>(const PlannerInfo&, const World<3>&, const Vec<3>&, const Vec<3>&,
                                  const RunSpec&);

}  // namespace ibrrt::vs_ompl
