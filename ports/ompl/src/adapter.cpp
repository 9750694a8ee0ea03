// ibrrt OMPL port — the World behind OMPL's checks (see adapter.hpp).
#include "ibrrt_ompl/adapter.hpp"

#include <cmath>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

namespace ibrrt::ompl_port {

template <int Dim>
bool WorldMotionValidator<Dim>::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const bool free = world_.motion_free(to_vec<Dim>(s1), to_vec<Dim>(s2));
  if (free) {
    ++valid_;
  } else {
    ++invalid_;
  }
  return free;
}

template <int Dim>
bool WorldMotionValidator<Dim>::checkMotion(const ob::State* s1, const ob::State* s2,
                                            std::pair<ob::State*, double>& last_valid) const {
  const Vec<Dim> a = to_vec<Dim>(s1);
  const Vec<Dim> b = to_vec<Dim>(s2);
  if (world_.motion_free(a, b)) {
    ++valid_;
    return true;
  }
  ++invalid_;
  // Invariant: the prefix to lo is free (lo = 0: the start state alone, assumed valid as OMPL
  // does), the prefix to hi is not. The point tested is the one reported.
  double lo = 0;
  double hi = 1;
  for (int i = 0; i < kBisectionSteps; ++i) {
    const double mid = 0.5 * (lo + hi);
    const Vec<Dim> m = a + static_cast<Scalar>(mid) * (b - a);
    if (world_.motion_free(a, m)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  if (last_valid.first != nullptr) {
    to_state<Dim>(Vec<Dim>(a + static_cast<Scalar>(lo) * (b - a)), last_valid.first);
  }
  last_valid.second = lo;
  return false;
}

bool ExactGoalState::isSatisfied(const ob::State* state, double* distance) const {
  const double d = distanceGoal(state);
  if (distance != nullptr) *distance = d;
  return d == 0.0;
}

template <int Dim>
ob::SpaceInformationPtr make_space_information(const World<Dim>& world) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(Dim);
  ob::RealVectorBounds bounds(Dim);
  for (int i = 0; i < Dim; ++i) {
    const auto k = static_cast<unsigned>(i);
    bounds.setLow(k, static_cast<double>(world.bounds().lo[i]));
    bounds.setHigh(k, static_cast<double>(world.bounds().hi[i]));
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<WorldValidityChecker<Dim>>(si, world));
  si->setMotionValidator(std::make_shared<WorldMotionValidator<Dim>>(si, world));
  si->setup();
  return si;
}

template <int Dim>
ob::ProblemDefinitionPtr make_problem(const ob::SpaceInformationPtr& si, const Vec<Dim>& start,
                                      const Vec<Dim>& goal) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> s(si);
  to_state<Dim>(start, s.get());
  pdef->addStartState(s);
  auto g = std::make_shared<ExactGoalState>(si);
  ob::ScopedState<> gs(si);
  to_state<Dim>(goal, gs.get());
  g->setState(gs);
  pdef->setGoal(g);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  objective->setCostThreshold(ob::Cost(0.0));
  pdef->setOptimizationObjective(objective);
  return pdef;
}

template <int Dim>
const World<Dim>* world_of(const ob::SpaceInformation& si) {
  const auto* checker =
      dynamic_cast<const WorldValidityChecker<Dim>*>(si.getStateValidityChecker().get());
  return checker != nullptr ? &checker->world() : nullptr;
}

namespace {
const double* values(const ob::State* s) {
  return s->as<ob::RealVectorStateSpace::StateType>()->values;
}
}  // namespace

template <int Dim>
PathCheck check_path(const World<Dim>& world, const og::PathGeometric& path, const Vec<Dim>& start,
                     const Vec<Dim>& goal) {
  PathCheck r;
  r.states = path.getStateCount();
  if (r.states == 0) return r;
  auto state = [&path](std::size_t i) -> const ob::State* {
    return path.getState(static_cast<unsigned>(i));
  };
  auto exactly = [](const ob::State* s, const Vec<Dim>& p) {
    const double* v = values(s);
    for (int i = 0; i < Dim; ++i) {
      if (v[i] != static_cast<double>(p[i])) return false;
    }
    return true;
  };
  r.starts_at_start = exactly(state(0), start);
  r.ends_at_goal = exactly(state(r.states - 1), goal);
  r.free = world.state_free(to_vec<Dim>(state(0)));
  for (std::size_t i = 1; i < r.states; ++i) {
    const double* p = values(state(i - 1));
    const double* q = values(state(i));
    double d2 = 0;
    for (int k = 0; k < Dim; ++k) d2 += (q[k] - p[k]) * (q[k] - p[k]);
    r.length += std::sqrt(d2);
    r.free = r.free && world.motion_free(to_vec<Dim>(state(i - 1)), to_vec<Dim>(state(i)));
  }
  return r;
}

template class WorldMotionValidator<2>;
template class WorldMotionValidator<3>;
template ob::SpaceInformationPtr make_space_information<2>(const World<2>&);
template ob::SpaceInformationPtr make_space_information<3>(const World<3>&);
template ob::ProblemDefinitionPtr make_problem<2>(const ob::SpaceInformationPtr&, const Vec<2>&,
                                                  const Vec<2>&);
template ob::ProblemDefinitionPtr make_problem<3>(const ob::SpaceInformationPtr&, const Vec<3>&,
                                                  const Vec<3>&);
template const World<2>* world_of<2>(const ob::SpaceInformation&);
template const World<3>* world_of<3>(const ob::SpaceInformation&);
template PathCheck check_path<2>(const World<2>&, const og::PathGeometric&, const Vec<2>&,
                                 const Vec<2>&);
template PathCheck check_path<3>(const World<3>&, const og::PathGeometric&, const Vec<3>&,
                                 const Vec<3>&);

}  // namespace ibrrt::ompl_port
