// ibrrt host port — `ibrrt bench`: planners x scenes x seeds, the paper's Table 1 and Figure 9
// statistics, Figure 10's running-time ratios, a MovingAI mode, CSV / JSON / Markdown and SVG
// charts. The measurement itself is in bench_run.cpp, the statistics in bench_report.cpp, the
// charts in bench_plots.cpp; this file parses the command line, loads the scenes and runs the
// jobs (in parallel with --jobs; the Worlds are shared read-only).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "args/args.hpp"
#include "args/suite.hpp"
#include "cli/commands.hpp"
#include "import/movingai.hpp"
#include "report/bench.hpp"
#include "report/plot_svg.hpp"
#include "scene/world_builder.hpp"

namespace ibrrt::host {
namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

struct MovingAiSource {
  std::string map, scen;
};

// The shared options (args/suite.hpp: scenes as given, expanded by expand_scenes; planners,
// seeds, first seed, eps, nodes, no-stop, markdown, json, quiet) and bench's own.
struct BenchOptions : SuiteOptions {
  std::int32_t nodes_3d = 0;  // 0: nodes
  bool iterations_given = false;
  double optimum = -1;  // -1: from the scene's "# optimum" line
  int jobs = 1;
  std::string csv, trace_csv, plots;
  std::vector<MovingAiSource> movingai;
  int queries = 10;
  std::string from_json;  // redraw the reports of a saved --json run
  BenchRunConfig run{};
};

[[noreturn]] void usage_error(const std::string& what) { exit_usage("ibrrt", what); }

constexpr const char* kUsage =
    "usage: ibrrt bench [SCENE...] [--scenes S1,S2] [--planners P1,P2] [--seeds N] [--first-seed "
    "K]\n"
    "                   [--nodes N] [--nodes-3d N] [--iterations N] [--time-s T] [--eps E1,E2]\n"
    "                   [--optimum C]\n"
    "                   [--no-stop] [--gamma G] [--birrt-step S] [--trace-per-octave K] [--jobs "
    "N]\n"
    "                   [--csv FILE] [--json FILE] [--trace-csv FILE] [--markdown FILE]\n"
    "                   [--plots PREFIX] [--quiet] [--sampling uniform|informed]\n"
    "                   [--prune on|off] [--budget-policy stop|recycle] [--prune-budget N]\n"
    "                   [--recycle-candidates N] [--path-bias P] [--path-bias-radius F]\n"
    "                   [--neighbours K] [--path-opt on|off] [--path-opt-checks N]\n"
    "                   [--extend-other on|off]\n"
    "                   [--movingai MAP SCEN]... [--queries K]\n"
    "       ibrrt bench --from-json FILE [--markdown FILE] [--csv FILE] [--plots PREFIX]\n"
    "Runs every planner on every scene for N seeds (default 50, seeds K .. K+N-1) and prints\n"
    "Markdown tables like the paper's Table 1 and Figure 9: iterations and time to the first\n"
    "solution and to cost <= (1+eps) c* (eps default 0.01; c* from --optimum or the scene's\n"
    "'# optimum' line), the cost reached, Fail (runs that did not reach it), the memory at the\n"
    "target (bytes_required for the nodes held then), the convergence rate, the work per\n"
    "iteration, and Figure 10's running-time ratios when IB-RRT* ran with BiRRT or RRT*.\n"
    "A scene is a file, builtin:NAME, a directory (its *.scene files) or @LIST (a file naming one\n"
    "scene a line, relative to the list's folder). Planners: ib-rrt-star, b-rrt-star, rrt-star,\n"
    "birrt (default all four). A run stops at its target (BiRRT: its first solution) unless\n"
    "--no-stop, at the node cap (--nodes, default 1000000, both trees; --nodes-3d, when given,\n"
    "for the 3D scenes), at --iterations, or at\n"
    "--time-s (default none). --gamma sets Params::gamma (0: the library default);\n"
    "--birrt-step BiRRT's extend step (default a fifth of the bounds' diagonal); --neighbours K\n"
    "Params::max_neighbours (default 128).\n"
    "The planners run as in the paper unless told otherwise: --sampling uniform, --prune off,\n"
    "--budget-policy stop, --path-bias 0, --path-opt off, --extend-other off (ibrrt plan --help\n"
    "describes the alternatives).\n"
    "--plots PREFIX writes SVG charts named PREFIX<scene>-*.svg.\n"
    "--movingai MAP SCEN imports K queries spread evenly over the .scen file (--queries, default\n"
    "10) and runs them to a fixed iteration budget (--iterations, default 20000): the report\n"
    "gives the distribution of cost / c* at the budget and the time to (1+eps) c*, per planner.\n"
    "--from-json FILE redraws the tables and charts of a saved --json run without running.\n";

BenchOptions parse_options(int argc, char** argv) {
  BenchOptions o;
  o.seeds = 50;
  o.eps = {0.01};
  o.nodes = 1'000'000;
  // argv[0] is the subcommand's name.
  const auto own = [&o](ArgWalker& w) {
    const std::string& a = w.word();
    auto next = [&w] { return w.value(); };
    if (a == "--nodes-3d") {
      o.nodes_3d = static_cast<std::int32_t>(parse_int(a, next(), kMinNodes, kMaxNodesLimit));
    } else if (a == "--iterations") {
      o.run.iterations = parse_int(a, next(), 1, INT64_MAX);
      o.iterations_given = true;
    } else if (a == "--time-s") {
      o.run.time_s = parse_double(a, next());
      if (!(o.run.time_s > 0)) usage_error("--time-s must be > 0");
    } else if (a == "--optimum") {
      o.optimum = parse_double(a, next());
      if (!(o.optimum > 0)) usage_error("--optimum must be > 0");
    } else if (a == "--gamma") {
      o.run.params.gamma = static_cast<Scalar>(parse_double(a, next()));
    } else if (a == "--sampling") {
      const std::string v = next();
      if (v != "uniform" && v != "informed")
        usage_error("--sampling: not uniform or informed: '" + v + "'");
      o.run.params.sampling = v == "informed" ? Sampling::informed : Sampling::uniform;
    } else if (a == "--prune") {
      const std::string v = next();
      if (v != "on" && v != "off") usage_error("--prune: not on or off: '" + v + "'");
      o.run.params.prune = v == "on";
    } else if (a == "--budget-policy") {
      const std::string v = next();
      if (v != "stop" && v != "recycle")
        usage_error("--budget-policy: not stop or recycle: '" + v + "'");
      o.run.params.budget_policy = v == "recycle" ? BudgetPolicy::recycle : BudgetPolicy::stop;
    } else if (a == "--path-opt") {
      const std::string v = next();
      if (v != "on" && v != "off") usage_error("--path-opt: not on or off: '" + v + "'");
      o.run.params.path_opt = v == "on";
    } else if (a == "--extend-other") {
      const std::string v = next();
      if (v != "on" && v != "off") usage_error("--extend-other: not on or off: '" + v + "'");
      o.run.params.extend_other_tree = v == "on";
    } else if (a == "--path-opt-checks") {  // (and as many vertex visits, as ibrrt plan sets)
      o.run.params.path_opt_checks =
          static_cast<std::int32_t>(parse_int(a, next(), 1, kMaxPathOptWork));
      o.run.params.path_opt_vertices = o.run.params.path_opt_checks;
    } else if (a == "--neighbours") {
      o.run.params.max_neighbours =
          static_cast<std::int32_t>(parse_int(a, next(), 1, kMaxNeighboursLimit));
    } else if (a == "--path-bias") {
      const double v = parse_double(a, next());
      if (!(v >= 0 && v <= 1)) usage_error("--path-bias must be in [0, 1]");
      o.run.params.path_bias = static_cast<Scalar>(v);
    } else if (a == "--path-bias-radius") {
      const double v = parse_double(a, next());
      if (!(v > 0 && v <= double{kMaxPathBiasRadius}))
        usage_error("--path-bias-radius must be in (0, 64]");
      o.run.params.path_bias_radius = static_cast<Scalar>(v);
    } else if (a == "--prune-budget") {
      o.run.params.prune_budget =
          static_cast<std::int32_t>(parse_int(a, next(), 1, kMaxPruneBudget));
    } else if (a == "--recycle-candidates") {
      o.run.params.recycle_candidates =
          static_cast<std::int32_t>(parse_int(a, next(), 1, kMaxRecycleCandidates));
    } else if (a == "--birrt-step") {
      o.run.birrt_step = static_cast<Scalar>(parse_double(a, next()));
      if (!(o.run.birrt_step > 0)) usage_error("--birrt-step must be > 0");
    } else if (a == "--trace-per-octave") {
      o.run.trace_per_octave = static_cast<int>(parse_int(a, next(), 1, 64));
    } else if (a == "--jobs") {
      o.jobs = static_cast<int>(parse_int(a, next(), 1, 256));
    } else if (a == "--movingai") {
      MovingAiSource m;
      m.map = next();
      m.scen = w.following();
      o.movingai.push_back(m);
    } else if (a == "--queries") {
      o.queries = static_cast<int>(parse_int(a, next(), 1, 100'000));
    } else if (a.rfind("-", 0) == 0) {
      usage_error("bench: unknown option '" + a + "' (see 'ibrrt bench --help')");
    } else {
      o.scenes.push_back(a);
    }
  };
  read_suite_command_line(argc, argv, kUsage, o,
                          {{"--csv", &o.csv},
                           {"--trace-csv", &o.trace_csv},
                           {"--plots", &o.plots},
                           {"--from-json", &o.from_json}},
                          own);
  o.run.eps = o.eps;
  o.run.stop_at_target = o.stop_at_target;
  if (o.planners.empty()) {
    o.planners = {"ib-rrt-star", "b-rrt-star", "rrt-star", "birrt"};
  } else {
    const std::vector<std::string> planners = o.planners;
    o.planners.clear();
    for (const auto& p : planners) {
      if (!bench_planner_known(p)) {
        usage_error("unknown planner '" + p +
                    "' (expected ib-rrt-star, b-rrt-star, rrt-star or birrt)");
      }
      if (std::find(o.planners.begin(), o.planners.end(), p) == o.planners.end())
        o.planners.push_back(p);
    }
  }
  if (!o.movingai.empty()) {
    if (!o.scenes.empty()) usage_error("--movingai runs its own queries: give no scenes with it");
    o.run.stop_at_target = false;
    if (!o.iterations_given) o.run.iterations = 20'000;
  }
  if (o.scenes.empty() && o.movingai.empty()) o.scenes.push_back("builtin:cluttered-a");
  o.run.params.max_nodes = o.nodes;
  o.run.max_nodes_3d = o.nodes_3d;
  if (validate(o.run.params) != Status::ok) usage_error("--nodes / --gamma out of range");
  if (o.nodes_3d > 0) {
    Params p3 = o.run.params;
    p3.max_nodes = o.nodes_3d;
    if (validate(p3) != Status::ok) usage_error("--nodes-3d out of range");
  }
  return o;
}

// Scene arguments to scene names: directories give their *.scene files (sorted), @LIST the
// lines of a list file.
std::vector<std::string> expand_scenes(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (const std::string& a : args) {
    if (a.rfind("builtin:", 0) == 0) {
      out.push_back(a);
    } else if (a[0] == '@') {
      const fs::path list = a.substr(1);
      std::ifstream in(list);
      if (!in) usage_error("cannot read the scene list '" + list.string() + "'");
      std::string line;
      while (std::getline(in, line)) {
        const std::size_t hash = line.find('#');
        if (hash != std::string::npos) line.resize(hash);
        while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back())))
          line.pop_back();
        std::size_t b = 0;
        while (b < line.size() && std::isspace(static_cast<unsigned char>(line[b]))) ++b;
        line = line.substr(b);
        if (line.empty()) continue;
        const fs::path p = line;
        out.push_back(p.is_absolute() || line.rfind("builtin:", 0) == 0
                          ? line
                          : (list.parent_path() / p).lexically_normal().string());
      }
    } else if (fs::is_directory(a)) {
      std::vector<std::string> files;
      for (const auto& e : fs::directory_iterator(a)) {
        if (e.path().extension() == ".scene") files.push_back(e.path().string());
      }
      std::sort(files.begin(), files.end());
      if (files.empty()) usage_error("no *.scene files in '" + a + "'");
      out.insert(out.end(), files.begin(), files.end());
    } else {
      out.push_back(a);
    }
  }
  return out;
}

