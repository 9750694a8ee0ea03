// ibrrt-vs-ompl — ibrrt's planners against OMPL's on the same scenes, with the same exact
// collision tests, on the same machine in the same run (docs/ompl.md; scripts/vs-ompl.sh).
//
// Runs are sequential (timings are not shared with a second run on the other core) and
// interleaved: for each scene and seed, every planner once, so drifting machine load touches all
// planners alike. ibrrt's planners run through ibrrt's own API with seeds first-seed, ...; OMPL's
// through ompl::base::Planner on the adapter, with OMPL's RNG seeded once (--ompl-seed), so the
// whole run is repeatable up to timing.
#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "args/args.hpp"
#include "args/suite.hpp"
#include "ibrrt_ompl/adapter.hpp"
#include "ibrrt_ompl/planners.hpp"
#include "report.hpp"
#include "report/json.hpp"
#include "runs.hpp"
#include "scene/world_builder.hpp"

namespace ibrrt::vs_ompl {
namespace {

struct SceneArg {
  std::string source;
  double ibrrt_budget_s = -1;  // -1: the global budget
  double ompl_budget_s = -1;
};

// The options shared with `ibrrt bench` (args/suite.hpp: scenes as given, planners, seeds, first
// seed, eps, nodes, no-stop, markdown, json, quiet) and the tool's own.
struct Options : host::SuiteOptions {
  std::vector<SceneArg> scene_args;  // scenes with their budgets
  std::uint32_t ompl_seed = 1;
  double ibrrt_budget_s = 5;
  double ompl_budget_s = 20;
  double first_budget_s = 10;
  std::vector<double> budgets{0.01, 0.1, 1, 10};
  std::string template_file, img_dir, img_link = "img/ompl-";
  std::string benchmark_log;
  double benchmark_time_s = 1;
  int benchmark_runs = 5;
  bool resume = false;
  std::string note;  // appended to the settings paragraph (scripts/vs-ompl.sh: how shards ran)
  std::string command;
};

[[noreturn]] void usage_error(const std::string& what) {
  host::exit_usage("ibrrt-vs-ompl", what + " (see --help)");
}

constexpr const char* kUsage =
    "usage: ibrrt-vs-ompl [--scenes S1,S2,...] [--planners P1,P2,...] [--seeds N]\n"
    "         [--first-seed K] [--ompl-seed K] [--ibrrt-time-s T] [--ompl-time-s T]\n"
    "         [--first-time-s T] [--eps E1,E2,...] [--budgets T1,T2,...] [--nodes N] [--no-stop]\n"
    "         [--markdown FILE [--template FILE] [--img-dir DIR] [--img-link PREFIX]]\n"
    "         [--json FILE [--resume]] [--benchmark-log FILE [--benchmark-time-s T]\n"
    "         [--benchmark-runs N]] [--note TEXT] [--quiet]\n"
    "Runs ibrrt's planners and OMPL's on each scene (a file or builtin:NAME; SCENE@TI:TO sets its\n"
    "own budgets for ibrrt's and OMPL's optimisers) for N seeds, and writes Markdown tables and\n"
    "SVG convergence plots. Planners: ib-rrt-star b-rrt-star rrt-star birrt, ib-rrt-star-informed\n"
    "b-rrt-star-informed rrt-star-informed, ib-rrt-star-tuned rrt-star-tuned "
    "(ibrrt::tuned_params),\n"
    "ib-rrt-star-4096 rrt-star-4096 (tuned, 4,096 nodes) (ibrrt), RRTstar RRTstar-rdisc\n"
    "InformedRRTstar BITstar RRTConnect BiTRRT, RRTConnect+simplify (RRTConnect, then\n"
    "PathSimplifier::simplifyMax) APS (AnytimePathShortening over RRTConnect) (OMPL);\n"
    "default all. Optimisers run\n"
    "for their budget (ibrrt 5 s, OMPL 20 s) or until the best cost is <= (1 + smallest eps) c*\n"
    "(unless --no-stop); feasible planners (birrt, RRTConnect, BiTRRT) until their first solution\n"
    "(at most --first-time-s, 10 s). --benchmark-log writes an ompl::tools::Benchmark log (the\n"
    "format of OMPL's benchmark scripts and Planner Arena) of ibrrt's planners as OMPL planners\n"
    "next to OMPL's, on the first scene. --json writes one line per run as it finishes; with\n"
    "--resume, the runs an earlier (interrupted) invocation left in that file are reused.\n"
    "--note appends TEXT to the page's settings paragraph.\n";

SceneArg parse_scene_arg(const std::string& s) {
  SceneArg a;
  const auto at = s.rfind('@');
  a.source = s.substr(0, at);
  if (at != std::string::npos) {
    const auto parts = host::split_list(s.substr(at + 1), ':');
    if (parts.size() != 2) usage_error("scene budgets must be SCENE@TI:TO, not " + s);
    a.ibrrt_budget_s = host::parse_double("--scenes", parts[0]);
    a.ompl_budget_s = host::parse_double("--scenes", parts[1]);
  }
  return a;
}

Options parse_options(int argc, char** argv) {
  Options o;
  o.seeds = 5;
  o.eps = {0.05, 0.01, 0.001};
  o.nodes = 4'000'000;
  // The command as the page shows it: words with spaces quoted, and --note's text (which the
  // page prints in full anyway) elided.
  for (int i = 0; i < argc; ++i) {
    std::string word = argv[i];
    if (i > 0 && std::string(argv[i - 1]) == "--note") {
      word = "'...'";
    } else if (word.find_first_of(" '\"`$;&|()<>*?") != std::string::npos) {
      std::string quoted = "'";
      for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
      word = quoted + "'";
    }
    o.command += (i > 0 ? " " : "") + word;
  }
  const auto own = [&o](host::ArgWalker& w) {
    const std::string& a = w.word();
    auto next = [&w] { return w.value(); };
    if (a == "--ompl-seed") {
      o.ompl_seed = static_cast<std::uint32_t>(host::parse_int(a, next()));
    } else if (a == "--ibrrt-time-s") {
      o.ibrrt_budget_s = host::parse_double(a, next());
    } else if (a == "--ompl-time-s") {
      o.ompl_budget_s = host::parse_double(a, next());
    } else if (a == "--first-time-s") {
      o.first_budget_s = host::parse_double(a, next());
    } else if (a == "--budgets") {
      o.budgets.clear();
      for (const auto& b : host::split_list(next())) o.budgets.push_back(host::parse_double(a, b));
    } else if (a == "--benchmark-time-s") {
      o.benchmark_time_s = host::parse_double(a, next());
    } else if (a == "--benchmark-runs") {
      o.benchmark_runs = static_cast<int>(host::parse_int(a, next()));
    } else if (a == "--resume") {
      o.resume = true;
    } else {
      usage_error("unknown argument: " + a);
    }
  };
  host::read_suite_command_line(argc, argv, kUsage, o,
                                {{"--template", &o.template_file},
                                 {"--img-dir", &o.img_dir},
                                 {"--img-link", &o.img_link},
                                 {"--benchmark-log", &o.benchmark_log},
                                 {"--note", &o.note}},
                                own);
  if (o.planners.empty()) {
    for (const PlannerInfo& p : known_planners()) o.planners.push_back(p.name);
  }
  for (const auto& p : o.planners) {
    if (find_planner(p) == nullptr) usage_error("unknown planner: " + p);
  }
  if (!o.scenes_given) o.scenes = {"builtin:cluttered-a"};
  if (o.scenes.empty()) usage_error("--scenes needs at least one scene");
  for (const auto& s : o.scenes) o.scene_args.push_back(parse_scene_arg(s));
  if (o.resume && o.json.empty()) usage_error("--resume needs --json FILE");
  std::sort(o.eps.begin(), o.eps.end(), [](double x, double y) { return x > y; });
  std::sort(o.budgets.begin(), o.budgets.end());
  if (!(o.ibrrt_budget_s > 0 && o.ompl_budget_s > 0 && o.first_budget_s > 0)) {
    usage_error("budgets must be > 0");
  }
  return o;
}

std::string scene_short_name(const std::string& source) {
  std::string n = source;
  if (n.rfind("builtin:", 0) == 0) return n.substr(8);
  const auto slash = n.find_last_of('/');
  if (slash != std::string::npos) n = n.substr(slash + 1);
  const auto dot = n.rfind(".scene");
  if (dot != std::string::npos) n = n.substr(0, dot);
  return n;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string first_line_with(const std::string& text, const std::string& key) {
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) {
    if (line.rfind(key, 0) == 0) {
      const auto colon = line.find(':');
      std::string v = colon != std::string::npos ? line.substr(colon + 1) : line.substr(key.size());
      const auto b = v.find_first_not_of(" \t=\"");
      const auto e = v.find_last_not_of(" \t\"");
      return b == std::string::npos ? "" : v.substr(b, e - b + 1);
    }
  }
  return "";
}

std::string machine_markdown() {
  std::ostringstream md;
  const std::string cpuinfo = read_file("/proc/cpuinfo");
  const std::string meminfo = read_file("/proc/meminfo");
  utsname u{};
  uname(&u);
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  md << "| | |\n|---|---|\n"
     << "| date | " << date << " |\n"
     << "| CPU | " << first_line_with(cpuinfo, "model name") << ", "
     << std::thread::hardware_concurrency()
     << " logical cores visible (runs in one process are sequential) |\n"
     << "| memory | " << first_line_with(meminfo, "MemTotal") << " |\n"
     << "| OS | " << first_line_with(read_file("/etc/os-release"), "PRETTY_NAME") << ", Linux "
     << u.release << " |\n"
     << "| load average at start | " << read_file("/proc/loadavg").substr(0, 14) << " |\n"
     << "| compiler | GCC " << __VERSION__ << ", " << IBRRT_BUILD_DESCRIPTION << " |\n"
     << "| OMPL | " << IBRRT_OMPL_VERSION << " (Debian package) |\n";
  return md.str();
}

struct LoadedScene {
  host::SceneDesc desc;
  std::unique_ptr<host::HostWorld<2>> world2;
  std::unique_ptr<host::HostWorld<3>> world3;
};

bool load(const std::string& source, LoadedScene& out) {
  host::SceneLines lines;
  host::SceneError err;
  if (!host::load_scene(source, out.desc, lines, err)) {
    std::cerr << err.to_string() << "\n";
    return false;
  }
  bool ok = false;
  if (out.desc.dim == 2) {
    out.world2 = std::make_unique<host::HostWorld<2>>();
    ok = host::build_world<2>(out.desc, lines, *out.world2, err);
  } else {
    out.world3 = std::make_unique<host::HostWorld<3>>();
    ok = host::build_world<3>(out.desc, lines, *out.world3, err);
  }
  if (!ok) std::cerr << err.to_string() << "\n";
  return ok;
}

RunResult run(const PlannerInfo& p, const LoadedScene& scene, const RunSpec& spec) {
  if (scene.desc.dim == 2) {
    return run_planner<2>(p, *scene.world2, host::to_vec<2>(scene.desc.start),
                          host::to_vec<2>(scene.desc.goal), spec);
  }
  return run_planner<3>(p, *scene.world3, host::to_vec<3>(scene.desc.start),
                        host::to_vec<3>(scene.desc.goal), spec);
}

// OMPL 1.5.2's Benchmark polls each planner's progress properties from a second thread while
// the planner solves. BIT*'s "vertices" property walks its nearest-neighbour structure while
// solve() inserts into it: a data race that crashed this tool (backtrace in
// BITstar::ImplicitGraph::numVertices via RunPlanner::collectProgressProperties). So the log's
// BIT* runs without progress properties; its run properties are unaffected.
class BitStarWithoutProgress : public ::ompl::geometric::BITstar {
 public:
  explicit BitStarWithoutProgress(const ::ompl::base::SpaceInformationPtr& si)
      : ::ompl::geometric::BITstar(si) {
    plannerProgressProperties_.clear();
  }
};

template <int Dim>
bool benchmark_log(const World<Dim>& world, const host::SceneDesc& desc, const Options& o) {
  namespace ob = ::ompl::base;
  namespace og = ::ompl::geometric;
  using namespace ompl_port;
  const ob::SpaceInformationPtr si = make_space_information(world);
  og::SimpleSetup setup(si);
  const ob::ProblemDefinitionPtr pdef =
      make_problem<Dim>(si, host::to_vec<Dim>(desc.start), host::to_vec<Dim>(desc.goal));
  ob::ScopedState<> start(si);
  si->copyState(start.get(), pdef->getStartState(0));
  setup.setStartState(start);
  setup.setGoal(pdef->getGoal());
  setup.setOptimizationObjective(pdef->getOptimizationObjective());
  ::ompl::tools::Benchmark b(setup, "ibrrt-vs-ompl on " + desc.name);
  b.addPlanner(std::make_shared<IbRrtStarPlanner>(si));
  b.addPlanner(std::make_shared<BRrtStarPlanner>(si));
  b.addPlanner(std::make_shared<RrtStarPlanner>(si));
  b.addPlanner(std::make_shared<BiRrtPlanner>(si));
  b.addPlanner(std::make_shared<og::RRTstar>(si));
  b.addPlanner(std::make_shared<og::InformedRRTstar>(si));
  b.addPlanner(std::make_shared<BitStarWithoutProgress>(si));
  b.addPlanner(std::make_shared<og::RRTConnect>(si));
  ::ompl::tools::Benchmark::Request request(o.benchmark_time_s, 4096.0,
                                            static_cast<unsigned>(o.benchmark_runs));
  request.displayProgress = false;
  b.benchmark(request);
  return b.saveResultsToFile(o.benchmark_log.c_str());
}

// What makes two runs the same run: scene, planner, seed and everything the run was given.
std::string run_key(const std::string& source, const std::string& planner, const RunSpec& spec) {
  std::ostringstream k;
  k.precision(17);
  k << source << "|" << planner << "|" << spec.seed << "|" << spec.budget_s << "|" << spec.max_nodes
    << "|" << spec.stop_cost;
  for (double t : spec.targets) k << "|" << t;
  return k.str();
}

// One run as one line of JSON. The --json file is written a line per run as runs finish, so
// an interrupted invocation keeps what it did, and --resume reuses it.
std::string run_json_line(const SceneRuns& s, const std::string& key, const RunResult& r) {
  host::Json j;
  j["key"] = key;
  j["scene"] = s.name;
  j["planner"] = r.planner;
  j["seed"] = static_cast<std::uint64_t>(r.seed);
  j["status"] = r.status;
  j["elapsed_s"] = r.elapsed_s;
  j["cpu_s"] = r.cpu_s;
  j["first_time_s"] = r.first_time_s;
  j["first_cost"] = r.first_cost;
  j["final_cost"] = r.final_cost;
  j["optimum"] = s.optimum;
  j["path_ok"] = r.path_ok;
  j["reach_time_s"] = r.reach_time_s;
  j["iterations"] = static_cast<std::int64_t>(r.iterations);
  j["vertices"] = static_cast<std::int64_t>(r.vertices);
  j["worst_iteration_s"] = r.worst_iteration_s;
  j["allocations"] = static_cast<std::uint64_t>(r.allocations);
  j["bytes_per_vertex"] = r.bytes_per_vertex;
  host::Json& trace = j["trace"] = host::Json::array();
  for (const CostEvent& e : r.trace) trace.push_back({e.t, e.cost});
  return host::json_line(j);
}

bool parse_run_line(const std::string& line, std::string& key, RunResult& r) {
  host::Json v;
  std::string err;
  if (!host::parse_json(line, v, err) || !v.is_object()) return false;
  auto number = [&v](const char* name, double fallback) {
    return host::json_number(v, name, fallback);
  };
  key = host::json_string(v, "key");
  r.planner = host::json_string(v, "planner");
  r.status = host::json_string(v, "status");
  r.seed = static_cast<std::uint64_t>(number("seed", 0));
  r.elapsed_s = number("elapsed_s", 0);
  r.cpu_s = number("cpu_s", 0);
  r.first_time_s = number("first_time_s", -1);
  r.first_cost = number("first_cost", -1);
  r.final_cost = number("final_cost", -1);
  r.path_ok = v.contains("path_ok") && v["path_ok"].is_boolean() && v["path_ok"].get<bool>();
  if (v.contains("reach_time_s") && v["reach_time_s"].is_array()) {
    for (const host::Json& t : v["reach_time_s"])
      r.reach_time_s.push_back(t.is_number() ? t.get<double>() : -1);
  }
  r.iterations = static_cast<std::int64_t>(number("iterations", 0));
  r.vertices = static_cast<std::int64_t>(number("vertices", 0));
  r.worst_iteration_s = number("worst_iteration_s", 0);
  r.allocations = static_cast<std::uint64_t>(number("allocations", 0));
  r.bytes_per_vertex = number("bytes_per_vertex", 0);
  if (v.contains("trace") && v["trace"].is_array()) {
    for (const host::Json& e : v["trace"]) {
      if (e.is_array() && e.size() == 2 && e[0].is_number() && e[1].is_number())
        r.trace.push_back({e[0].get<double>(), e[1].get<double>()});
    }
  }
  return !key.empty();
}

std::string printf_percent(double share) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f %%", 100 * share);
  return buf;
}

std::string replace_all(std::string s, const std::string& key, const std::string& value) {
  for (auto p = s.find(key); p != std::string::npos; p = s.find(key, p + value.size())) {
    s.replace(p, key.size(), value);
  }
  return s;
}

int main_impl(int argc, char** argv) {
  Options o;
  try {
    o = parse_options(argc, argv);
  } catch (const host::UsageError& e) {
    usage_error(e.what());
  }
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_ERROR);
  ::ompl::RNG::setSeed(o.ompl_seed);
  const std::string machine = machine_markdown();

