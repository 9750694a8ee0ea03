// ibrrt host port — `ibrrt bench`: planners x scenes x seeds, the Table 1 statistics.
//
// Every run records, as it happens, the iteration and time of the first solution and of the
// first cost <= (1 + eps) c* for each requested eps, and (with --rate-at N) the iteration rate
// over a window starting when the trees hold N nodes. Times come from the steady clock, read only
// when an event happens and every 256 iterations for the time limit, so timing costs nothing
// measurable. Runs are independent and may run in parallel (--jobs); the World is shared
// read-only.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "ibrrt/ibrrt.hpp"
#include "json.hpp"
#include "world_builder.hpp"

namespace ibrrt::host {
namespace {

using Clock = std::chrono::steady_clock;

struct BenchOptions {
  std::vector<std::string> scenes{"builtin:cluttered-a"};
  std::vector<std::string> planners{"rrt-star", "b-rrt-star", "ib-rrt-star"};
  int seeds = 50;
  std::uint64_t first_seed = 1;
  std::int32_t nodes = 1'000'000;
  std::int64_t iterations = 0;  // 0: no iteration cap (the node budget and time stop runs)
  double time_s = 60;
  std::vector<double> eps{0.01};
  double optimum = -1;  // -1: from the scene's "# optimum" line
  bool stop_at_target = true;
  std::int32_t rate_at = 0;
  std::int64_t rate_window = 20000;
  int jobs = 1;
  std::string csv, json, markdown;
  bool progress = true;
  Params params{};
};

struct RunRecord {
  std::string scene, planner;
  std::uint64_t seed = 0;
  std::string status;
  std::int64_t iterations = 0;
  std::int32_t nodes = 0;
  double elapsed_s = 0;
  std::int64_t first_iteration = -1;
  double first_time_s = -1, first_cost = -1;
  std::vector<std::int64_t> reach_iteration;  // per eps, -1 if not reached
  std::vector<double> reach_time_s;
  std::vector<std::int32_t> reach_nodes;
  double final_cost = -1;
  double optimum = -1;
  std::size_t storage_bytes = 0;
  double bytes_per_node = 0;
  double rate_ips = -1;  // iterations per second over the window at rate_at nodes
};

[[noreturn]] void usage_error(const std::string& what) {
  std::cerr << "ibrrt: " << what << "\n";
  std::exit(2);
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

double parse_double(const std::string& flag, const std::string& v) {
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(d)) usage_error(flag + ": not a number: " + v);
  return d;
}

std::int64_t parse_int(const std::string& flag, const std::string& v) {
  char* end = nullptr;
  const long long i = std::strtoll(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0') usage_error(flag + ": not an integer: " + v);
  return i;
}

constexpr const char* kUsage =
    "usage: ibrrt bench [--scenes S1,S2] [--planners P1,P2] [--seeds N] [--first-seed K]\n"
    "                   [--nodes N] [--iterations N] [--time-s T] [--eps E1,E2] [--optimum C]\n"
    "                   [--no-stop] [--rate-at NODES] [--rate-window ITER] [--jobs N]\n"
    "                   [--csv FILE] [--json FILE] [--markdown FILE] [--quiet]\n"
    "Runs every planner on every scene for N seeds (default 50) and prints a Markdown table like\n"
    "the paper's Table 1: iterations and time to the first solution and to cost <= (1+eps) c*\n"
    "(c* from --optimum or the scene's '# optimum' line), the cost reached, and Fail (runs that\n"
    "did not reach it within the node budget / time limit). A run stops when it reaches the\n"
    "largest target (unless --no-stop), at the node budget (--nodes, default 1000000), the\n"
    "iteration cap, or the time limit (--time-s, default 60).\n";

BenchOptions parse_options(int argc, char** argv) {
  BenchOptions o;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) usage_error(a + ": missing value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      std::exit(0);
    } else if (a == "--scenes") {
      o.scenes = split(next());
    } else if (a == "--planners") {
      o.planners = split(next());
    } else if (a == "--seeds") {
      o.seeds = static_cast<int>(parse_int(a, next()));
    } else if (a == "--first-seed") {
      o.first_seed = static_cast<std::uint64_t>(parse_int(a, next()));
    } else if (a == "--nodes") {
      o.nodes = static_cast<std::int32_t>(parse_int(a, next()));
    } else if (a == "--iterations") {
      o.iterations = parse_int(a, next());
    } else if (a == "--time-s") {
      o.time_s = parse_double(a, next());
    } else if (a == "--eps") {
      o.eps.clear();
      for (const auto& e : split(next())) o.eps.push_back(parse_double(a, e));
    } else if (a == "--optimum") {
      o.optimum = parse_double(a, next());
    } else if (a == "--no-stop") {
      o.stop_at_target = false;
    } else if (a == "--rate-at") {
      o.rate_at = static_cast<std::int32_t>(parse_int(a, next()));
    } else if (a == "--rate-window") {
      o.rate_window = parse_int(a, next());
    } else if (a == "--jobs") {
      o.jobs = static_cast<int>(parse_int(a, next()));
    } else if (a == "--csv") {
      o.csv = next();
    } else if (a == "--json") {
      o.json = next();
    } else if (a == "--markdown") {
      o.markdown = next();
    } else if (a == "--quiet") {
      o.progress = false;
    } else {
      usage_error("bench: unknown argument: " + a);
    }
  }
  if (o.seeds < 1) usage_error("--seeds must be >= 1");
  if (o.jobs < 1) usage_error("--jobs must be >= 1");
  if (o.eps.empty()) usage_error("--eps needs at least one value");
  for (double e : o.eps) {
    if (!(e >= 0)) usage_error("--eps values must be >= 0");
  }
  if (!(o.time_s > 0)) usage_error("--time-s must be > 0");
  for (const auto& p : o.planners) {
    if (p != "rrt-star" && p != "b-rrt-star" && p != "ib-rrt-star") {
      usage_error("unknown planner: " + p);
    }
  }
  o.params.max_nodes = o.nodes;
  if (validate(o.params) != Status::ok) usage_error("--nodes out of range");
  return o;
}

template <template <int> class P, int Dim>
RunRecord run_one(const BenchOptions& o, const SceneDesc& scene, const World<Dim>& world,
                  std::uint64_t seed, double optimum) {
  RunRecord r;
  r.scene = scene.name;
  r.planner = P<Dim>::kName;
  r.seed = seed;
  r.optimum = optimum;
  r.reach_iteration.assign(o.eps.size(), -1);
  r.reach_time_s.assign(o.eps.size(), -1);
  r.reach_nodes.assign(o.eps.size(), -1);
  Params params = o.params;
  params.seed = seed;
  AlignedBuffer storage(P<Dim>::bytes_required(params));
  r.storage_bytes = storage.size();
  r.bytes_per_node = double(storage.size()) / params.max_nodes;
  P<Dim> planner;
  const Status init = planner.init(params, world, to_vec<Dim>(scene.start), to_vec<Dim>(scene.goal),
                                   storage.data(), storage.size());
  if (init != Status::ok) {
    r.status = to_string(init);
    return r;
  }
  std::vector<double> targets;
  for (double e : o.eps) targets.push_back(optimum > 0 ? (1 + e) * optimum : -std::numeric_limits<double>::infinity());
  const double last_target = *std::min_element(targets.begin(), targets.end());
  const auto t0 = Clock::now();
  auto seconds = [&t0] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  Clock::time_point rate_start{};
  std::int64_t rate_start_iteration = -1;
  Status s = Status::ok;
  for (;;) {
    if (o.iterations > 0 && planner.iterations() >= o.iterations) break;
    if ((planner.iterations() & 255) == 0 && seconds() > o.time_s) break;
    s = planner.step();
    if (s != Status::ok) break;
    if (o.rate_at > 0) {
      if (rate_start_iteration < 0 && planner.node_count() >= o.rate_at) {
        rate_start = Clock::now();
        rate_start_iteration = planner.iterations();
      } else if (rate_start_iteration >= 0 && r.rate_ips < 0 &&
                 planner.iterations() - rate_start_iteration >= o.rate_window) {
        const double dt = std::chrono::duration<double>(Clock::now() - rate_start).count();
        r.rate_ips = double(planner.iterations() - rate_start_iteration) / dt;
      }
    }
    if (!planner.has_solution()) continue;
    const double cost = double(planner.best_cost());
    if (r.first_iteration < 0) {
      r.first_iteration = planner.iterations();
      r.first_time_s = seconds();
      r.first_cost = cost;
    }
    bool all = true;
    for (std::size_t k = 0; k < targets.size(); ++k) {
      if (r.reach_iteration[k] < 0 && cost <= targets[k]) {
        r.reach_iteration[k] = planner.iterations();
        r.reach_time_s[k] = seconds();
        r.reach_nodes[k] = planner.node_count();
      }
      all = all && r.reach_iteration[k] >= 0;
    }
    if (o.stop_at_target && all && cost <= last_target && (o.rate_at == 0 || r.rate_ips >= 0)) {
      break;
    }
  }
  r.elapsed_s = seconds();
  r.iterations = planner.iterations();
  r.nodes = planner.node_count();
  r.final_cost = planner.has_solution() ? double(planner.best_cost()) : -1;
  r.status = s == Status::node_budget_reached ? "node_budget_reached"
             : planner.has_solution()        ? "solved"
                                             : "no_solution_yet";
  return r;
}

template <int Dim>
RunRecord dispatch(const BenchOptions& o, const std::string& planner, const SceneDesc& scene,
                   const World<Dim>& world, std::uint64_t seed, double optimum) {
  if (planner == "rrt-star") return run_one<RrtStar, Dim>(o, scene, world, seed, optimum);
  if (planner == "b-rrt-star") return run_one<BRrtStar, Dim>(o, scene, world, seed, optimum);
  return run_one<IbRrtStar, Dim>(o, scene, world, seed, optimum);
}

struct LoadedScene {
  SceneDesc desc;
  std::unique_ptr<HostWorld<2>> w2;
  std::unique_ptr<HostWorld<3>> w3;
  double optimum = -1;
};

double median(std::vector<double> v) {
  if (v.empty()) return -1;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string fmt(double v, int digits = 3) {
  if (v < 0) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string fmt_int(double v) {
  if (v < 0) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f", v);
  return buf;
}

std::string markdown_table(const BenchOptions& o, const std::vector<RunRecord>& runs) {
  std::ostringstream md;
  for (std::size_t k = 0; k < o.eps.size(); ++k) {
    md << "\nTarget: cost <= (1 + " << o.eps[k] << ") c*. Node budget " << o.nodes
       << ", time limit " << o.time_s << " s per run.\n\n";
    md << "| Scene | Planner | runs | i_first (med) | t_first s (med) | i_min | i_max | i_avg | "
          "i_med | t_min s | t_max s | t_avg s | t_med s | C | c* | Fail | it/s |\n";
    md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& scene : o.scenes) {
      for (const auto& planner : o.planners) {
        std::vector<double> fi, ft, ri, rt, cost, ips;
        int n = 0, fail = 0;
        double opt = -1;
        for (const auto& r : runs) {
          if (r.planner != planner || (r.scene != scene)) continue;
          ++n;
          opt = r.optimum;
          if (r.first_iteration >= 0) {
            fi.push_back(double(r.first_iteration));
            ft.push_back(r.first_time_s);
          }
          if (r.reach_iteration[k] >= 0) {
            ri.push_back(double(r.reach_iteration[k]));
            rt.push_back(r.reach_time_s[k]);
          } else {
            ++fail;
          }
          if (r.final_cost > 0) cost.push_back(r.final_cost);
          if (r.elapsed_s > 0) ips.push_back(double(r.iterations) / r.elapsed_s);
        }
        if (n == 0) continue;
        auto mn = [](const std::vector<double>& v) {
          return v.empty() ? -1 : *std::min_element(v.begin(), v.end());
        };
        auto mx = [](const std::vector<double>& v) {
          return v.empty() ? -1 : *std::max_element(v.begin(), v.end());
        };
        auto avg = [](const std::vector<double>& v) {
          if (v.empty()) return -1.0;
          double s = 0;
          for (double x : v) s += x;
          return s / double(v.size());
        };
        md << "| " << scene << " | " << planner << " | " << n << " | " << fmt_int(median(fi))
           << " | " << fmt(median(ft)) << " | " << fmt_int(mn(ri)) << " | " << fmt_int(mx(ri))
           << " | " << fmt_int(avg(ri)) << " | " << fmt_int(median(ri)) << " | " << fmt(mn(rt))
           << " | " << fmt(mx(rt)) << " | " << fmt(avg(rt)) << " | " << fmt(median(rt)) << " | "
           << fmt(median(cost), 2) << " | " << fmt(opt, 4) << " | " << fail << " | "
           << fmt_int(median(ips)) << " |\n";
      }
    }
  }
  return md.str();
}

void write_csv(const std::string& path, const BenchOptions& o, const std::vector<RunRecord>& runs) {
  std::ofstream f(path);
  if (!f) usage_error("cannot write " + path);
  f << "scene,planner,seed,status,iterations,nodes,elapsed_s,first_iteration,first_time_s,"
       "first_cost,final_cost,optimum,storage_bytes,bytes_per_node,rate_ips";
  for (double e : o.eps) {
    f << ",reach_iteration_" << e << ",reach_time_s_" << e << ",reach_nodes_" << e;
  }
  f << "\n";
  for (const auto& r : runs) {
    f << r.scene << "," << r.planner << "," << r.seed << "," << r.status << "," << r.iterations
      << "," << r.nodes << "," << r.elapsed_s << "," << r.first_iteration << "," << r.first_time_s
      << "," << r.first_cost << "," << r.final_cost << "," << r.optimum << "," << r.storage_bytes
      << "," << r.bytes_per_node << "," << r.rate_ips;
    for (std::size_t k = 0; k < o.eps.size(); ++k) {
      f << "," << r.reach_iteration[k] << "," << r.reach_time_s[k] << "," << r.reach_nodes[k];
    }
    f << "\n";
  }
}

void write_json(const std::string& path, const BenchOptions& o, const std::vector<RunRecord>& runs) {
  JsonWriter w;
  w.begin_object().key("eps").begin_array();
  for (double e : o.eps) w.value(e);
  w.end_array().key("nodes").value(std::int64_t(o.nodes)).key("time_s").value(o.time_s);
  w.key("runs").begin_array();
  for (const auto& r : runs) {
    w.begin_object();
    w.key("scene").value(r.scene).key("planner").value(r.planner);
    w.key("seed").value(std::uint64_t(r.seed)).key("status").value(r.status);
    w.key("iterations").value(r.iterations).key("nodes").value(std::int64_t(r.nodes));
    w.key("elapsed_s").value(r.elapsed_s).key("first_iteration").value(r.first_iteration);
    w.key("first_time_s").value(r.first_time_s).key("first_cost").value(r.first_cost);
    w.key("final_cost").value(r.final_cost).key("optimum").value(r.optimum);
    w.key("storage_bytes").value(std::uint64_t(r.storage_bytes));
    w.key("bytes_per_node").value(r.bytes_per_node).key("rate_ips").value(r.rate_ips);
    w.key("reach_iteration").begin_array();
    for (auto v : r.reach_iteration) w.value(v);
    w.end_array().key("reach_time_s").begin_array();
    for (auto v : r.reach_time_s) w.value(v);
    w.end_array().key("reach_nodes").begin_array();
    for (auto v : r.reach_nodes) w.value(std::int64_t(v));
    w.end_array().end_object();
  }
  w.end_array().end_object();
  std::ofstream f(path);
  if (!f) usage_error("cannot write " + path);
  f << w.str() << "\n";
}

}  // namespace

int cmd_bench(int argc, char** argv) {
  const BenchOptions o = parse_options(argc, argv);
  std::vector<LoadedScene> scenes(o.scenes.size());
  for (std::size_t i = 0; i < o.scenes.size(); ++i) {
    SceneLines lines;
    SceneError err;
    LoadedScene& s = scenes[i];
    if (!load_scene(o.scenes[i], s.desc, lines, err)) {
      std::cerr << err.to_string() << "\n";
      return 2;
    }
    s.desc.name = o.scenes[i];
    bool ok = false;
    if (s.desc.dim == 2) {
      s.w2 = std::make_unique<HostWorld<2>>();
      ok = build_world<2>(s.desc, lines, *s.w2, err);
    } else {
      s.w3 = std::make_unique<HostWorld<3>>();
      ok = build_world<3>(s.desc, lines, *s.w3, err);
    }
    if (!ok) {
      std::cerr << err.to_string() << "\n";
      return 2;
    }
    s.optimum = o.optimum > 0 ? o.optimum : s.desc.optimum;
    if (s.optimum <= 0) {
      std::cerr << "ibrrt: " << o.scenes[i]
                << ": no optimum known (give --optimum or a '# optimum' line)\n";
      return 2;
    }
  }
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
  const auto t0 = Clock::now();
  auto worker = [&] {
    for (std::size_t j; (j = next.fetch_add(1)) < jobs.size();) {
      const Job& job = jobs[j];
      const LoadedScene& s = scenes[job.scene];
      runs[j] = s.desc.dim == 2 ? dispatch<2>(o, job.planner, s.desc, *s.w2, job.seed, s.optimum)
                                : dispatch<3>(o, job.planner, s.desc, *s.w3, job.seed, s.optimum);
      const std::size_t d = done.fetch_add(1) + 1;
      if (o.progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        const double el = std::chrono::duration<double>(Clock::now() - t0).count();
        const int width = 30;
        const int filled = int(double(width) * double(d) / double(jobs.size()));
        std::fprintf(stderr, "\r[%s%s] %zu/%zu runs, %.0f s", std::string(size_t(filled), '#').c_str(),
                     std::string(size_t(width - filled), '.').c_str(), d, jobs.size(), el);
        if (d == jobs.size()) std::fprintf(stderr, "\n");
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < o.jobs; ++t) threads.emplace_back(worker);
  for (auto& t : threads) t.join();

  const std::string md = markdown_table(o, runs);
  std::cout << md;
  if (!o.markdown.empty()) {
    std::ofstream f(o.markdown);
    if (!f) usage_error("cannot write " + o.markdown);
    f << md;
  }
  if (!o.csv.empty()) write_csv(o.csv, o, runs);
  if (!o.json.empty()) write_json(o.json, o, runs);
  return 0;
}

}  // namespace ibrrt::host