struct LoadedScene {
  SceneDesc desc;
  std::unique_ptr<HostWorld<2>> w2;
  std::unique_ptr<HostWorld<3>> w3;
  double optimum = -1;
  std::string group;  // MovingAI: the map
};

bool build(LoadedScene& s, const SceneLines& lines, SceneError& err) {
  if (s.desc.dim == 2) {
    s.w2 = std::make_unique<HostWorld<2>>();
    return build_world<2>(s.desc, lines, *s.w2, err);
  }
  s.w3 = std::make_unique<HostWorld<3>>();
  return build_world<3>(s.desc, lines, *s.w3, err);
}

void load_movingai(const BenchOptions& o, std::vector<LoadedScene>& scenes) {
  for (const MovingAiSource& m : o.movingai) {
    std::vector<MovingAiQuery> queries;
    SceneError err;
    if (!read_movingai_scen(m.scen, queries, err)) usage_error(err.to_string());
    if (queries.empty()) usage_error(m.scen + ": no queries");
    // Evenly spread over the file: .scen files are sorted by difficulty (bucket).
    const int n = std::min<int>(o.queries, static_cast<int>(queries.size()));
    const std::string stem = fs::path(m.map).stem().string();
    for (int k = 0; k < n; ++k) {
      const int q = 1 + static_cast<int>((static_cast<long long>(k) * 2 + 1) *
                                         static_cast<long long>(queries.size()) / (2LL * n));
      LoadedScene s;
      if (!import_movingai(m.map, m.scen, q, MovingAiOptions{}, s.desc, err)) {
        usage_error(err.to_string());
      }
      s.desc.name = stem + "#" + std::to_string(q);
      s.group = stem;
      if (!build(s, SceneLines{}, err)) usage_error(err.to_string());
      s.optimum = s.desc.optimum;
      if (!(s.optimum > 0)) usage_error(s.desc.name + ": the importer gave no optimum");
      scenes.push_back(std::move(s));
    }
  }
}

