// ibrrt OMPL port — ibrrt's planners behind ompl::base::Planner (see planners.hpp).
#include "ibrrt_ompl/planners.hpp"

#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "ibrrt_ompl/adapter.hpp"

namespace ibrrt::ompl_port {
namespace {

// OMPL-style names (Benchmark logs them as geometric_<name>).
std::string ompl_name(const char* library_name) {
  const std::string n = library_name;
  if (n == "rrt-star") return "ibrrt_RRTstar";
  if (n == "b-rrt-star") return "ibrrt_BRRTstar";
  if (n == "ib-rrt-star") return "ibrrt_IBRRTstar";
  if (n == "birrt") return "ibrrt_BiRRT";
  return "ibrrt_" + n;
}

template <template <int> class Algorithm>
constexpr bool kOptimising = !std::is_same_v<Algorithm<2>, BiRrt<2>>;

int state_dimension(const ob::SpaceInformationPtr& si) {
  return static_cast<int>(si->getStateDimension());
}

}  // namespace

template <template <int> class Algorithm>
LibraryPlanner<Algorithm>::LibraryPlanner(const ob::SpaceInformationPtr& si)
    : ob::Planner(si, ompl_name(Algorithm<2>::kName)) {
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
  specs_.approximateSolutions = false;
  specs_.optimizingPaths = kOptimising<Algorithm>;
  specs_.canReportIntermediateSolutions = true;
  specs_.directed = false;
  specs_.multithreaded = false;

  declareParam<int>("max_nodes", this, &LibraryPlanner::set_max_nodes,
                    &LibraryPlanner::get_max_nodes, "2:1:268435456");
  declareParam<int>("max_neighbours", this, &LibraryPlanner::set_max_neighbours,
                    &LibraryPlanner::get_max_neighbours, "1:1:4096");
  declareParam<double>("gamma", this, &LibraryPlanner::set_gamma, &LibraryPlanner::get_gamma,
                       "0.:1.:10000.");
  declareParam<double>("range", this, &LibraryPlanner::set_range, &LibraryPlanner::get_range,
                       "0.:1.:10000.");
  declareParam<double>("extend_step", this, &LibraryPlanner::set_extend_step,
                       &LibraryPlanner::get_extend_step, "0.:1.:10000.");
  declareParam<int>("sample_attempts", this, &LibraryPlanner::set_sample_attempts,
                    &LibraryPlanner::get_sample_attempts, "1:1:1000");
  declareParam<bool>("informed", this, &LibraryPlanner::set_informed, &LibraryPlanner::get_informed,
                     "0,1");
  declareParam<std::uint64_t>("seed", this, &LibraryPlanner::set_seed, &LibraryPlanner::get_seed);

  addPlannerProgressProperty("iterations INTEGER", [this] {
    return std::to_string(progress_iterations_.load(std::memory_order_relaxed));
  });
  addPlannerProgressProperty("nodes INTEGER", [this] {
    return std::to_string(progress_nodes_.load(std::memory_order_relaxed));
  });
  addPlannerProgressProperty("best cost REAL", [this] {
    return std::to_string(progress_best_cost_.load(std::memory_order_relaxed));
  });
}

template <template <int> class Algorithm>
LibraryPlanner<Algorithm>::~LibraryPlanner() {
  free_data_states();
  for (ob::State* s : report_states_) si_->freeState(s);
}

template <template <int> class Algorithm>
void LibraryPlanner<Algorithm>::set_range(double v) {
  library_params_.max_edge_length = v > 0 ? static_cast<Scalar>(v) : kInfinity;
}

template <template <int> class Algorithm>
double LibraryPlanner<Algorithm>::get_range() const {
  return library_params_.max_edge_length == kInfinity
             ? 0.0
             : static_cast<double>(library_params_.max_edge_length);
}

template <template <int> class Algorithm>
void LibraryPlanner<Algorithm>::setup() {
  ob::Planner::setup();
  const int dim = state_dimension(si_);
  const bool ours =
      (dim == 2 && world_of<2>(*si_) != nullptr) || (dim == 3 && world_of<3>(*si_) != nullptr);
  if (!ours) {
    OMPL_ERROR("%s: the SpaceInformation must come from ibrrt::ompl_port::make_space_information",
               getName().c_str());
  }
}

template <template <int> class Algorithm>
void LibraryPlanner<Algorithm>::clear() {
  ob::Planner::clear();
  planner2_.reset();
  planner3_.reset();
  initialised_ = false;
  progress_iterations_.store(0, std::memory_order_relaxed);
  progress_nodes_.store(0, std::memory_order_relaxed);
  progress_best_cost_.store(std::numeric_limits<double>::infinity(), std::memory_order_relaxed);
  free_data_states();
}

template <template <int> class Algorithm>
template <int Dim>
void LibraryPlanner<Algorithm>::publish_progress(const Algorithm<Dim>& algorithm) {
  progress_iterations_.store(algorithm.iterations(), std::memory_order_relaxed);
  progress_nodes_.store(algorithm.node_count(), std::memory_order_relaxed);
  progress_best_cost_.store(algorithm.has_solution() ? static_cast<double>(algorithm.best_cost())
                                                     : std::numeric_limits<double>::infinity(),
                            std::memory_order_relaxed);
}

template <template <int> class Algorithm>
void LibraryPlanner<Algorithm>::setProblemDefinition(const ob::ProblemDefinitionPtr& pdef) {
  ob::Planner::setProblemDefinition(pdef);
  planner2_.reset();
  planner3_.reset();
  initialised_ = false;
}

template <template <int> class Algorithm>
void LibraryPlanner<Algorithm>::free_data_states() const {
  for (ob::State* s : data_states_) si_->freeState(s);
  data_states_.clear();
}

template <template <int> class Algorithm>
std::int64_t LibraryPlanner<Algorithm>::iterations() const {
  if (planner2_) return planner2_->iterations();
  if (planner3_) return planner3_->iterations();
  return 0;
}

template <template <int> class Algorithm>
std::int32_t LibraryPlanner<Algorithm>::node_count() const {
  if (planner2_) return planner2_->node_count();
  if (planner3_) return planner3_->node_count();
  return 0;
}

template <template <int> class Algorithm>
double LibraryPlanner<Algorithm>::best_cost() const {
  if (planner2_ && planner2_->has_solution()) return static_cast<double>(planner2_->best_cost());
  if (planner3_ && planner3_->has_solution()) return static_cast<double>(planner3_->best_cost());
  return std::numeric_limits<double>::infinity();
}

template <template <int> class Algorithm>
ob::PlannerStatus LibraryPlanner<Algorithm>::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  const int dim = state_dimension(si_);
  if (dim == 2) {
    if (!planner2_) planner2_ = std::make_unique<Algorithm<2>>();
    return solve_in(*planner2_, ptc);
  }
  if (dim == 3) {
    if (!planner3_) planner3_ = std::make_unique<Algorithm<3>>();
    return solve_in(*planner3_, ptc);
  }
  OMPL_ERROR("%s: ibrrt plans in R^2 or R^3, not R^%d", getName().c_str(), dim);
  return ob::PlannerStatus::ABORT;
}

