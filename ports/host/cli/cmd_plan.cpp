// `ibrrt plan SCENE [options]`: one planning run on a scene file or builtin, reported as a short
// summary or one JSON object, optionally drawn as SVG.
#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cli/commands.hpp"
#include "ibrrt/ibrrt.hpp"
#include "report/json.hpp"
#include "report/svg.hpp"
#include "scene/builtin_scenes.hpp"
#include "scene/scene.hpp"
#include "scene/world_builder.hpp"

namespace ibrrt::host {
namespace {

constexpr std::int64_t kDefaultIterations = 20'000;
// plan's defaults: ibrrt::tuned_params().
constexpr Params kTuned = tuned_params(Params{});
// The clock is read once per this many iterations: cheap against an iteration, fine-grained
// enough for millisecond limits.
constexpr std::int64_t kClockStride = 32;

constexpr const char* kPlanners[] = {"rrt-star", "b-rrt-star", "ib-rrt-star", "birrt"};

void print_usage(std::FILE* to) {
  std::fprintf(
      to,
      "usage: ibrrt plan SCENE [options]\n"
      "  SCENE                 a scene file (format: ports/host/README.md) or builtin:NAME\n"
      "  --planner NAME        rrt-star | b-rrt-star | ib-rrt-star | birrt (default ib-rrt-star)\n"
      "  --seed N              PRNG seed (default 1)\n"
      "  --iterations N        iteration limit (default %lld)\n"
      "  --nodes N             node budget, both trees (default max(%d, iterations + 2))\n"
      "  --time-ms T           wall-clock limit in milliseconds\n"
      "  --until-cost C        stop once the best cost is <= C\n"
      "  --json                print one JSON object instead of a summary\n"
      "  --svg FILE            draw the scene, trees and path\n"
      "  --svg-max-edges N     above N tree edges draw a stated subset: those near the path\n"
      "                        and an even sample of the rest (default %zu; 0: all)\n"
      "  --sampling S          informed (default: the ellipsoid of the best path so far, once\n"
      "                        there is one) | uniform (the paper)\n"
      "  --prune on|off        remove nodes that cannot improve the path (default on)\n"
      "  --budget-policy P     recycle (default: a full budget removes a leaf off the best path\n"
      "                        and goes on) | stop (the paper: a full budget ends the run)\n"
      "  --prune-budget N      pruning work per iteration, nodes (default %d)\n"
      "  --recycle-candidates N  leaves compared to pick the one recycled (default %d)\n"
      "  --path-bias P         share of draws near the best path, once there is one\n"
      "                        (default 0.5; 0: none, the paper)\n"
      "  --path-bias-radius F  their ball's radius, in near radii (default 0.5)\n"
      "  --path-opt on|off     shorten the best path itself each step (default on; off:\n"
      "                        the paper)\n"
      "  --path-opt-checks N   motion checks per step spent on it (default %d)\n"
      "  --extend-other on|off IB-RRT*: until the first path, the tree that did not take a\n"
      "                        sample steps towards it too (default on; off: the paper)\n"
      "  --bounded             the bounded mode: every iteration's work capped (docs/design.md)\n"
      "  --motion-checks Q     motion checks per step (bounded mode default %d; 0: no cap)\n"
      "  --neighbours K        neighbours per tree (default %d; bounded mode %d)\n"
      "The defaults are the best for a user: informed sampling, pruning, path bias,\n"
      "recycling and path optimisation (docs/convergence.md, docs/design.md). The paper's\n"
      "planners are\n"
      "--sampling uniform --prune off --path-bias 0 --budget-policy stop --path-opt off\n"
      "--extend-other off\n"
      "(ibrrt bench's defaults).\n"
      "The run stops at whichever limit comes first.\n"
      "Exit status: 0 a path was found, 1 no path within the limits, 2 bad input.\n"
      "Builtin scenes:\n",
      static_cast<long long>(kDefaultIterations), Params{}.max_nodes, kSvgDefaultMaxEdges,
      kTuned.prune_budget, kTuned.recycle_candidates, kTuned.path_opt_checks,
      bounded_params(Params{}).max_motion_checks, Params{}.max_neighbours,
      bounded_params(Params{}).max_neighbours);
  for (const BuiltinScene& s : builtin_scenes()) {
    std::fprintf(to, "  builtin:%-20s %s\n", s.name, s.summary);
  }
}

struct PlanOptions {
  std::string scene;
  std::string planner = "ib-rrt-star";
  std::uint64_t seed = 1;
  std::int64_t iterations = kDefaultIterations;
  std::int32_t nodes = 0;  // 0: the default
  std::optional<double> time_ms;
  std::optional<double> until_cost;
  bool bounded = false;  // --bounded: ibrrt::bounded_params
  // The defaults are ibrrt::tuned_params(): the best for a user (docs/convergence.md).
  Sampling sampling = kTuned.sampling;                // --sampling
  bool prune = kTuned.prune;                          // --prune
  BudgetPolicy budget_policy = kTuned.budget_policy;  // --budget-policy
  std::int32_t prune_budget = kTuned.prune_budget;
  std::optional<std::int32_t> motion_checks;  // --motion-checks: Params::max_motion_checks
  std::optional<std::int32_t> neighbours;     // --neighbours: Params::max_neighbours
  std::int32_t recycle_candidates = kTuned.recycle_candidates;
  double path_bias = double{kTuned.path_bias};  // --path-bias
  double path_bias_radius = double{kTuned.path_bias_radius};
  bool path_opt = kTuned.path_opt;                        // --path-opt
  std::int32_t path_opt_checks = kTuned.path_opt_checks;  // --path-opt-checks
  bool extend_other = kTuned.extend_other_tree;           // --extend-other
  bool json = false;
  std::string svg;
  std::size_t svg_max_edges = kSvgDefaultMaxEdges;  // --svg-max-edges
  bool help = false;
};

int usage_error(const std::string& message) {
  std::fprintf(stderr, "ibrrt: plan: %s\n", message.c_str());
  return 2;
}

template <class T>
bool parse_integer(std::string_view text, T& out) {
  const auto r = std::from_chars(text.data(), text.data() + text.size(), out);
  return r.ec == std::errc() && r.ptr == text.data() + text.size() && !text.empty();
}

bool parse_real(std::string_view text, double& out) {
  const auto r = std::from_chars(text.data(), text.data() + text.size(), out);
  return r.ec == std::errc() && r.ptr == text.data() + text.size() && !text.empty() &&
         std::isfinite(out);
}

// Parses argv (argv[0] is "plan"). Returns -1 to go on, else the exit code.
int parse_options(int argc, char** argv, PlanOptions& o) {
  for (int i = 1; i < argc; ++i) {
    std::string_view arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      o.help = true;
      return -1;
    }
    if (arg.size() < 2 || arg.substr(0, 2) != "--") {
      if (!o.scene.empty()) return usage_error("unexpected argument '" + std::string(arg) + "'");
      o.scene = arg;
      continue;
    }
    std::string flag(arg);
    std::optional<std::string> inline_value;
    if (const auto eq = flag.find('='); eq != std::string::npos) {
      inline_value = flag.substr(eq + 1);
      flag.resize(eq);
    }
    if (flag == "--json" || flag == "--bounded") {
      if (inline_value) return usage_error(flag + " takes no value");
      (flag == "--json" ? o.json : o.bounded) = true;
      continue;
    }
    const bool known = flag == "--planner" || flag == "--seed" || flag == "--iterations" ||
                       flag == "--nodes" || flag == "--time-ms" || flag == "--until-cost" ||
                       flag == "--svg" || flag == "--svg-max-edges" || flag == "--sampling" ||
                       flag == "--prune" || flag == "--budget-policy" || flag == "--prune-budget" ||
                       flag == "--recycle-candidates" || flag == "--path-bias" ||
                       flag == "--path-bias-radius" || flag == "--motion-checks" ||
                       flag == "--neighbours" || flag == "--path-opt" ||
                       flag == "--path-opt-checks" || flag == "--extend-other";
    if (!known) return usage_error("unknown option '" + flag + "' (see 'ibrrt plan --help')");
    std::string value;
    if (inline_value) {
      value = *inline_value;
    } else if (i + 1 < argc) {
      value = argv[++i];
    } else {
      return usage_error(flag + " needs a value");
    }
    if (flag == "--planner") {
      bool found = false;
      for (const char* p : kPlanners) found = found || value == p;
      if (!found) {
        return usage_error("unknown planner '" + value +
                           "' (expected rrt-star, b-rrt-star, ib-rrt-star or birrt)");
      }
      o.planner = value;
    } else if (flag == "--seed") {
      if (!parse_integer(value, o.seed)) {
        return usage_error("--seed '" + value + "' is not a non-negative integer");
      }
    } else if (flag == "--iterations") {
      if (!parse_integer(value, o.iterations) || o.iterations < 1) {
        return usage_error("--iterations '" + value + "' is not a positive integer");
      }
    } else if (flag == "--nodes") {
      if (!parse_integer(value, o.nodes) || o.nodes < kMinNodes || o.nodes > kMaxNodesLimit) {
        return usage_error("--nodes '" + value + "' is not an integer in [" +
                           std::to_string(kMinNodes) + ", " + std::to_string(kMaxNodesLimit) + "]");
      }
    } else if (flag == "--time-ms") {
      double t = 0;
      if (!parse_real(value, t) || t <= 0) {
        return usage_error("--time-ms '" + value + "' is not a positive number");
      }
      o.time_ms = t;
    } else if (flag == "--until-cost") {
      double c = 0;
      if (!parse_real(value, c)) return usage_error("--until-cost '" + value + "' is not a number");
      o.until_cost = c;
    } else if (flag == "--path-bias") {
      if (!parse_real(value, o.path_bias) || !(o.path_bias >= 0 && o.path_bias <= 1)) {
        return usage_error("--path-bias '" + value + "' is not a number in [0, 1]");
      }
    } else if (flag == "--path-bias-radius") {
      if (!parse_real(value, o.path_bias_radius) ||
          !(o.path_bias_radius > 0 && o.path_bias_radius <= double{kMaxPathBiasRadius})) {
        return usage_error("--path-bias-radius '" + value + "' is not a number in (0, 64]");
      }
    } else if (flag == "--svg") {
      if (value.empty()) return usage_error("--svg needs a file name");
      o.svg = value;
    } else if (flag == "--svg-max-edges") {
      if (!parse_integer(value, o.svg_max_edges)) {
        return usage_error("--svg-max-edges needs a count >= 0, not '" + std::string(value) + "'");
      }
    } else if (flag == "--sampling") {
      if (value != "uniform" && value != "informed") {
        return usage_error("--sampling '" + value + "' is not uniform or informed");
      }
      o.sampling = value == "informed" ? Sampling::informed : Sampling::uniform;
    } else if (flag == "--prune") {
      if (value != "on" && value != "off") {
        return usage_error("--prune '" + value + "' is not on or off");
      }
      o.prune = value == "on";
    } else if (flag == "--path-opt") {
      if (value != "on" && value != "off") {
        return usage_error("--path-opt '" + value + "' is not on or off");
      }
      o.path_opt = value == "on";
    } else if (flag == "--extend-other") {
      if (value != "on" && value != "off") {
        return usage_error("--extend-other '" + value + "' is not on or off");
      }
      o.extend_other = value == "on";
    } else if (flag == "--path-opt-checks") {
      if (!parse_integer(value, o.path_opt_checks) || o.path_opt_checks < 1 ||
          o.path_opt_checks > kMaxPathOptWork) {
        return usage_error("--path-opt-checks '" + value + "' is not an integer in [1, " +
                           std::to_string(kMaxPathOptWork) + "]");
      }
    } else if (flag == "--budget-policy") {
      if (value != "stop" && value != "recycle") {
        return usage_error("--budget-policy '" + value + "' is not stop or recycle");
      }
      o.budget_policy = value == "recycle" ? BudgetPolicy::recycle : BudgetPolicy::stop;
    } else if (flag == "--prune-budget") {
      if (!parse_integer(value, o.prune_budget) || o.prune_budget < 1 ||
          o.prune_budget > kMaxPruneBudget) {
        return usage_error("--prune-budget '" + value + "' is not an integer in [1, " +
                           std::to_string(kMaxPruneBudget) + "]");
      }
    } else if (flag == "--motion-checks") {
      std::int32_t m = 0;
      if (!parse_integer(value, m) || m < 0 || m > kMaxNeighboursLimit) {
        return usage_error("--motion-checks '" + value + "' is not an integer in [0, " +
                           std::to_string(kMaxNeighboursLimit) + "]");
      }
      o.motion_checks = m;
    } else if (flag == "--neighbours") {
      std::int32_t k = 0;
      if (!parse_integer(value, k) || k < 1 || k > kMaxNeighboursLimit) {
        return usage_error("--neighbours '" + value + "' is not an integer in [1, " +
                           std::to_string(kMaxNeighboursLimit) + "]");
      }
      o.neighbours = k;
    } else if (flag == "--recycle-candidates") {
      if (!parse_integer(value, o.recycle_candidates) || o.recycle_candidates < 1 ||
          o.recycle_candidates > kMaxRecycleCandidates) {
        return usage_error("--recycle-candidates '" + value + "' is not an integer in [1, " +
                           std::to_string(kMaxRecycleCandidates) + "]");
      }
    }
  }
  if (o.scene.empty()) return usage_error("missing SCENE (see 'ibrrt plan --help')");
  return -1;
}

// What a run produced, independent of Dim and planner type.
struct RunResult {
  Status status = Status::no_solution_yet;
  const char* stop_reason = "nodes";
  std::int64_t iterations = 0;
  std::int32_t nodes = 0;
  std::int32_t max_nodes = 0;
  std::int64_t first_solution_iteration = -1;
  double first_solution_cost = 0;
  double first_solution_s = -1;       // wall time when the first path appeared
  double tree_cost = 0;               // the planner's own (float) best cost
  std::int32_t tree_path_points = 0;  // vertices of the trees' own best path (tree_path)
  std::vector<std::array<double, 3>> path;
  double cost = 0;  // Euclidean length of path, in double
  double elapsed_s = 0;
  std::size_t storage_bytes = 0;
  std::size_t world_bytes = 0;
  // Over the run (IterationCounters summed): nodes pruned or recycled, the steps spent finding
  // them, and the grid-chain and child-list entries walked to unlink them.
  std::uint64_t removed = 0, removal_steps = 0, unlink_steps = 0;
};

template <int Dim, template <int> class Planner>
int run_planner(const PlanOptions& o, const SceneDesc& scene, const SceneLines& lines,
                const HostWorld<Dim>& world, RunResult& r, SvgDrawing* drawing) {
  Params params;
  if (o.bounded) params = bounded_params(params);
  if (o.motion_checks) params.max_motion_checks = *o.motion_checks;
  if (o.neighbours) {  // the bounded mode's visit cap follows K, as bounded_params sets it
    if (o.bounded)
      params.max_query_visits = params.max_query_visits / params.max_neighbours * *o.neighbours;
    params.max_neighbours = *o.neighbours;
  }
  params.sampling = o.sampling;
  params.prune = o.prune;
  params.budget_policy = o.budget_policy;
  params.prune_budget = o.prune_budget;
  params.recycle_candidates = o.recycle_candidates;
  params.path_bias = static_cast<Scalar>(o.path_bias);
  params.path_bias_radius = static_cast<Scalar>(o.path_bias_radius);
  params.path_opt = o.path_opt;
  params.extend_other_tree = o.extend_other;
  params.path_opt_checks = o.path_opt_checks;
  params.path_opt_vertices = o.path_opt_checks;  // a visit costs at least one check
  params.seed = o.seed;
  if (o.nodes > 0) {
    params.max_nodes = o.nodes;
  } else {
    // The RRT* family inserts at most one node per iteration, plus two roots (or root and goal
    // vertex); BiRRT's greedy connect may insert more and then ends at the budget.
    const std::int64_t enough = std::min<std::int64_t>(o.iterations + 2, kMaxNodesLimit);
    params.max_nodes = static_cast<std::int32_t>(std::max<std::int64_t>(params.max_nodes, enough));
  }
  if (validate(params) != Status::ok) return usage_error("invalid planner parameters");
  r.storage_bytes = PlannerBase<Dim>::bytes_required(params);
  r.world_bytes = world.storage_bytes();
  AlignedBuffer storage(r.storage_bytes);

  Planner<Dim> planner;
  const Status init = planner.init(params, world, to_vec<Dim>(scene.start), to_vec<Dim>(scene.goal),
                                   storage.data(), storage.size());
  if (init == Status::invalid_start || init == Status::invalid_goal) {
    const bool start = init == Status::invalid_start;
    std::fprintf(stderr, "%s:%d: the planner rejects the %s (%s)\n", scene.name.c_str(),
                 start ? lines.start : lines.goal, start ? "start" : "goal", to_string(init));
    return 2;
  }
  if (init != Status::ok) {
    std::fprintf(stderr, "ibrrt: plan: planner init failed: %s\n", to_string(init));
    return 2;
  }

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const auto deadline = o.time_ms ? t0 + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double, std::milli>(*o.time_ms))
                                  : Clock::time_point::max();
  const char* reason = "nodes";
  double first_solution_s = -1;
  auto stop = [&](const Planner<Dim>& p) {
    // (Called after every step, so each iteration's counters are added once.)
    r.removed += p.last_iteration().removed;
    r.removal_steps += p.last_iteration().removal_steps;
    r.unlink_steps += p.last_iteration().unlink_steps;
    if (first_solution_s < 0 && p.has_solution()) {
      first_solution_s = std::chrono::duration<double>(Clock::now() - t0).count();
    }
    if (p.iterations() >= o.iterations) {
      reason = "iterations";
      return true;
    }
    if (o.until_cost && p.has_solution() && static_cast<double>(p.best_cost()) <= *o.until_cost) {
      reason = "cost";
      return true;
    }
    if (o.time_ms && p.iterations() % kClockStride == 0 && Clock::now() >= deadline) {
      reason = "time";
      return true;
    }
    return false;
  };
  r.status = solve_until(planner, stop);
  r.elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
  r.stop_reason = reason;
  if (r.status != Status::solved && r.status != Status::no_solution_yet &&
      r.status != Status::node_budget_reached) {
    std::fprintf(stderr, "ibrrt: plan: the planner failed: %s\n", to_string(r.status));
    return 2;
  }

