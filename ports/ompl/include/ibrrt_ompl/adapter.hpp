// ibrrt OMPL port — an ibrrt World as OMPL's validity checker and motion validator, and the
// problem (start, goal point, path length) as an OMPL ProblemDefinition.
//
// Exactness: isValid() is World::state_free and checkMotion() is World::motion_free, the exact
// test of the robot swept along the segment; no resolution and no discretisation are involved.
// The World works in ibrrt::Scalar (float): an OMPL state (double) is tested at its nearest
// float. Paths are validated on those same float points, so the adapter and the World agree
// by construction; costs are OMPL's own (double) path lengths.
//
// The goal is a point. OMPL's GoalRegion::isSatisfied is `distance < threshold`, so a GoalState
// with threshold 0 is never satisfied, and one with a positive threshold accepts vertices near
// the goal (the path would then end off the goal). ExactGoalState is satisfied by the goal state
// alone (distance 0) and samples exactly that state: the tree planners insert the goal itself
// as a vertex (RRT*'s goal bias, BIT*'s goal sample, RRTConnect's and BiTRRT's goal tree root), so
// every solution ends exactly at the goal and its reported cost is that of such a path.
#pragma once

#include <memory>
#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include "ibrrt/world.hpp"

namespace ibrrt::ompl_port {

namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;

// An OMPL real-vector state as an ibrrt point (each coordinate rounded to Scalar), and back.
template <int Dim>
Vec<Dim> to_vec(const ob::State* state) {
  const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  Vec<Dim> x;
  for (int i = 0; i < Dim; ++i) x[i] = static_cast<Scalar>(v[i]);
  return x;
}

template <int Dim>
void to_state(const Vec<Dim>& x, ob::State* state) {
  double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  for (int i = 0; i < Dim; ++i) v[i] = static_cast<double>(x[i]);
}

// World::state_free. The World must outlive the checker.
template <int Dim>
class WorldValidityChecker : public ob::StateValidityChecker {
 public:
  WorldValidityChecker(const ob::SpaceInformationPtr& si, const World<Dim>& world)
      : ob::StateValidityChecker(si), world_(world) {}
  bool isValid(const ob::State* state) const override {
    return world_.state_free(to_vec<Dim>(state));
  }
  const World<Dim>& world() const { return world_; }

 private:
  const World<Dim>& world_;
};

// World::motion_free on the segment between the two states.
template <int Dim>
class WorldMotionValidator : public ob::MotionValidator {
 public:
  WorldMotionValidator(const ob::SpaceInformationPtr& si, const World<Dim>& world)
      : ob::MotionValidator(si), world_(world) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override;
  // For the planners that ask how far a blocked motion gets (RRTConnect and the RRT* family do
  // not): the free prefixes of a segment are nested, so bisection on the exact test finds a
  // free prefix [0, t] with t within 2^-kBisectionSteps of the largest; lastValid is its end.
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override;

  static constexpr int kBisectionSteps = 30;

 private:
  const World<Dim>& world_;
};

// Satisfied only by the goal state itself; sampling returns exactly that state (see the top).
class ExactGoalState : public ob::GoalState {
 public:
  explicit ExactGoalState(const ob::SpaceInformationPtr& si) : ob::GoalState(si) {}
  using ob::GoalState::isSatisfied;
  bool isSatisfied(const ob::State* state, double* distance) const override;
};

// A real-vector space over the World's bounds, with the two checkers above, set up. The World
// must outlive the returned object (and every planner using it).
template <int Dim>
ob::SpaceInformationPtr make_space_information(const World<Dim>& world);

// start -> goal (an ExactGoalState) with the path-length objective, whose cost threshold is 0
// so that no optimising planner stops before its termination condition.
template <int Dim>
ob::ProblemDefinitionPtr make_problem(const ob::SpaceInformationPtr& si, const Vec<Dim>& start,
                                      const Vec<Dim>& goal);

// The World behind a SpaceInformation made by make_space_information, or nullptr.
template <int Dim>
const World<Dim>* world_of(const ob::SpaceInformation& si);

// What an OMPL path is, judged by the World: free (every state and segment), where it starts
// and ends, and its length (summed in double over OMPL's states).
struct PathCheck {
  bool free = false;
  bool starts_at_start = false;  // the first state equals start exactly
  bool ends_at_goal = false;     // the last state equals goal exactly
  double length = 0;
  std::size_t states = 0;
};
template <int Dim>
PathCheck check_path(const World<Dim>& world, const og::PathGeometric& path, const Vec<Dim>& start,
                     const Vec<Dim>& goal);

}  // namespace ibrrt::ompl_port