template <template <int> class Algorithm>
template <int Dim>
ob::PlannerStatus LibraryPlanner<Algorithm>::initialise(Algorithm<Dim>& algorithm) {
  const World<Dim>* world = world_of<Dim>(*si_);
  if (world == nullptr) {
    OMPL_ERROR("%s: not an ibrrt::ompl_port SpaceInformation", getName().c_str());
    return ob::PlannerStatus::ABORT;
  }
  const ob::State* start = pis_.nextStart();
  if (start == nullptr) return ob::PlannerStatus::INVALID_START;
  auto* goal = dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get());
  if (goal == nullptr || !goal->canSample()) return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  if (goal->maxSampleCount() > 1) {
    OMPL_WARN("%s: ibrrt plans to one goal point; the goal's first sample is used",
              getName().c_str());
  }
  ob::State* g = si_->allocState();
  goal->sampleGoal(g);
  const Vec<Dim> goal_point = to_vec<Dim>(g);
  si_->freeState(g);

  Params p = library_params_;
  p.seed = seed_ != 0
               ? seed_
               : static_cast<std::uint64_t>(rng_.uniformInt(1, std::numeric_limits<int>::max()));
  if (validate(p) != Status::ok) {
    OMPL_ERROR("%s: parameters out of range", getName().c_str());
    return ob::PlannerStatus::ABORT;
  }
  storage_bytes_ = Algorithm<Dim>::bytes_required(p);
  storage_.assign(storage_bytes_ + kStorageAlignment, std::byte{0});
  void* raw = storage_.data();
  std::size_t space = storage_.size();
  void* aligned = std::align(kStorageAlignment, storage_bytes_, raw, space);
  const Status s =
      algorithm.init(p, *world, to_vec<Dim>(start), goal_point, aligned, storage_bytes_);
  switch (s) {
    case Status::ok:
      initialised_ = true;
      return ob::PlannerStatus::UNKNOWN;
    case Status::invalid_start:
      return ob::PlannerStatus::INVALID_START;
    case Status::invalid_goal:
      return ob::PlannerStatus::INVALID_GOAL;
    default:
      OMPL_ERROR("%s: init failed: %s", getName().c_str(), to_string(s));
      return ob::PlannerStatus::ABORT;
  }
}