  r.iterations = planner.iterations();
  r.nodes = planner.node_count();
  r.max_nodes = planner.max_nodes();
  r.first_solution_iteration = planner.first_solution_iteration();
  r.first_solution_cost = static_cast<double>(planner.first_solution_cost());
  r.first_solution_s = first_solution_s;
  r.tree_cost = static_cast<double>(planner.best_cost());
  r.tree_path_points = planner.tree_path_size();
  if (planner.has_solution()) {
    std::vector<Vec<Dim>> points(static_cast<std::size_t>(planner.best_path_size()));
    std::int32_t count = 0;
    const Status s =
        planner.best_path(points.data(), static_cast<std::int32_t>(points.size()), &count);
    if (s != Status::ok) {
      std::fprintf(stderr, "ibrrt: plan: best_path failed: %s\n", to_string(s));
      return 2;
    }
    points.resize(static_cast<std::size_t>(count));
    for (const Vec<Dim>& x : points) {
      std::array<double, 3> p = {0, 0, 0};
      for (int k = 0; k < Dim; ++k) p[static_cast<std::size_t>(k)] = static_cast<double>(x[k]);
      if (!r.path.empty()) {
        const auto& q = r.path.back();
        r.cost += std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                            (p[2] - q[2]) * (p[2] - q[2]));
      }
      r.path.push_back(p);
    }
  }

  if (drawing != nullptr) {
    const TreeView<Dim> view = planner.tree_view();
    for (NodeIndex i = 0; i < view.size(); ++i) {
      const NodeIndex parent = view.parent(i);
      if (!view.alive(i) || parent == kNoNode) continue;
      std::vector<double>& e = drawing->edges[view.tree(i) == kGoalTree ? 1 : 0];
      for (const NodeIndex n : {i, parent}) {
        const Vec<Dim> p = view.position(n);
        for (int k = 0; k < 3; ++k) e.push_back(k < Dim ? static_cast<double>(p[k]) : 0.0);
      }
    }
    for (const auto& p : r.path) drawing->path.insert(drawing->path.end(), p.begin(), p.end());
  }
  return -1;
}

