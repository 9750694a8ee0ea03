// `ibrrt robustness`: every planner on many generated scenes of every family (generate.hpp), with
// several seeds each, and how often and how soon each finds a path. A fixed benchmark shows what
// its few scenes show; a planner that is starved on one scene in ten only shows up over many
// scenes, and the report names the worst scenes and seeds so that each can be replayed.
//
// A run uses `ibrrt plan`'s defaults (ibrrt::tuned_params(), 100,000 nodes) unless --paper, stops
// at --iterations (default 60,000) or, once it has a path, at the budget iteration B (--budget,
// default 5,000) where its cost is read: the cost ratio at a fixed budget.
#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "args/args.hpp"
#include "cli/commands.hpp"
#include "generate/generate.hpp"
#include "ibrrt/ibrrt.hpp"
#include "report/json.hpp"
#include "scene/scene.hpp"
#include "scene/world_builder.hpp"

namespace ibrrt::host {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kNever = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* const kAllFamilies =
    "clutter-2d,pocket-2d,bugtrap-2d,maze-2d,slits-2d,forest-2d,clutter-gap0-2d,"
    "clutter-3d,pocket-3d,bugtrap-3d,slits-3d,forest-3d";

void print_usage(std::FILE* to) {
  std::fprintf(
      to,
      "usage: ibrrt robustness [--families F1,F2,...] [--scenes N] [--first-scene K] [--seeds K]\n"
      "                        [--planners P1,P2,...] [--iterations N] [--budget B] [--paper]\n"
      "                        [--extend-other on|off]\n"
      "                        [--jobs N] [--markdown FILE] [--csv FILE] [--scenes-dir DIR]\n"
      "                        [--ompl-json FILE] [--quiet]\n"
      "Generates N scenes of each family (ibrrt generate FAMILY --dim D --seed S, S = K .. K+N-1;\n"
      "a family is NAME-2d or NAME-3d, NAME-gap0-Dd for --min-gap 0; default\n"
      "%s) and runs every planner (ib-rrt-star, b-rrt-star, rrt-star, birrt)\n"
      "with seeds 1 .. K (default 10) on each, with ibrrt plan's defaults (tuned_params(), "
      "100,000\n"
      "nodes; --paper: Params{}). A run stops at --iterations (default 60000) or, with a path, at\n"
      "iteration B (--budget, default 5000), where its cost / c* is read. Reports per family and\n"
      "planner: scenes with a path (by the exact solver, where it applies), solved runs, first-\n"
      "solution iterations and time (median, p95, max), cost / c* at B, and the worst runs with\n"
      "the commands that replay them; on scenes the exact solver proves unconnected, any path\n"
      "returned is an error. --scenes-dir writes the scenes (for ibrrt-vs-ompl --scenes);\n"
      "--ompl-json FILE reads ibrrt-vs-ompl's --json runs on them and adds its planners' rows\n"
      "(time to the first solution; the cost at the end of the run for optimisers).\n"
      "Exit status: 0 done, 1 a path was returned on an unconnected scene, 2 bad arguments.\n",
      kAllFamilies);
}

int usage_error(const std::string& message) {
  std::fprintf(stderr, "ibrrt: robustness: %s (see 'ibrrt robustness --help')\n", message.c_str());
  return 2;
}

struct Family {
  std::string name;  // as given, e.g. pocket-2d
  GenerateOptions options;
};

bool parse_family(const std::string& spec, Family& f) {
  f.name = spec;
  std::string base = spec;
  if (base.size() < 4 || base[base.size() - 3] != '-' || base.back() != 'd') return false;
  f.options.dim = base[base.size() - 2] - '0';
  base.resize(base.size() - 3);
  constexpr std::string_view kGap0 = "-gap0";
  if (base.size() > kGap0.size() &&
      base.compare(base.size() - kGap0.size(), kGap0.size(), kGap0) == 0) {
    f.options.min_gap = 0;
    base.resize(base.size() - kGap0.size());
  }
  f.options.family = base;
  return f.options.dim == 2 || f.options.dim == 3;
}

struct Scene {
  const Family* family = nullptr;
  std::uint64_t seed = 0;
  SceneDesc desc;
  int connected = 0;  // annotate_optimum: +1 (optimum known), 0 unknown, -1 proven unconnected
  std::unique_ptr<HostWorld<2>> world2;
  std::unique_ptr<HostWorld<3>> world3;
  std::string error;  // the world could not be built (start or goal blocked...)
};

struct Run {
  const Scene* scene = nullptr;
  std::string planner;
  std::uint64_t seed = 0;
  bool solved = false;
  std::int64_t first_iteration = -1;
  double first_time_s = -1;
  double cost_at_budget = -1;  // -1: no path by B
  std::int64_t iterations = 0;
  bool path_ok = true;  // the returned path starts at start, ends at goal, and is free
};

template <template <int> class P, int Dim>
void run_one(const World<Dim>& world, const SceneDesc& s, const Params& base, std::int64_t cap,
             std::int64_t budget, Run& r) {
  Params params = base;
  params.seed = r.seed;
  AlignedBuffer storage(P<Dim>::bytes_required(params));
  P<Dim> planner;
  if (planner.init(params, world, to_vec<Dim>(s.start), to_vec<Dim>(s.goal), storage.data(),
                   storage.size()) != Status::ok) {
    r.path_ok = false;
    return;
  }
  const Clock::time_point t0 = Clock::now();
  while (planner.iterations() < cap) {
    const Status st = planner.step();
    if (st != Status::ok) break;
    if (planner.has_solution() && r.first_iteration < 0) {
      r.first_iteration = planner.iterations();
      r.first_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    }
    if (planner.iterations() == budget && planner.has_solution()) {
      r.cost_at_budget = static_cast<double>(planner.best_cost());
    }
    if (planner.has_solution() && planner.iterations() >= budget) break;
  }
  r.iterations = planner.iterations();
  r.solved = planner.has_solution();
  if (r.solved && r.cost_at_budget < 0) r.cost_at_budget = static_cast<double>(planner.best_cost());
  if (r.solved) {
    std::vector<Vec<Dim>> path(static_cast<std::size_t>(planner.best_path_size()));
    std::int32_t n = 0;
    r.path_ok =
        planner.best_path(path.data(), static_cast<std::int32_t>(path.size()), &n) == Status::ok &&
        n >= 2;
    for (std::int32_t i = 1; r.path_ok && i < n; ++i) {
      r.path_ok = world.motion_free(path[static_cast<std::size_t>(i - 1)],
                                    path[static_cast<std::size_t>(i)]);
    }
  }
}

template <int Dim>
void run_dim(const World<Dim>& world, const SceneDesc& s, const Params& params, std::int64_t cap,
             std::int64_t budget, Run& r) {
  if (r.planner == "ib-rrt-star") run_one<IbRrtStar, Dim>(world, s, params, cap, budget, r);
  if (r.planner == "b-rrt-star") run_one<BRrtStar, Dim>(world, s, params, cap, budget, r);
  if (r.planner == "rrt-star") run_one<RrtStar, Dim>(world, s, params, cap, budget, r);
  if (r.planner == "birrt") run_one<BiRrt, Dim>(world, s, params, cap, budget, r);
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const auto hi = std::min(v.size() - 1, lo + 1);
  if (std::isinf(v[hi])) return at > static_cast<double>(lo) || std::isinf(v[lo]) ? kNever : v[lo];
  return v[lo] + (v[hi] - v[lo]) * (at - static_cast<double>(lo));
}

std::string number(double v, const char* format = "%.0f") {
  if (!std::isfinite(v)) return "–";
  char b[48];
  std::snprintf(b, sizeof(b), format, v);
  return b;
}

std::string ms(double s) {
  if (!std::isfinite(s)) return "–";
  char b[48];
  if (s < 0.01) {
    std::snprintf(b, sizeof(b), "%.2f ms", s * 1e3);
  } else if (s < 1) {
    std::snprintf(b, sizeof(b), "%.1f ms", s * 1e3);
  } else {
    std::snprintf(b, sizeof(b), "%.2f s", s);
  }
  return b;
}

}  // namespace