  std::vector<LoadedScene> loaded(o.scene_args.size());
  std::vector<SceneRuns> results;
  for (std::size_t s = 0; s < o.scene_args.size(); ++s) {
    if (!load(o.scene_args[s].source, loaded[s])) return 2;
    SceneRuns r;
    r.source = o.scene_args[s].source;
    r.name = scene_short_name(r.source);
    r.dim = loaded[s].desc.dim;
    r.obstacles = static_cast<int>(loaded[s].desc.obstacles.size());
    r.optimum = loaded[s].desc.optimum;
    r.ibrrt_budget_s =
        o.scene_args[s].ibrrt_budget_s > 0 ? o.scene_args[s].ibrrt_budget_s : o.ibrrt_budget_s;
    r.ompl_budget_s =
        o.scene_args[s].ompl_budget_s > 0 ? o.scene_args[s].ompl_budget_s : o.ompl_budget_s;
    r.first_budget_s = o.first_budget_s;
    for (const auto& p : o.planners) r.planners.push_back(find_planner(p));
    r.runs.resize(r.planners.size());
    results.push_back(std::move(r));
  }

  std::map<std::string, RunResult> earlier;
  if (o.resume) {
    std::ifstream in(o.json);
    std::string line;
    while (std::getline(in, line)) {
      std::string key;
      RunResult r;
      if (parse_run_line(line, key, r)) earlier[key] = std::move(r);
    }
  }
  std::ofstream json_out;
  if (!o.json.empty()) {
    json_out.open(o.json, std::ios::trunc);
    if (!json_out) usage_error("cannot write " + o.json);
  }
  int reused = 0;
  int total_runs = 0;

