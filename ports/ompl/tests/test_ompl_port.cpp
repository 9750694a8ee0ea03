// ports/ompl: the adapter's checks are the World's; ibrrt's planners work as OMPL planners; an
// OMPL planner through the adapter returns a path the World accepts; a Benchmark log is written.
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include "ibrrt_ompl/adapter.hpp"
#include "ibrrt_ompl/planners.hpp"
#include "scene/world_builder.hpp"

namespace {

namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;
using namespace ibrrt;
using namespace ibrrt::ompl_port;

constexpr double kClutteredAOptimum = 92.4647;  // builtin:cluttered-a's "# optimum"

template <int Dim>
struct Scene {
  host::SceneDesc desc;
  host::HostWorld<Dim> world;
  Vec<Dim> start, goal;
  explicit Scene(const char* name) {
    host::SceneLines lines;
    host::SceneError err;
    REQUIRE_MESSAGE(host::load_scene(name, desc, lines, err), err.to_string());
    REQUIRE(desc.dim == Dim);
    REQUIRE_MESSAGE(host::build_world<Dim>(desc, lines, world, err), err.to_string());
    start = host::to_vec<Dim>(desc.start);
    goal = host::to_vec<Dim>(desc.goal);
  }
};

// A point uniform in the bounds grown by 10 % on every side (so some states are out of bounds).
template <int Dim>
Vec<Dim> random_point(const World<Dim>& w, std::mt19937_64& rng) {
  Vec<Dim> x;
  for (int i = 0; i < Dim; ++i) {
    const double lo = static_cast<double>(w.bounds().lo[i]);
    const double hi = static_cast<double>(w.bounds().hi[i]);
    const double pad = 0.1 * (hi - lo);
    x[i] = static_cast<Scalar>(std::uniform_real_distribution<double>(lo - pad, hi + pad)(rng));
  }
  return x;
}

template <int Dim>
void check_adapter(const char* scene_name) {
  CAPTURE(scene_name);
  Scene<Dim> scene(scene_name);
  const World<Dim>& world = scene.world;
  const ob::SpaceInformationPtr si = make_space_information(world);
  REQUIRE(world_of<Dim>(*si) == &world);
  ob::ScopedState<> a(si), b(si), last(si);
  std::mt19937_64 rng(7);

  int valid = 0, invalid = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec<Dim> x = random_point(world, rng);
    to_state<Dim>(x, a.get());
    REQUIRE(to_vec<Dim>(a.get()) == x);  // floats survive the round trip through double
    const bool free = world.state_free(x);
    CHECK(si->isValid(a.get()) == free);
    (free ? valid : invalid)++;
  }
  CHECK(valid > 300);
  CHECK(invalid > 300);

  int free_motions = 0, blocked = 0;
  const double extent = static_cast<double>((world.bounds().hi - world.bounds().lo).norm());
  for (int i = 0; i < 3000; ++i) {
    const Vec<Dim> x = random_point(world, rng);
    Vec<Dim> y = random_point(world, rng);
    // Short, medium and long segments: a random direction scaled to 1 %, 10 % or the whole.
    const double scale = i % 3 == 0 ? 0.01 : (i % 3 == 1 ? 0.1 : 1.0);
    const Vec<Dim> dir = (y - x).normalized();
    if (scale < 1) y = x + dir * static_cast<Scalar>(scale * extent);
    to_state<Dim>(x, a.get());
    to_state<Dim>(y, b.get());
    const bool free = world.motion_free(x, y);
    CHECK(si->checkMotion(a.get(), b.get()) == free);
    (free ? free_motions : blocked)++;

    std::pair<ob::State*, double> last_valid(last.get(), -1.0);
    CHECK(si->getMotionValidator()->checkMotion(a.get(), b.get(), last_valid) == free);
    if (!free && world.state_free(x)) {
      // The reported prefix is free, and one a hair longer is not (bisection to 2^-30).
      REQUIRE(last_valid.second >= 0.0);
      REQUIRE(last_valid.second < 1.0);
      CHECK(world.motion_free(x, to_vec<Dim>(last.get())));
      const double beyond = std::min(1.0, last_valid.second + 1e-6);
      CHECK_FALSE(world.motion_free(x, Vec<Dim>(x + static_cast<Scalar>(beyond) * (y - x))));
    }
  }
  CHECK(free_motions > 300);
  CHECK(blocked > 300);
}

TEST_CASE("the adapter's state and motion checks are World::state_free and motion_free") {
  check_adapter<2>("builtin:cluttered-a");
  check_adapter<2>("builtin:shapes-2d");  // disc robot, every obstacle kind
  check_adapter<3>("builtin:barriers-3d");
}

