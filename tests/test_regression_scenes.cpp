// Regression scenes (issue 17): the worst runs the robustness benchmark found (scripts/
// robustness.sh, docs/robustness-bench.md), replayed with their generator seed, planner seed and
// `ibrrt plan`'s defaults (tuned_params()), each within an iteration limit it must solve by.
// Iterations are deterministic (same seed, same tree), so each limit is exact, not a timing.
// The limits sit a little above what the planners take today; the "before" column is what the
// same run took before the change it guards, so each case fails if that change is undone.
#include <doctest/doctest.h>

#include <cstdint>
#include <memory>
#include <string>

#include "generate/generate.hpp"
#include "ibrrt/ibrrt.hpp"
#include "scene/scene.hpp"
#include "scene/world_builder.hpp"

using namespace ibrrt;
using namespace ibrrt::host;

namespace {

struct Case {
  const char* family;
  int dim;
  double min_gap;
  std::uint64_t scene_seed;
  const char* planner;
  std::uint64_t seed;
  std::int64_t limit;   // must be solved within this many iterations
  std::int64_t before;  // what it took before the rule it guards (-1: not solved in 60,000)
  const char* guards;
};

// IB-RRT*'s rows guard Params::extend_other_tree (the starved tree follows the samples): their
// "before" is the same run with it off (ibrrt robustness --extend-other off). The other rows
// hold today's first-solution iteration on the worst of their runs (before = today).
constexpr Case kCases[] = {
    {"bugtrap", 2, 1, 2, "ib-rrt-star", 2, 4000, 13019, "extend_other_tree"},
    {"pocket", 2, 1, 1, "ib-rrt-star", 3, 1000, 2255, "extend_other_tree"},
    {"clutter", 2, 0, 1, "ib-rrt-star", 2, 2000, 3919, "extend_other_tree"},
    {"pocket", 3, 1, 2, "ib-rrt-star", 1, 1000, 8599, "extend_other_tree"},
    {"pocket", 2, 1, 1, "rrt-star", 2, 2000, 1878, "today"},
    {"pocket", 2, 1, 1, "b-rrt-star", 3, 1500, 1354, "today"},
    {"pocket", 2, 1, 1, "birrt", 5, 6500, 6167, "today"},
};

template <int Dim, template <int> class P>
std::int64_t first_solution(const SceneDesc& scene, std::uint64_t seed, std::int64_t cap) {
  HostWorld<Dim> world;
  SceneError err;
  REQUIRE_MESSAGE(build_world<Dim>(scene, SceneLines{}, world, err), err.message);
  Params params = tuned_params(Params{});
  params.seed = seed;
  params.max_nodes = static_cast<std::int32_t>(cap + 2);
  AlignedBuffer storage(P<Dim>::bytes_required(params));
  P<Dim> planner;
  REQUIRE(planner.init(params, world, to_vec<Dim>(scene.start), to_vec<Dim>(scene.goal),
                       storage.data(), storage.size()) == Status::ok);
  while (!planner.has_solution() && planner.iterations() < cap) {
    if (planner.step() != Status::ok) break;
  }
  return planner.has_solution() ? planner.first_solution_iteration() : -1;
}

template <int Dim>
std::int64_t run(const SceneDesc& scene, const std::string& planner, std::uint64_t seed,
                 std::int64_t cap) {
  if (planner == "ib-rrt-star") return first_solution<Dim, IbRrtStar>(scene, seed, cap);
  if (planner == "b-rrt-star") return first_solution<Dim, BRrtStar>(scene, seed, cap);
  if (planner == "rrt-star") return first_solution<Dim, RrtStar>(scene, seed, cap);
  return first_solution<Dim, BiRrt>(scene, seed, cap);
}

}  // namespace

TEST_CASE("regression scenes: the worst generated runs are solved within their limits") {
  for (const Case& c : kCases) {
    GenerateOptions o;
    o.family = c.family;
    o.dim = c.dim;
    o.min_gap = c.min_gap;
    o.seed = c.scene_seed;
    SceneDesc scene;
    std::string message;
    REQUIRE_MESSAGE(generate_scene(o, scene, message), message);
    const std::string what = std::string(c.family) + "-" + std::to_string(c.dim) + "d seed " +
                             std::to_string(c.scene_seed) + ", " + c.planner + " seed " +
                             std::to_string(c.seed) + " (guards " + c.guards + ")";
    CAPTURE(what);
    const std::int64_t got = c.dim == 2 ? run<2>(scene, c.planner, c.seed, c.limit)
                                        : run<3>(scene, c.planner, c.seed, c.limit);
    MESSAGE(what << ": first solution at iteration " << got << " (limit " << c.limit << ", before "
                 << c.before << ")");
    CHECK(got > 0);
    CHECK(got <= c.limit);
  }
}