template <int Dim>
int run_dim(const PlanOptions& o, const SceneDesc& scene, const SceneLines& lines, RunResult& r,
            SvgDrawing* drawing) {
  HostWorld<Dim> world;
  SceneError err;
  if (!build_world(scene, lines, world, err)) {
    std::fprintf(stderr, "%s\n", err.to_string().c_str());
    return 2;
  }
  if (o.planner == "rrt-star") return run_planner<Dim, RrtStar>(o, scene, lines, world, r, drawing);
  if (o.planner == "b-rrt-star") {
    return run_planner<Dim, BRrtStar>(o, scene, lines, world, r, drawing);
  }
  if (o.planner == "birrt") return run_planner<Dim, BiRrt>(o, scene, lines, world, r, drawing);
  return run_planner<Dim, IbRrtStar>(o, scene, lines, world, r, drawing);
}

std::string human_bytes(double b) {
  const char* units[] = {"B", "kB", "MB", "GB"};
  int u = 0;
  while (b >= 1000 && u < 3) {
    b /= 1000;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof(buf), u == 0 ? "%.0f %s" : "%.1f %s", b, units[u]);
  return buf;
}

void print_json(const PlanOptions& o, const SceneDesc& scene, const RunResult& r) {
  const bool solved = r.status == Status::solved;
  const double kNoValue = std::numeric_limits<double>::infinity();  // written as null
  Json j;
  j["status"] = to_string(r.status);
  j["planner"] = o.planner;
  j["scene"] = scene.name;
  j["dim"] = scene.dim;
  j["seed"] = o.seed;
  j["iterations"] = r.iterations;
  j["nodes"] = r.nodes;
  j["max_nodes"] = r.max_nodes;
  j["stop_reason"] = r.stop_reason;
  j["sampling"] = o.sampling == Sampling::informed ? "informed" : "uniform";
  j["prune"] = o.prune;
  j["budget_policy"] = o.budget_policy == BudgetPolicy::recycle ? "recycle" : "stop";
  j["removed"] = r.removed;
  j["removal_steps"] = r.removal_steps;
  j["unlink_steps"] = r.unlink_steps;
  j["path_opt"] = o.path_opt;
  j["tree_path_points"] = r.tree_path_points;
  j["first_solution_iteration"] =
      r.first_solution_iteration >= 0 ? Json(r.first_solution_iteration) : Json(nullptr);
  j["first_solution_cost"] = solved ? r.first_solution_cost : kNoValue;
  j["first_solution_s"] = solved ? r.first_solution_s : kNoValue;
  j["cost"] = solved ? r.cost : kNoValue;
  j["tree_cost"] = solved ? r.tree_cost : kNoValue;
  j["optimum"] = scene.optimum >= 0 ? Json(scene.optimum) : Json(nullptr);
  Json& path = j["path"] = Json::array();
  for (const auto& p : r.path) {
    Json& point = path.emplace_back(Json::array());
    for (int k = 0; k < scene.dim; ++k) point.push_back(p[static_cast<std::size_t>(k)]);
  }
  j["elapsed_s"] = r.elapsed_s;
  j["iterations_per_second"] =
      r.elapsed_s > 0 ? static_cast<double>(r.iterations) / r.elapsed_s : 0.0;
  j["storage_bytes"] = static_cast<std::uint64_t>(r.storage_bytes);
  j["bytes_per_node"] = r.max_nodes > 0 ? static_cast<double>(r.storage_bytes) / r.max_nodes : 0.0;
  j["world_bytes"] = static_cast<std::uint64_t>(r.world_bytes);
  std::printf("%s\n", json_line(j).c_str());
}