TEST_CASE("the exact goal is satisfied by the goal state alone and samples exactly it") {
  Scene<2> scene("builtin:cluttered-a");
  const ob::SpaceInformationPtr si = make_space_information(scene.world);
  const ob::ProblemDefinitionPtr pdef = make_problem<2>(si, scene.start, scene.goal);
  const auto* goal = dynamic_cast<const ExactGoalState*>(pdef->getGoal().get());
  REQUIRE(goal != nullptr);
  ob::ScopedState<> s(si);
  goal->sampleGoal(s.get());
  CHECK(to_vec<2>(s.get()) == scene.goal);
  double d = -1;
  CHECK(goal->isSatisfied(s.get(), &d));
  CHECK(d == 0.0);
  s[0] = std::nextafter(s[0], 1e9);  // one double ulp away
  CHECK_FALSE(goal->isSatisfied(s.get(), &d));
  CHECK(d > 0.0);
  CHECK(goal->maxSampleCount() == 1);
}

template <class P>
void check_library_planner(double min_cost) {
  Scene<2> scene("builtin:cluttered-a");
  const ob::SpaceInformationPtr si = make_space_information(scene.world);
  const ob::ProblemDefinitionPtr pdef = make_problem<2>(si, scene.start, scene.goal);
  auto planner = std::make_shared<P>(si);
  CAPTURE(planner->getName());
  REQUIRE(planner->params().setParam("seed", "3"));
  REQUIRE(planner->params().setParam("max_nodes", "200000"));
  CHECK(planner->library_params().max_nodes == 200000);
  planner->setProblemDefinition(pdef);
  planner->setup();

  // Until a solution and 3000 iterations (60 s at most: a loaded machine is not a failure).
  const auto deadline = ob::timedPlannerTerminationCondition(60.0);
  auto enough = [&](std::int64_t iterations) {
    return ob::PlannerTerminationCondition([&, iterations] {
      return deadline() || (planner->best_cost() < std::numeric_limits<double>::infinity() &&
                            planner->iterations() >= iterations);
    });
  };
  REQUIRE(planner->solve(enough(3000)) == ob::PlannerStatus::EXACT_SOLUTION);
  auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
  REQUIRE(path != nullptr);
  PathCheck check = check_path<2>(scene.world, *path, scene.start, scene.goal);
  CHECK(check.free);
  CHECK(check.starts_at_start);
  CHECK(check.ends_at_goal);
  CHECK(check.length >= min_cost * (1 - 1e-5));
  CHECK(std::abs(check.length - planner->best_cost()) <= 1e-4 * check.length);

  // Anytime: a further solve() continues the same trees, and the cost never rises. (BiRRT, not
  // an optimiser, returns its solution at once, as OMPL's RRTConnect would.)
  const std::int64_t before = planner->iterations();
  const double cost_before = planner->best_cost();
  REQUIRE(planner->solve(enough(before + 3000)) == ob::PlannerStatus::EXACT_SOLUTION);
  if (planner->getSpecs().optimizingPaths) {
    CHECK(planner->iterations() >= before + 3000);
  } else {
    CHECK(planner->iterations() == before);
  }
  CHECK(planner->best_cost() <= cost_before);

  ob::PlannerData data(si);
  planner->getPlannerData(data);
  CHECK(data.numVertices() == static_cast<unsigned>(planner->node_count()));
  CHECK(data.numStartVertices() == 1);
  CHECK(data.numGoalVertices() >= 1);

  planner->clear();  // a fresh run: same seed, same answer
  CHECK(planner->iterations() == 0);
}

TEST_CASE("ibrrt's planners run as ompl::base::Planner to a path ending exactly at the goal") {
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);
  check_library_planner<IbRrtStarPlanner>(kClutteredAOptimum);
  check_library_planner<BRrtStarPlanner>(kClutteredAOptimum);
  check_library_planner<RrtStarPlanner>(kClutteredAOptimum);
  check_library_planner<BiRrtPlanner>(kClutteredAOptimum);
}