template <template <int> class Algorithm>
template <int Dim>
ob::PlannerStatus LibraryPlanner<Algorithm>::solve_in(Algorithm<Dim>& algorithm,
                                                      const ob::PlannerTerminationCondition& ptc) {
  if (!initialised_) {
    const ob::PlannerStatus s = initialise(algorithm);
    if (!initialised_) return s;
  }
  const auto& objective = pdef_->getOptimizationObjective();
  const auto& report = pdef_->getIntermediateSolutionCallback();
  const bool optimising = kOptimising<Algorithm>;
  auto done = [&](double cost) {
    if (!algorithm.has_solution()) return false;
    if (!optimising) return true;
    return objective && objective->isSatisfied(ob::Cost(cost));
  };
  Scalar reported = algorithm.best_cost();
  std::vector<Vec<Dim>> path_points;
  while (!done(static_cast<double>(algorithm.best_cost())) && !ptc) {
    const Status s = algorithm.step();
    publish_progress(algorithm);
    if (s == Status::node_budget_reached) {
      OMPL_INFORM("%s: node budget (%d) reached", getName().c_str(), algorithm.max_nodes());
      break;
    }
    if (s != Status::ok) {
      OMPL_ERROR("%s: step failed: %s", getName().c_str(), to_string(s));
      return ob::PlannerStatus::ABORT;
    }
    if (report && algorithm.best_cost() < reported) {
      reported = algorithm.best_cost();
      path_points.resize(static_cast<std::size_t>(algorithm.best_path_size()));
      std::int32_t n = 0;
      (void)algorithm.best_path(path_points.data(), static_cast<std::int32_t>(path_points.size()),
                                &n);
      while (report_states_.size() < path_points.size())
        report_states_.push_back(si_->allocState());
      std::vector<const ob::State*> states(path_points.size());
      for (std::size_t i = 0; i < path_points.size(); ++i) {
        to_state<Dim>(path_points[i], report_states_[i]);
        states[i] = report_states_[i];
      }
      report(this, states, ob::Cost(static_cast<double>(reported)));
    }
  }
  if (!algorithm.has_solution()) return ob::PlannerStatus::TIMEOUT;

  path_points.resize(static_cast<std::size_t>(algorithm.best_path_size()));
  std::int32_t n = 0;
  (void)algorithm.best_path(path_points.data(), static_cast<std::int32_t>(path_points.size()), &n);
  auto path = std::make_shared<og::PathGeometric>(si_);
  ob::State* scratch = si_->allocState();
  for (std::int32_t i = 0; i < n; ++i) {
    to_state<Dim>(path_points[static_cast<std::size_t>(i)], scratch);
    path->append(scratch);  // copies
  }
  si_->freeState(scratch);
  ob::PlannerSolution solution(path);
  solution.setPlannerName(getName());
  if (objective) solution.setOptimized(objective, path->cost(objective), done(best_cost()));
  pdef_->addSolutionPath(solution);
  return ob::PlannerStatus::EXACT_SOLUTION;
}

template <template <int> class Algorithm>
void LibraryPlanner<Algorithm>::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  if (planner2_) planner_data_in(*planner2_, data);
  if (planner3_) planner_data_in(*planner3_, data);
}

template <template <int> class Algorithm>
template <int Dim>
void LibraryPlanner<Algorithm>::planner_data_in(const Algorithm<Dim>& algorithm,
                                                ob::PlannerData& data) const {
  if (!algorithm.initialized()) return;
  free_data_states();
  const TreeView<Dim> view = algorithm.tree_view();
  const auto n = static_cast<std::size_t>(view.size());
  data_states_.reserve(n);
  std::vector<unsigned> index(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto node = static_cast<NodeIndex>(i);
    ob::State* s = si_->allocState();
    to_state<Dim>(view.position(node), s);
    data_states_.push_back(s);
    const ob::PlannerDataVertex v(s, view.tree(node) + 1);
    if (view.parent(node) == kNoNode && view.tree(node) == kStartTree) {
      index[i] = data.addStartVertex(v);
    } else if (view.position(node) == algorithm.goal()) {
      index[i] = data.addGoalVertex(v);
    } else {
      index[i] = data.addVertex(v);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const NodeIndex parent = view.parent(static_cast<NodeIndex>(i));
    if (parent == kNoNode) continue;
    const auto p = static_cast<std::size_t>(parent);
    if (view.tree(static_cast<NodeIndex>(i)) == kStartTree) {
      data.addEdge(index[p], index[i]);
    } else {
      data.addEdge(index[i], index[p]);
    }
  }
}

template class LibraryPlanner<RrtStar>;
template class LibraryPlanner<BRrtStar>;
template class LibraryPlanner<IbRrtStar>;
template class LibraryPlanner<BiRrt>;

}  // namespace ibrrt::ompl_port