  const auto start = std::chrono::steady_clock::now();
  for (std::size_t s = 0; s < results.size(); ++s) {
    SceneRuns& scene = results[s];
    for (int k = 0; k < o.seeds; ++k) {
      for (std::size_t i = 0; i < scene.planners.size(); ++i) {
        const PlannerInfo& p = *scene.planners[i];
        RunSpec spec;
        spec.seed = o.first_seed + static_cast<std::uint64_t>(k);
        spec.max_nodes = o.nodes;
        spec.budget_s = p.first_solution ? scene.first_budget_s
                                         : (p.library ? scene.ibrrt_budget_s : scene.ompl_budget_s);
        if (scene.optimum > 0) {
          for (double e : o.eps) spec.targets.push_back((1 + e) * scene.optimum);
          if (o.stop_at_target && !o.eps.empty()) spec.stop_cost = spec.targets.back();
        }
        const std::string key = run_key(scene.source, p.name, spec);
        ++total_runs;
        RunResult r;
        const auto it = earlier.find(key);
        if (it != earlier.end()) {
          r = it->second;
          ++reused;
        } else {
          r = run(p, loaded[s], spec);
        }
        if (json_out) json_out << run_json_line(scene, key, r) << std::endl;
        if (!o.quiet) {
          const double elapsed =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          std::fprintf(
              stderr, "[%6.0f s] %s %s seed %d: %s, first %s, cost %.4f, %lld it, cpu %.0f%%\n",
              elapsed, scene.name.c_str(), p.name, k + static_cast<int>(o.first_seed),
              r.status.c_str(), format_seconds(r.first_time_s).c_str(),
              scene.optimum > 0 && r.final_cost > 0 ? r.final_cost / scene.optimum : r.final_cost,
              static_cast<long long>(r.iterations),
              r.elapsed_s > 0 ? 100 * r.cpu_s / r.elapsed_s : 0.0);
        }
        scene.runs[i].push_back(std::move(r));
      }
    }
  }