void print_summary(const PlanOptions& o, const SceneDesc& scene, const RunResult& r) {
  std::printf("%s on %s (%dD), seed %llu: %s\n", o.planner.c_str(), scene.name.c_str(), scene.dim,
              static_cast<unsigned long long>(o.seed), to_string(r.status));
  if (r.status == Status::solved) {
    std::printf("  cost %.4f", r.cost);
    if (scene.optimum >= 0) std::printf(" (optimum %.4f)", scene.optimum);
    std::printf(", %zu path points; first solution at iteration %lld, cost %.4f\n", r.path.size(),
                static_cast<long long>(r.first_solution_iteration), r.first_solution_cost);
  }
  std::printf("  iterations %lld (stopped by %s), nodes %d of %d\n",
              static_cast<long long>(r.iterations), r.stop_reason, r.nodes, r.max_nodes);
  const double rate = r.elapsed_s > 0 ? static_cast<double>(r.iterations) / r.elapsed_s : 0.0;
  std::printf("  time %.3f s (%.0f it/s), storage %s (%.1f B/node), world %s\n", r.elapsed_s, rate,
              human_bytes(static_cast<double>(r.storage_bytes)).c_str(),
              r.max_nodes > 0 ? static_cast<double>(r.storage_bytes) / r.max_nodes : 0.0,
              human_bytes(static_cast<double>(r.world_bytes)).c_str());
}

}  // namespace