TEST_CASE("the progress properties can be read from another thread while solve() runs") {
  // ompl::tools::Benchmark polls them from its own thread; they must follow the run and never
  // touch the trees that solve() is changing (they read atomics published after each step).
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);
  Scene<2> scene("builtin:cluttered-a");
  const ob::SpaceInformationPtr si = make_space_information(scene.world);
  auto planner = std::make_shared<IbRrtStarPlanner>(si);
  REQUIRE(planner->params().setParam("seed", "5"));
  planner->setProblemDefinition(make_problem<2>(si, scene.start, scene.goal));
  planner->setup();
  const auto& props = planner->getPlannerProgressProperties();
  REQUIRE(props.size() == 3);
  CHECK(props.at("iterations INTEGER")() == "0");
  CHECK(props.at("best cost REAL")() == "inf");

  std::atomic<bool> solving{true};
  std::vector<long long> iterations, nodes;
  std::vector<double> costs;
  std::thread poller([&] {
    while (solving.load()) {
      iterations.push_back(std::stoll(props.at("iterations INTEGER")()));
      nodes.push_back(std::stoll(props.at("nodes INTEGER")()));
      costs.push_back(std::stod(props.at("best cost REAL")()));
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  });
  const auto deadline = ob::timedPlannerTerminationCondition(60.0);
  const auto until = ob::PlannerTerminationCondition([&] {
    return deadline() || (planner->best_cost() < 1e30 && planner->iterations() >= 20000);
  });
  const ob::PlannerStatus status = planner->solve(until);
  solving.store(false);
  poller.join();
  REQUIRE(status == ob::PlannerStatus::EXACT_SOLUTION);
  REQUIRE(iterations.size() >= 2);
  for (std::size_t i = 1; i < iterations.size(); ++i) {
    CHECK(iterations[i] >= iterations[i - 1]);
    CHECK(nodes[i] >= nodes[i - 1]);
    CHECK(costs[i] <= costs[i - 1]);
  }
  // After solve() they are exactly the planner's own figures.
  CHECK(std::stoll(props.at("iterations INTEGER")()) == planner->iterations());
  CHECK(std::stoll(props.at("nodes INTEGER")()) == planner->node_count());
  CHECK(std::stod(props.at("best cost REAL")()) ==
        doctest::Approx(planner->best_cost()).epsilon(1e-5));
  planner->clear();
  CHECK(props.at("iterations INTEGER")() == "0");
}

TEST_CASE("the wrapper refuses a SpaceInformation that is not the adapter's") {
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_NONE);
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(-1, 1);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> s(si), g(si);
  s[0] = s[1] = 0;
  g[0] = g[1] = 0.5;
  pdef->setStartAndGoalStates(s, g);
  IbRrtStarPlanner planner(si);
  planner.setProblemDefinition(pdef);
  planner.setup();
  CHECK(planner.solve(0.01) == ob::PlannerStatus::ABORT);
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);
}

template <int Dim>
void check_rrt_connect(const char* scene_name) {
  CAPTURE(scene_name);
  Scene<Dim> scene(scene_name);
  const ob::SpaceInformationPtr si = make_space_information(scene.world);
  const ob::ProblemDefinitionPtr pdef = make_problem<Dim>(si, scene.start, scene.goal);
  const ob::PlannerPtr planner = std::make_shared<og::RRTConnect>(si);
  planner->setProblemDefinition(pdef);
  planner->setup();
  REQUIRE(planner->solve(60.0) == ob::PlannerStatus::EXACT_SOLUTION);
  auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
  REQUIRE(path != nullptr);
  const PathCheck check = check_path<Dim>(scene.world, *path, scene.start, scene.goal);
  CHECK(check.free);  // every segment, by World::motion_free
  CHECK(check.starts_at_start);
  CHECK(check.ends_at_goal);
  CHECK(check.states >= 2);
}

TEST_CASE("OMPL's RRTConnect through the adapter returns a path the World finds free") {
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);
  check_rrt_connect<2>("builtin:cluttered-a");
  check_rrt_connect<3>("builtin:barriers-3d");
}

TEST_CASE("ompl::tools::Benchmark runs ibrrt's planners next to OMPL's and logs them") {
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);
  Scene<2> scene("builtin:cluttered-a");
  const ob::SpaceInformationPtr si = make_space_information(scene.world);
  og::SimpleSetup setup(si);
  const ob::ProblemDefinitionPtr pdef = make_problem<2>(si, scene.start, scene.goal);
  ob::ScopedState<> start(si);
  si->copyState(start.get(), pdef->getStartState(0));
  setup.setStartState(start);
  setup.setGoal(pdef->getGoal());
  setup.setOptimizationObjective(pdef->getOptimizationObjective());
  ::ompl::tools::Benchmark benchmark(setup, "test_ompl_port");
  benchmark.addPlanner(std::make_shared<IbRrtStarPlanner>(si));
  benchmark.addPlanner(std::make_shared<og::RRTConnect>(si));
  // 3 s a run: RRTConnect stops at its first path (tens of ms alone); the budget only has to
  // outlast a loaded machine, since the check below is that every run solved.
  ::ompl::tools::Benchmark::Request request(3.0, 1024.0, 2);
  request.displayProgress = false;
  benchmark.benchmark(request);
  const std::string file = std::string(IBRRT_TEST_OUTPUT_DIR) + "/ompl-benchmark.log";
  REQUIRE(benchmark.saveResultsToFile(file.c_str()));
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string log = text.str();
  CHECK(log.find("geometric_ibrrt_IBRRTstar") != std::string::npos);
  CHECK(log.find("geometric_RRTConnect") != std::string::npos);
  CHECK(log.find("best cost REAL") != std::string::npos);  // ibrrt's progress property
  const auto& experiment = benchmark.getRecordedExperimentData();
  REQUIRE(experiment.planners.size() == 2);
  for (const auto& p : experiment.planners) {
    CAPTURE(p.name);
    CHECK(p.runs.size() == 2);
    for (const auto& run : p.runs) CHECK(run.at("solved BOOLEAN") == "1");
  }
}

}  // namespace