  ReportOptions ro;
  ro.eps = o.eps;
  ro.budgets = o.budgets;
  ro.seeds = o.seeds;
  ro.stop_at_target = o.stop_at_target;
  ro.img_link = o.img_link;
  std::string scenes_md;
  for (const SceneRuns& s : results) {
    scenes_md += scene_markdown(s, ro);
    if (!o.img_dir.empty()) {
      const std::string file = o.img_dir + "/ompl-" + s.name + ".svg";
      std::ofstream(file) << convergence_svg(s, ro);
    }
  }
  const std::string summary = summary_markdown(results, ro);
  std::cout << summary << "\n";

  if (!o.markdown.empty()) {
    std::string doc = o.template_file.empty()
                          ? std::string("# ibrrt and OMPL\n\n@MACHINE@\n\n@SUMMARY@\n\n@SCENES@\n")
                          : read_file(o.template_file);
    std::ostringstream settings;
    settings << o.seeds << " seeds (ibrrt " << o.first_seed << ".."
             << o.first_seed + static_cast<std::uint64_t>(o.seeds) - 1
             << "; OMPL's RNG seeded once with " << o.ompl_seed << "), ibrrt node budget "
             << o.nodes << ", targets";
    for (double e : o.eps) settings << " " << (1 + e) << " c*";
    const double total =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double cpu = 0, wall = 0;
    for (const SceneRuns& sr : results) {
      for (const auto& runs : sr.runs) {
        for (const RunResult& r : runs) {
          cpu += r.cpu_s;
          wall += r.elapsed_s;
        }
      }
    }
    settings << "; " << format_seconds(total)
             << (reused > 0 ? " wall-clock in this invocation" : " wall-clock in all")
             << "; while planning, the runs got " << printf_percent(wall > 0 ? cpu / wall : 0)
             << " of a core on average "
             << "(thread CPU time / wall-clock time)";
    if (reused > 0) {
      settings << "; " << reused << " of " << total_runs
               << " runs were read back from the --json file (--resume), so they ran in "
                  "earlier invocations";
    }
    if (!o.note.empty()) settings << ". " << o.note;
    doc = replace_all(doc, "@MACHINE@", machine);
    doc = replace_all(doc, "@COMMAND@", o.command);
    doc = replace_all(doc, "@SETTINGS@", settings.str());
    doc = replace_all(doc, "@SUMMARY@", summary);
    doc = replace_all(doc, "@SCENES@", scenes_md);
    std::ofstream(o.markdown) << doc;
  }

  if (!o.benchmark_log.empty()) {
    const LoadedScene& s = loaded.front();
    const bool ok = s.desc.dim == 2 ? benchmark_log<2>(*s.world2, s.desc, o)
                                    : benchmark_log<3>(*s.world3, s.desc, o);
    if (!ok) {
      std::cerr << "ibrrt-vs-ompl: cannot write " << o.benchmark_log << "\n";
      return 2;
    }
  }
  return 0;
}

}  // namespace
}  // namespace ibrrt::vs_ompl

int main(int argc, char** argv) { return ibrrt::vs_ompl::main_impl(argc, argv); }