int cmd_robustness(int argc, char** argv) {
  std::vector<std::string> family_names = split_list(kAllFamilies);
  std::vector<std::string> planners = {"ib-rrt-star", "b-rrt-star", "rrt-star", "birrt"};
  int scene_count = 20, seeds = 10, jobs = 1;
  std::uint64_t first_scene = 1;
  std::int64_t cap = 60000, budget = 5000;
  bool paper = false, quiet = false;
  int extend_other = -1;  // --extend-other on|off: Params::extend_other_tree (-1: as the set)
  std::string markdown, csv, scenes_dir, ompl_json;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--help" || a == "-h") {
      print_usage(stdout);
      return 0;
    }
    auto next = [&](std::string_view& v) {
      if (i + 1 >= argc) return false;
      v = argv[++i];
      return true;
    };
    std::string_view v;
    bool ok = true;
    if (a == "--families") {
      ok = next(v);
      family_names = split_list(v);
    } else if (a == "--planners") {
      ok = next(v);
      planners = split_list(v);
    } else if (a == "--scenes") {
      ok = next(v) && parse_exact(v, scene_count) && scene_count >= 1 && scene_count <= 100000;
    } else if (a == "--first-scene") {
      ok = next(v) && parse_exact(v, first_scene);
    } else if (a == "--seeds") {
      ok = next(v) && parse_exact(v, seeds) && seeds >= 1 && seeds <= 10000;
    } else if (a == "--iterations") {
      ok = next(v) && parse_exact(v, cap) && cap >= 1;
    } else if (a == "--budget") {
      ok = next(v) && parse_exact(v, budget) && budget >= 1;
    } else if (a == "--jobs") {
      ok = next(v) && parse_exact(v, jobs) && jobs >= 1 && jobs <= 256;
    } else if (a == "--paper") {
      paper = true;
    } else if (a == "--extend-other") {
      ok = next(v) && (v == "on" || v == "off");
      if (ok) extend_other = v == "on" ? 1 : 0;
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a == "--markdown") {
      ok = next(v);
      markdown = std::string(v);
    } else if (a == "--csv") {
      ok = next(v);
      csv = std::string(v);
    } else if (a == "--ompl-json") {
      ok = next(v);
      ompl_json = std::string(v);
    } else if (a == "--scenes-dir") {
      ok = next(v);
      scenes_dir = std::string(v);
    } else {
      return usage_error("unknown argument '" + std::string(a) + "'");
    }
    if (!ok) return usage_error(std::string(a) + ": missing or bad value");
  }
  for (const std::string& p : planners) {
    if (p != "ib-rrt-star" && p != "b-rrt-star" && p != "rrt-star" && p != "birrt") {
      return usage_error("unknown planner '" + p + "'");
    }
  }
  std::vector<Family> families(family_names.size());
  for (std::size_t k = 0; k < families.size(); ++k) {
    if (!parse_family(family_names[k], families[k])) {
      return usage_error("bad family '" + family_names[k] + "' (NAME-2d, NAME-3d, NAME-gap0-2d)");
    }
  }

  // The scenes, their exact answers and worlds.
  std::vector<std::unique_ptr<Scene>> scenes;
  for (const Family& f : families) {
    for (int k = 0; k < scene_count; ++k) {
      auto s = std::make_unique<Scene>();
      s->family = &f;
      s->seed = first_scene + static_cast<std::uint64_t>(k);
      GenerateOptions o = f.options;
      o.seed = s->seed;
      std::string message;
      if (!generate_scene(o, s->desc, message)) return usage_error(f.name + ": " + message);
      s->connected = annotate_optimum(s->desc);
      SceneError err;
      const SceneLines lines;
      bool built = false;
      if (o.dim == 2) {
        s->world2 = std::make_unique<HostWorld<2>>();
        built = build_world<2>(s->desc, lines, *s->world2, err);
      } else {
        s->world3 = std::make_unique<HostWorld<3>>();
        built = build_world<3>(s->desc, lines, *s->world3, err);
      }
      if (!built) s->error = err.message;
      if (!scenes_dir.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(scenes_dir + "/" + f.name, ec);
        std::ofstream(scenes_dir + "/" + f.name + "/" + s->desc.name + ".scene")
            << write_scene(s->desc);
      }
      scenes.push_back(std::move(s));
    }
  }

  Params base = paper ? Params{} : tuned_params(Params{});
  if (extend_other >= 0) base.extend_other_tree = extend_other == 1;
  std::vector<Run> runs;
  for (const auto& s : scenes) {
    if (!s->error.empty()) continue;
    for (const std::string& p : planners) {
      for (int seed = 1; seed <= seeds; ++seed) {
        Run r;
        r.scene = s.get();
        r.planner = p;
        r.seed = static_cast<std::uint64_t>(seed);
        runs.push_back(r);
      }
    }
  }
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::mutex print;
  const Clock::time_point t0 = Clock::now();
  auto worker = [&] {
    for (std::size_t i = next++; i < runs.size(); i = next++) {
      Run& r = runs[i];
      if (r.scene->world2) run_dim<2>(*r.scene->world2, r.scene->desc, base, cap, budget, r);
      if (r.scene->world3) run_dim<3>(*r.scene->world3, r.scene->desc, base, cap, budget, r);
      const std::size_t d = ++done;
      if (!quiet && (d % 200 == 0 || d == runs.size())) {
        const std::lock_guard<std::mutex> lock(print);
        std::fprintf(stderr, "[%6.0f s] %zu of %zu runs\n",
                     std::chrono::duration<double>(Clock::now() - t0).count(), d, runs.size());
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();

  // OMPL's runs on the same scenes (ibrrt-vs-ompl --json, one object a line): matched by the
  // scene's name, which is its file name without .scene.
  struct OmplRun {
    const Scene* scene = nullptr;
    std::string planner;
    double first_time_s = -1;
  };
  std::vector<OmplRun> ompl_runs;
  std::vector<std::string> ompl_planners;
  if (!ompl_json.empty()) {
    std::ifstream in(ompl_json);
    if (!in) return usage_error("cannot read " + ompl_json);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      if (line.empty()) continue;
      Json v;
      std::string err;
      if (!parse_json(line, v, err) || !v.is_object()) {
        std::fprintf(stderr, "%s:%d: not a JSON object: %s\n", ompl_json.c_str(), n, err.c_str());
        return 2;
      }
      const std::string scene = json_string(v, "scene");
      const std::string planner = json_string(v, "planner");
      const double first = json_number(v, "first_time_s", std::nan(""));
      if (!v.contains("scene") || !v.contains("planner") || std::isnan(first)) {
        std::fprintf(stderr, "%s:%d: a run needs scene, planner and first_time_s\n",
                     ompl_json.c_str(), n);
        return 2;
      }
      OmplRun r;
      for (const auto& s : scenes) {
        if (s->desc.name == scene) r.scene = s.get();
      }
      if (r.scene == nullptr) continue;  // a scene of another campaign
      r.planner = planner;
      r.first_time_s = first;
      if (std::find(ompl_planners.begin(), ompl_planners.end(), r.planner) == ompl_planners.end()) {
        ompl_planners.push_back(r.planner);
      }
      ompl_runs.push_back(r);
    }
  }

  // The report.
  std::ostringstream md;
  int exit_code = 0;
  md << "Settings: " << scene_count << " scenes per family (generator seeds " << first_scene
     << " .. " << first_scene + static_cast<std::uint64_t>(scene_count) - 1
     << "), planner seeds 1 .. " << seeds << ", "
     << (paper ? "Params{} (the paper's planners)" : "ibrrt plan's defaults (tuned_params())")
     << ", 100,000 nodes, at most " << cap << " iterations, cost read at iteration " << budget
     << "; " << runs.size() << " runs in " << number(wall, "%.0f") << " s with " << jobs
     << " job(s).\n\n";
  md << "| family | scenes: with a path / proven none / unknown | planner | solved (of runs on "
        "scenes not proven unconnected) | first solution, iterations: median / p95 / max | time: "
        "median / p95 / max | cost / c* at "
     << budget << ": median / p95 |\n|---|---|---|--:|---|---|---|\n";
  std::ostringstream worst;
  std::ostringstream csv_text;
  csv_text << "family,scene_seed,planner,seed,connected,solved,first_iteration,first_time_s,"
              "cost_at_budget,optimum,iterations,path_ok\n";
  for (const Family& f : families) {
    int with_path = 0, none = 0, unknown = 0;
    for (const auto& s : scenes) {
      if (s->family != &f) continue;
      if (s->connected > 0) ++with_path;
      if (s->connected < 0) ++none;
      if (s->connected == 0) ++unknown;
    }
    for (const std::string& p : planners) {
      int total = 0, solved = 0, wrong = 0;
      std::vector<double> first_i, first_t, ratio;
      std::vector<const Run*> mine;
      for (const Run& r : runs) {
        if (r.scene->family != &f || r.planner != p) continue;
        csv_text << f.name << ',' << r.scene->seed << ',' << p << ',' << r.seed << ','
                 << r.scene->connected << ',' << (r.solved ? 1 : 0) << ',' << r.first_iteration
                 << ',' << r.first_time_s << ',' << r.cost_at_budget << ',' << r.scene->desc.optimum
                 << ',' << r.iterations << ',' << (r.path_ok ? 1 : 0) << '\n';
        if (!r.path_ok || (r.scene->connected < 0 && r.solved)) {
          ++wrong;
          exit_code = 1;
        }
        if (r.scene->connected < 0) continue;
        ++total;
        mine.push_back(&r);
        // An unsolved run counts as beyond the cap in the quantiles (so p95 can read "> cap").
        first_i.push_back(r.solved ? static_cast<double>(r.first_iteration) : kNever);
        first_t.push_back(r.solved ? r.first_time_s : kNever);
        if (r.solved && r.scene->desc.optimum > 0) {
          ratio.push_back(r.cost_at_budget / r.scene->desc.optimum);
        }
        solved += r.solved ? 1 : 0;
      }
      auto it_text = [&](double q) {
        const double v = quantile(first_i, q);
        return std::isinf(v) ? "> " + std::to_string(cap) : number(v);
      };
      auto t_text = [&](double q) {
        const double v = quantile(first_t, q);
        return std::isinf(v) ? std::string("none") : ms(v);
      };
      md << "| " << f.name << " | " << with_path << " / " << none << " / " << unknown << " | " << p
         << " | " << solved << " of " << total << " ("
         << number(total > 0 ? 100.0 * solved / total : kNaN, "%.1f") << " %)"
         << (wrong > 0 ? " **" + std::to_string(wrong) + " wrong paths**" : "") << " | "
         << it_text(0.5) << " / " << it_text(0.95) << " / " << it_text(1.0) << " | " << t_text(0.5)
         << " / " << t_text(0.95) << " / " << t_text(1.0) << " | "
         << number(quantile(ratio, 0.5), "%.4f") << " / " << number(quantile(ratio, 0.95), "%.4f")
         << " |\n";
      // The two worst runs: unsolved first, then the latest first solutions.
      std::sort(mine.begin(), mine.end(), [](const Run* x, const Run* y) {
        const double a = x->solved ? static_cast<double>(x->first_iteration) : kNever;
        const double b = y->solved ? static_cast<double>(y->first_iteration) : kNever;
        if (a != b) return a > b;
        return x->scene->seed != y->scene->seed ? x->scene->seed < y->scene->seed
                                                : x->seed < y->seed;
      });
      for (std::size_t k = 0; k < std::min<std::size_t>(2, mine.size()); ++k) {
        const Run& r = *mine[k];
        const GenerateOptions& o = f.options;
        worst << "| " << f.name << " | " << p << " | "
              << (r.solved ? number(static_cast<double>(r.first_iteration))
                           : "none in " + std::to_string(cap))
              << " | `ibrrt generate " << o.family << " --dim " << o.dim << " --seed "
              << r.scene->seed << (o.min_gap == 0 ? " --min-gap 0" : "")
              << " --out s.scene && ibrrt plan s.scene --planner " << p << " --seed " << r.seed
              << " --iterations " << cap
              << (paper ? " --sampling uniform --prune off --path-bias 0 --budget-policy stop" : "")
              << "` |\n";
      }
    }
  }
  if (!ompl_planners.empty()) {
    md << "\nOMPL's planners on the same scenes (ibrrt-vs-ompl, one seed stream; time to the "
          "first solution, an unsolved run counted as never):\n\n| family | planner | solved | "
          "first solution, time: median / p95 / max |\n|---|---|--:|---|\n";
    for (const Family& f : families) {
      for (const std::string& p : ompl_planners) {
        int total = 0, solved = 0;
        std::vector<double> t;
        for (const OmplRun& r : ompl_runs) {
          if (r.scene->family != &f || r.planner != p || r.scene->connected < 0) continue;
          ++total;
          solved += r.first_time_s >= 0 ? 1 : 0;
          t.push_back(r.first_time_s >= 0 ? r.first_time_s : kNever);
        }
        if (total == 0) continue;
        auto t_text = [&](double q) {
          const double v = quantile(t, q);
          return std::isinf(v) ? std::string("none") : ms(v);
        };
        md << "| " << f.name << " | OMPL " << p << " | " << solved << " of " << total << " | "
           << t_text(0.5) << " / " << t_text(0.95) << " / " << t_text(1.0) << " |\n";
      }
    }
  }
  md << "\nThe worst runs (unsolved first, then the latest first solutions), each with the "
        "commands "
        "that replay it:\n\n| family | planner | first solution (iterations) | replay "
        "|\n|---|---|--:|---|\n"
     << worst.str();
  const std::string text = md.str();
  if (markdown.empty()) {
    std::fputs(text.c_str(), stdout);
  } else {
    std::ofstream(markdown) << text;
  }
  if (!csv.empty()) std::ofstream(csv) << csv_text.str();
  return exit_code;
}

}  // namespace ibrrt::host
