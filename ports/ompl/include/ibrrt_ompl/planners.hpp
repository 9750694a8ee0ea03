// ibrrt OMPL port — ibrrt's planners as ompl::base::Planner, for OMPL users' own code and
// benchmarks (ompl::tools::Benchmark, Planner Arena):
//
//   auto si = ibrrt::ompl_port::make_space_information(world);   // adapter.hpp
//   auto planner = std::make_shared<ibrrt::ompl_port::IbRrtStarPlanner>(si);
//   planner->setProblemDefinition(ibrrt::ompl_port::make_problem(si, start, goal));
//   planner->setup();
//   planner->solve(1.0);   // anytime: a further solve() continues the same trees
//
// They plan with the World behind the SpaceInformation (make_space_information), not with
// OMPL's checkers, so the SpaceInformation must be one made by the adapter (setup() warns and
// solve() returns ABORT otherwise). The goal must be sampleable: its first sample is the goal
// point, and every path returned ends exactly there. Memory is ibrrt's: one buffer of
// PlannerBase<Dim>::bytes_required(params) bytes, allocated at the first solve() after setup()
// or clear(); step() itself never allocates.
//
// Named parameters (Planner::params()): max_nodes, max_neighbours, gamma (0: ibrrt's default),
// range (max_edge_length; 0: unlimited), extend_step, sample_attempts, informed
// (Sampling::informed), seed (0: drawn from OMPL's RNG at each initialisation, so
// ompl::RNG::setSeed makes runs repeatable). Progress properties: iterations, nodes, best cost.
// ompl::tools::Benchmark reads them from its own thread while solve() runs, so solve() publishes
// them in atomics after every step and the properties read only those.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/util/RandomNumbers.h>

#include "ibrrt/ibrrt.hpp"

namespace ibrrt::ompl_port {

namespace ob = ::ompl::base;

template <template <int> class Algorithm>
class LibraryPlanner : public ob::Planner {
 public:
  explicit LibraryPlanner(const ob::SpaceInformationPtr& si);
  ~LibraryPlanner() override;
  LibraryPlanner(const LibraryPlanner&) = delete;
  LibraryPlanner& operator=(const LibraryPlanner&) = delete;

  void setup() override;
  // Runs ibrrt's step() until ptc, the objective's threshold (optimising planners) or the first
  // solution (BiRRT), or the node budget. EXACT_SOLUTION, TIMEOUT (no path yet), INVALID_START,
  // INVALID_GOAL, UNRECOGNIZED_GOAL_TYPE, or ABORT (not an adapter SpaceInformation, bad
  // parameters).
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override;
  using ob::Planner::solve;  // solve(seconds), solve(condition, period)
  void clear() override;
  // A new problem starts afresh (the trees belong to the old start and goal).
  void setProblemDefinition(const ob::ProblemDefinitionPtr& pdef) override;
  // Both trees: start-tree vertices tagged 1, goal-tree vertices 2, edges towards the leaves in
  // the start tree and towards the root in the goal tree (as RRTConnect does).
  void getPlannerData(ob::PlannerData& data) const override;

  // The ibrrt parameters used at the next initialisation (after clear()).
  const Params& library_params() const { return library_params_; }
  void set_library_params(const Params& p) { library_params_ = p; }

  // The current run (0 / infinity before the first solve()).
  std::int64_t iterations() const;
  std::int32_t node_count() const;
  double best_cost() const;
  std::size_t storage_bytes() const { return storage_bytes_; }

 private:
  template <int Dim>
  ob::PlannerStatus solve_in(Algorithm<Dim>& algorithm, const ob::PlannerTerminationCondition& ptc);
  template <int Dim>
  void planner_data_in(const Algorithm<Dim>& algorithm, ob::PlannerData& data) const;
  template <int Dim>
  ob::PlannerStatus initialise(Algorithm<Dim>& algorithm);
  void free_data_states() const;
  template <int Dim>
  void publish_progress(const Algorithm<Dim>& algorithm);

  // OMPL's named-parameter accessors.
  void set_max_nodes(int v) { library_params_.max_nodes = v; }
  int get_max_nodes() const { return library_params_.max_nodes; }
  void set_max_neighbours(int v) { library_params_.max_neighbours = v; }
  int get_max_neighbours() const { return library_params_.max_neighbours; }
  void set_gamma(double v) { library_params_.gamma = static_cast<Scalar>(v); }
  double get_gamma() const { return static_cast<double>(library_params_.gamma); }
  void set_range(double v);
  double get_range() const;
  void set_extend_step(double v) { library_params_.extend_step = static_cast<Scalar>(v); }
  double get_extend_step() const { return static_cast<double>(library_params_.extend_step); }
  void set_sample_attempts(int v) { library_params_.sample_attempts = v; }
  int get_sample_attempts() const { return library_params_.sample_attempts; }
  void set_informed(bool v) {
    library_params_.sampling = v ? Sampling::informed : Sampling::uniform;
  }
  bool get_informed() const { return library_params_.sampling == Sampling::informed; }
  void set_seed(std::uint64_t v) { seed_ = v; }
  std::uint64_t get_seed() const { return seed_; }

  Params library_params_{};
  std::uint64_t seed_ = 0;  // 0: draw one from rng_ at each initialisation
  ::ompl::RNG rng_;
  std::unique_ptr<Algorithm<2>> planner2_;
  std::unique_ptr<Algorithm<3>> planner3_;
  std::vector<std::byte>
      storage_;  // over-allocated by kStorageAlignment, used from an aligned offset
  std::size_t storage_bytes_ = 0;
  bool initialised_ = false;
  // What the progress properties report, written by solve() and read by any thread.
  std::atomic<std::int64_t> progress_iterations_{0};
  std::atomic<std::int32_t> progress_nodes_{0};
  std::atomic<double> progress_best_cost_{std::numeric_limits<double>::infinity()};
  // Intermediate-solution reports and planner data need OMPL states; allocated only then.
  std::vector<ob::State*> report_states_;
  mutable std::vector<ob::State*> data_states_;
};

using RrtStarPlanner = LibraryPlanner<RrtStar>;
using BRrtStarPlanner = LibraryPlanner<BRrtStar>;
using IbRrtStarPlanner = LibraryPlanner<IbRrtStar>;
using BiRrtPlanner = LibraryPlanner<BiRrt>;

}  // namespace ibrrt::ompl_port