int cmd_plan(int argc, char** argv) {
  PlanOptions o;
  if (const int code = parse_options(argc, argv, o); code >= 0) return code;
  if (o.help) {
    print_usage(stdout);
    return 0;
  }
  SceneDesc scene;
  SceneLines lines;
  SceneError err;
  if (!load_scene(o.scene, scene, lines, err)) {
    std::fprintf(stderr, "%s\n", err.to_string().c_str());
    return 2;
  }
  RunResult r;
  SvgDrawing drawing;
  drawing.scene = &scene;
  drawing.max_edges = o.svg_max_edges;
  SvgDrawing* want_drawing = o.svg.empty() ? nullptr : &drawing;
  const int code = scene.dim == 2 ? run_dim<2>(o, scene, lines, r, want_drawing)
                                  : run_dim<3>(o, scene, lines, r, want_drawing);
  if (code >= 0) return code;

  if (want_drawing != nullptr) {
    std::string svg_err;
    if (!write_svg(o.svg, drawing, svg_err)) {
      std::fprintf(stderr, "ibrrt: plan: %s\n", svg_err.c_str());
      return 2;
    }
  }
  if (o.json) {
    print_json(o, scene, r);
  } else {
    print_summary(o, scene, r);
  }
  return r.status == Status::solved ? 0 : 1;
}

}  // namespace ibrrt::host