// MovingAI report: per map and planner, cost / c* at the iteration budget and the time to the
// first target, over every query and seed.
std::string movingai_markdown(const BenchOptions& o, const std::vector<LoadedScene>& scenes,
                              const std::vector<RunRecord>& runs) {
  std::map<std::string, std::string> group_of;
  std::vector<std::string> groups;
  for (const auto& s : scenes) {
    group_of[s.desc.name] = s.group;
    if (std::find(groups.begin(), groups.end(), s.group) == groups.end()) groups.push_back(s.group);
  }
  char eps[32];
  std::snprintf(eps, sizeof eps, "%g", o.run.eps[0]);
  std::ostringstream md;
  md << "\n#### MovingAI: cost / c* after " << o.run.iterations << " iterations, and time to (1 + "
     << eps << ") c*\n\n"
     << "Over " << o.queries << " queries per map spread evenly over the .scen file, " << o.seeds
     << " seed(s) each; c* is euclid_opt_anya. Unsolved runs count as cost / c* = inf; the time "
        "quantiles are over the runs that reached the target.\n\n";
  md << "| Map | Planner | runs | solved | reached | cost/c* q10 | q25 | median | q75 | q90 | t* "
        "median (s) | t* q90 (s) |\n";
  md << "|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";
  auto f = [](double v, int d) {
    if (std::isnan(v)) return std::string("–");
    if (std::isinf(v)) return std::string("inf");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", d, v);
    return std::string(buf);
  };
  for (const auto& g : groups) {
    for (const auto& p : o.planners) {
      std::vector<double> ratio, t;
      int n = 0, solved = 0;
      for (const auto& r : runs) {
        if (r.planner != p || group_of[r.scene] != g) continue;
        ++n;
        if (r.final_cost > 0) ++solved;
        ratio.push_back(r.final_cost > 0 ? r.final_cost / r.optimum
                                         : std::numeric_limits<double>::infinity());
        if (!r.targets.empty() && r.targets[0].iteration >= 0) t.push_back(r.targets[0].time_s);
      }
      if (n == 0) continue;
      md << "| " << g << " | " << p << " | " << n << " | " << solved << " | " << t.size() << " | "
         << f(quantile(ratio, 0.1), 4) << " | " << f(quantile(ratio, 0.25), 4) << " | "
         << f(quantile(ratio, 0.5), 4) << " | " << f(quantile(ratio, 0.75), 4) << " | "
         << f(quantile(ratio, 0.9), 4) << " | " << f(quantile(t, 0.5), 3) << " | "
         << f(quantile(t, 0.9), 3) << " |\n";
    }
  }
  return md.str();
}

