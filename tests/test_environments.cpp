// The paper's environments (ports/host/scenes, docs/environments.md): every scene file parses
// and builds with a free start and goal; every exact `# optimum` is what optimum_3d computes,
// to 1e-6; every upper bound lies inside the certified bracket; the Table 1 scenes match the
// paper's optima; and a short IB-RRT* run on each Table 1 scene never beats its optimum.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "ibrrt/ibrrt.hpp"
#include "optimum/optimum_3d.hpp"
#include "scene/scene.hpp"
#include "scene/world_builder.hpp"

using ibrrt::host::ExactOptimum;
using ibrrt::host::OptimumBracket;
using ibrrt::host::SceneDesc;
using ibrrt::host::SceneError;
using ibrrt::host::SceneLines;

namespace {

const std::string kScenes = std::string(IBRRT_SOURCE_DIR) + "/ports/host/scenes";

std::vector<std::string> scene_files() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(kScenes)) {
    // mbm-*.scene: the MotionBenchMaker scenes, no optimum known (tests/test_mbm.cpp).
    if (e.path().extension() == ".scene" && e.path().filename().string().rfind("mbm-", 0) != 0) {
      out.push_back(e.path().string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct Loaded {
  SceneDesc scene;
  SceneLines lines;
};

Loaded load(const std::string& path) {
  Loaded l;
  SceneError err;
  const bool ok = ibrrt::host::load_scene(path, l.scene, l.lines, err);
  REQUIRE_MESSAGE(ok, err.to_string());
  return l;
}

// The value of a "# KEY VALUE..." comment ("" if none).
std::string comment(const SceneDesc& s, const std::string& key) {
  for (const std::string& c : s.comments) {
    if (c.rfind(key + " ", 0) == 0) return c.substr(key.size() + 1);
  }
  return "";
}

// Table 1: scene file, the paper's optimum C, and how near ours must be (relative). For (A)
// the coordinates are the authors', and its exact optimum 92.4647 lies 0.7% below the 93.1
// the paper's planners converged to; the others were designed to meet the paper's value.
struct Table1 {
  const char* file;
  double paper;
  double tolerance;
};
constexpr Table1 kTable1[] = {
    {"cluttered-a.scene", 93.1, 0.01},
    {"cluttered-b.scene", 69.4, 1e-4},
    {"multiple-barriers-3d.scene", 81.9, 1e-4},
    {"narrow-passages-3d.scene", 69.8, 1e-4},
    {"maze-3d.scene", 299.2, 1e-4},
};

// One run; true when it found a path (whose length and cost are then checked).
template <int Dim>
bool never_below_optimum(const Loaded& l, std::uint64_t seed, std::int64_t iterations) {
  ibrrt::host::HostWorld<Dim> world;
  SceneError err;
  REQUIRE_MESSAGE(ibrrt::host::build_world<Dim>(l.scene, l.lines, world, err), err.to_string());
  ibrrt::Params params;
  params.seed = seed;
  params.max_nodes = static_cast<std::int32_t>(iterations + 2);
  ibrrt::host::AlignedBuffer storage(ibrrt::PlannerBase<Dim>::bytes_required(params));
  ibrrt::IbRrtStar<Dim> planner;
  REQUIRE(planner.init(params, world, ibrrt::host::to_vec<Dim>(l.scene.start),
                       ibrrt::host::to_vec<Dim>(l.scene.goal), storage.data(),
                       storage.size()) == ibrrt::Status::ok);
  (void)ibrrt::solve(planner, iterations);
  if (!planner.has_solution()) return false;  // counted by the caller, which requires a path
  std::vector<ibrrt::Vec<Dim>> path(static_cast<std::size_t>(planner.best_path_size()));
  std::int32_t count = 0;
  REQUIRE(planner.best_path(path.data(), static_cast<std::int32_t>(path.size()), &count) ==
          ibrrt::Status::ok);
  double length = 0;
  for (std::int32_t i = 1; i < count; ++i) {
    double d2 = 0;
    for (int k = 0; k < Dim; ++k) {
      const double d = static_cast<double>(path[static_cast<std::size_t>(i)][k]) -
                       static_cast<double>(path[static_cast<std::size_t>(i - 1)][k]);
      d2 += d * d;
    }
    length += std::sqrt(d2);
  }
  // The path's points are floats: allow their rounding (1e-6 of the scene's size).
  CHECK(length >= l.scene.optimum * (1 - 1e-6));
  CHECK(static_cast<double>(planner.best_cost()) >= l.scene.optimum * (1 - 1e-6));
  return true;
}

}  // namespace

TEST_CASE("environments: the scene folder holds the five Table 1 and ten Figure 9 scenes") {
  const std::vector<std::string> files = scene_files();
  int fig9 = 0;
  for (const std::string& f : files) {
    fig9 += std::filesystem::path(f).filename().string().rfind("fig9-", 0) == 0 ? 1 : 0;
  }
  CHECK(fig9 == 10);
  for (const Table1& t : kTable1) {
    CHECK(std::filesystem::exists(kScenes + "/" + t.file));
  }
  CHECK(files.size() == 15);
}

TEST_CASE("environments: every scene builds, and its optimum is reproduced or bracketed") {
  int two_d = 0, three_d = 0, upper_bounds = 0;
  for (const std::string& file : scene_files()) {
    CAPTURE(file);
    const Loaded l = load(file);
    SceneError err;
    CHECK_MESSAGE(ibrrt::host::check_scene(l.scene, l.lines, err), err.to_string());
    (l.scene.dim == 2 ? two_d : three_d) += 1;
    REQUIRE(l.scene.optimum > 0);
    const std::string kind = comment(l.scene, "optimum-kind");
    REQUIRE((kind == "exact" || kind == "upper-bound"));
    if (kind == "exact") {
      ExactOptimum opt;
      REQUIRE_MESSAGE(ibrrt::host::exact_optimum(l.scene, l.lines, opt, err), err.to_string());
      CHECK(std::abs(opt.cost - l.scene.optimum) <= 1e-6 * l.scene.optimum);
      REQUIRE(opt.path.size() >= 2);
    } else {
      ++upper_bounds;
      // No exact method applies (that is why it is a bound) ...
      ExactOptimum opt;
      CHECK_FALSE(ibrrt::host::exact_optimum(l.scene, l.lines, opt, err));
      // ... but the certified bracket holds it: lower <= optimum <= the recorded value.
      OptimumBracket b;
      REQUIRE_MESSAGE(ibrrt::host::optimum_bracket(l.scene, l.lines, 64, b, err), err.to_string());
      CHECK(b.lower <= l.scene.optimum);
      CHECK(b.lower >= 0.9 * l.scene.optimum);  // and not vacuously
      if (l.scene.dim == 2) CHECK(l.scene.optimum <= b.upper * (1 + 1e-6));
    }
  }
  CHECK(two_d >= 4);
  CHECK(three_d >= 4);
  CHECK(upper_bounds <= 3);
}

TEST_CASE("environments: 2D-Cluttered (A) is builtin:cluttered-a") {
  const Loaded file = load(kScenes + "/cluttered-a.scene");
  SceneDesc builtin;
  SceneError err;
  REQUIRE(ibrrt::host::load_scene("builtin:cluttered-a", builtin, err));
  CHECK(file.scene.dim == builtin.dim);
  CHECK(file.scene.optimum == builtin.optimum);
  for (int i = 0; i < 2; ++i) {
    CHECK(file.scene.lo[i] == builtin.lo[i]);
    CHECK(file.scene.hi[i] == builtin.hi[i]);
    CHECK(file.scene.start[i] == builtin.start[i]);
    CHECK(file.scene.goal[i] == builtin.goal[i]);
  }
  CHECK(file.scene.robot == builtin.robot);
  REQUIRE(file.scene.obstacles.size() == builtin.obstacles.size());
  for (std::size_t k = 0; k < builtin.obstacles.size(); ++k) {
    CHECK(file.scene.obstacles[k].kind == builtin.obstacles[k].kind);
    for (int i = 0; i < 2; ++i) {
      CHECK(file.scene.obstacles[k].center[i] == builtin.obstacles[k].center[i]);
      CHECK(file.scene.obstacles[k].size[i] == builtin.obstacles[k].size[i]);
    }
  }
}

TEST_CASE("environments: the Table 1 optima are the paper's") {
  for (const Table1& t : kTable1) {
    CAPTURE(t.file);
    const Loaded l = load(kScenes + "/" + t.file);
    CHECK(comment(l.scene, "optimum-kind") == "exact");
    CHECK(std::abs(l.scene.optimum - t.paper) <= t.tolerance * t.paper);
  }
}

TEST_CASE("environments: a short IB-RRT* run never reports a cost below the optimum") {
  // Every run must find a path: a run without one would check nothing, so a planner that never
  // solved these scenes (or a scene that became infeasible) would pass unseen. 8000 iterations:
  // the slowest first solution among these runs came at iteration 6053 (3D-Narrow Passages,
  // seed 2; cluttered-a seed 2 at 3841), so 3000 left two of the ten runs unchecked.
  constexpr std::int64_t kIterations = 8000;
  int runs = 0, solved = 0;
  for (const Table1& t : kTable1) {
    const std::string file = t.file;
    CAPTURE(file);
    const Loaded l = load(kScenes + "/" + t.file);
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      CAPTURE(seed);
      const bool found = l.scene.dim == 2 ? never_below_optimum<2>(l, seed, kIterations)
                                          : never_below_optimum<3>(l, seed, kIterations);
      CHECK_MESSAGE(found, "no path within the iterations");
      ++runs;
      solved += found ? 1 : 0;
    }
  }
  CHECK(runs == 10);
  CHECK(solved == runs);
}