void write_or_die(const std::string& file, const std::string& text) {
  std::string err;
  if (!write_text_file(file, text, err)) usage_error(err);
}

// --from-json: the reports and charts of a saved run, nothing run again.
int redraw(const BenchOptions& o) {
  std::ifstream in(o.from_json, std::ios::binary);
  if (!in) usage_error("cannot read '" + o.from_json + "'");
  std::stringstream text;
  text << in.rdbuf();
  BenchReportOptions ro;
  std::vector<RunRecord> runs;
  std::string err;
  if (!bench_from_json(text.str(), ro, runs, err)) usage_error(o.from_json + ": " + err);
  const std::string md = bench_markdown(ro, runs);
  std::cout << md;
  if (!o.markdown.empty()) write_or_die(o.markdown, md);
  if (!o.csv.empty()) write_or_die(o.csv, bench_csv(ro, runs));
  if (!o.trace_csv.empty()) write_or_die(o.trace_csv, bench_trace_csv(runs));
  if (!o.plots.empty()) {
    (void)write_bench_plots(ro, runs, o.plots, err);
    if (!err.empty()) usage_error(err);
  }
  return 0;
}

}  // namespace

int cmd_bench(int argc, char** argv) {
  const BenchOptions o = parse_options(argc, argv);
  if (!o.from_json.empty()) return redraw(o);
  std::vector<LoadedScene> scenes;
  for (const std::string& name : expand_scenes(o.scenes)) {
    LoadedScene s;
    SceneLines lines;
    SceneError err;
    if (!load_scene(name, s.desc, lines, err) || !build(s, lines, err)) {
      std::cerr << err.to_string() << "\n";
      return 2;
    }
    s.desc.name = name;
    s.optimum = o.optimum > 0 ? o.optimum : s.desc.optimum;
    if (!(s.optimum > 0) && o.run.stop_at_target) {
      std::cerr << "ibrrt: " << name
                << ": no optimum known (give --optimum, a '# optimum' line, or --no-stop)\n";
      return 2;
    }
    scenes.push_back(std::move(s));
  }
  load_movingai(o, scenes);

  struct Job {
    std::size_t scene;
    std::string planner;
    std::uint64_t seed;
  };
  std::vector<Job> jobs;
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    for (const auto& p : o.planners) {
      for (int k = 0; k < o.seeds; ++k) jobs.push_back({s, p, o.first_seed + std::uint64_t(k)});
    }
  }
  std::vector<RunRecord> runs(jobs.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex progress_mutex;
  const bool tty = ::isatty(2) != 0;
  int last_decile = 0;
  const auto t0 = Clock::now();
  auto worker = [&] {
    for (std::size_t j; (j = next.fetch_add(1)) < jobs.size();) {
      const Job& job = jobs[j];
      const LoadedScene& s = scenes[job.scene];
      runs[j] = s.desc.dim == 2 ? bench_run(job.planner, s.desc, *s.w2, job.seed, s.optimum, o.run)
                                : bench_run(job.planner, s.desc, *s.w3, job.seed, s.optimum, o.run);
      const std::size_t d = done.fetch_add(1) + 1;
      if (o.quiet) continue;
      std::lock_guard<std::mutex> lock(progress_mutex);
      const double el = std::chrono::duration<double>(Clock::now() - t0).count();
      const double frac = static_cast<double>(d) / static_cast<double>(jobs.size());
      const double eta = el / frac - el;
      if (tty) {
        const int width = 30;
        const int filled = static_cast<int>(width * frac);
        std::fprintf(stderr, "\r[%s%s] %zu/%zu runs, %.0f s, ~%.0f s left  ",
                     std::string(static_cast<std::size_t>(filled), '#').c_str(),
                     std::string(static_cast<std::size_t>(width - filled), '.').c_str(), d,
                     jobs.size(), el, eta);
        if (d == jobs.size()) std::fprintf(stderr, "\n");
      } else if (static_cast<int>(frac * 10) > last_decile || d == jobs.size()) {
        last_decile = static_cast<int>(frac * 10);
        std::fprintf(stderr, "bench: %zu/%zu runs, %.0f s, ~%.0f s left\n", d, jobs.size(), el,
                     eta);
      }
    }
  };
  std::vector<std::thread> threads;
  const int n_threads =
      std::min<int>(o.jobs, static_cast<int>(std::max<std::size_t>(1, jobs.size())));
  for (int t = 0; t < n_threads; ++t) threads.emplace_back(worker);
  for (auto& t : threads) t.join();

  BenchReportOptions ro;
  for (const auto& s : scenes) ro.scenes.push_back(s.desc.name);
  ro.planners = o.planners;
  ro.eps = o.run.eps;
  ro.nodes = o.nodes;
  ro.nodes_3d = o.nodes_3d;
  ro.iterations = o.run.iterations;
  ro.time_s = o.run.time_s;
  ro.stop_at_target = o.run.stop_at_target;
  const std::string md =
      o.movingai.empty() ? bench_markdown(ro, runs) : movingai_markdown(o, scenes, runs);
  std::cout << md;
  if (!o.markdown.empty()) write_or_die(o.markdown, md);
  if (!o.csv.empty()) write_or_die(o.csv, bench_csv(ro, runs));
  if (!o.trace_csv.empty()) write_or_die(o.trace_csv, bench_trace_csv(runs));
  if (!o.json.empty()) write_or_die(o.json, bench_json(ro, runs));
  if (!o.plots.empty() && o.movingai.empty()) {
    std::string err;
    const auto files = write_bench_plots(ro, runs, o.plots, err);
    if (!err.empty()) usage_error(err);
    if (!o.quiet)
      std::fprintf(stderr, "bench: wrote %zu charts (%s*.svg)\n", files.size(), o.plots.c_str());
  }
  return 0;
}

}  // namespace ibrrt::host
