// ibrrt host port — statistics over bench runs and the reports (Markdown, CSV, JSON).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

#include "report/bench.hpp"
#include "report/json.hpp"
#include "report/plot_svg.hpp"

namespace ibrrt::host {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double mean(const std::vector<double>& v) {
  if (v.empty()) return kNaN;
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}
double min_of(const std::vector<double>& v) {
  return v.empty() ? kNaN : *std::min_element(v.begin(), v.end());
}
double max_of(const std::vector<double>& v) {
  return v.empty() ? kNaN : *std::max_element(v.begin(), v.end());
}

std::string fmt(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}
std::string fmt_int(double v) { return fmt(v, 0); }
// Three significant digits, for quantities spanning orders of magnitude.
std::string fmt_sig(double v) {
  if (!std::isfinite(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}
std::string fmt_bytes(double v) {
  if (!std::isfinite(v)) return "–";
  char buf[64];
  if (v >= 1e6) {
    std::snprintf(buf, sizeof buf, "%.1f MB", v / 1e6);
  } else if (v >= 1e3) {
    std::snprintf(buf, sizeof buf, "%.0f kB", v / 1e3);
  } else {
    std::snprintf(buf, sizeof buf, "%.0f B", v);
  }
  return buf;
}

std::string eps_label(double e) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", e);
  return buf;
}

bool has_runs(const std::vector<RunRecord>& runs, const std::string& scene,
              const std::string& planner) {
  for (const auto& r : runs) {
    if (r.scene == scene && r.planner == planner) return true;
  }
  return false;
}

std::string limits_line(const BenchReportOptions& o) {
  std::ostringstream s;
  if (o.nodes_3d > 0 && o.nodes_3d != o.nodes) {
    s << "Node cap " << o.nodes << " in 2D and " << o.nodes_3d << " in 3D (both trees)";
  } else {
    s << "Node cap " << o.nodes << " (both trees)";
  }
  if (o.iterations > 0) s << ", iteration cap " << o.iterations;
  if (o.time_s > 0) s << ", time limit " << o.time_s << " s";
  s << " per run; "
    << (o.stop_at_target ? "a run stops at its target" : "runs do not stop at the target") << ".";
  return s.str();
}

}  // namespace

BenchSummary::BenchSummary()
    : i_min(kNaN),
      i_max(kNaN),
      i_avg(kNaN),
      i_med(kNaN),
      t_min(kNaN),
      t_max(kNaN),
      t_avg(kNaN),
      t_med(kNaN),
      cost_avg(kNaN),
      memory_med(kNaN),
      rate_med(kNaN),
      first_i_med(kNaN),
      first_t_med(kNaN),
      first_cost_med(kNaN),
      first_memory_med(kNaN),
      final_cost_med(kNaN),
      iterations_per_s_med(kNaN) {}

BenchSummary summarize(const std::vector<RunRecord>& runs, const std::string& scene,
                       const std::string& planner, std::size_t eps_index) {
  BenchSummary s;
  s.scene = scene;
  s.planner = planner;
  std::vector<double> ri, rt, rc, rm, rr, fi, ft, fc, fm, fin, ips;
  for (const auto& r : runs) {
    if (r.scene != scene || r.planner != planner) continue;
    ++s.runs;
    s.optimum = r.optimum;
    if (r.elapsed_s > 0) ips.push_back(static_cast<double>(r.iterations) / r.elapsed_s);
    if (r.first_iteration >= 0) {
      ++s.solved;
      fi.push_back(static_cast<double>(r.first_iteration));
      ft.push_back(r.first_time_s);
      fc.push_back(r.first_cost);
      fm.push_back(static_cast<double>(r.first_nodes));
    }
    if (r.final_cost > 0) fin.push_back(r.final_cost);
    const TargetHit* h = eps_index < r.targets.size() ? &r.targets[eps_index] : nullptr;
    if (h == nullptr || h->iteration < 0) {
      ++s.fail;
      continue;
    }
    ri.push_back(static_cast<double>(h->iteration));
    rt.push_back(h->time_s);
    rc.push_back(h->cost);
    rm.push_back(static_cast<double>(h->memory_bytes));
    if (h->rate >= 0) rr.push_back(h->rate);
  }
  s.i_min = min_of(ri);
  s.i_max = max_of(ri);
  s.i_avg = mean(ri);
  s.i_med = quantile(ri, 0.5);
  s.t_min = min_of(rt);
  s.t_max = max_of(rt);
  s.t_avg = mean(rt);
  s.t_med = quantile(rt, 0.5);
  s.cost_avg = mean(rc);
  s.memory_med = quantile(rm, 0.5);
  s.rate_med = quantile(rr, 0.5);
  s.first_i_med = quantile(fi, 0.5);
  s.first_t_med = quantile(ft, 0.5);
  s.first_cost_med = quantile(fc, 0.5);
  s.first_memory_med = quantile(fm, 0.5);
  s.final_cost_med = quantile(fin, 0.5);
  s.iterations_per_s_med = quantile(ips, 0.5);
  return s;
}

TimeRatio time_ratio(const std::vector<RunRecord>& runs, const std::string& scene,
                     const std::string& num, const std::string& den) {
  // iteration -> (sum of times, count) per planner; only iterations every run reached count.
  std::map<std::int64_t, double> sum[2];
  std::map<std::int64_t, int> count[2];
  int n_runs[2] = {0, 0};
  for (const auto& r : runs) {
    if (r.scene != scene) continue;
    const int k = r.planner == num ? 0 : r.planner == den ? 1 : -1;
    if (k < 0) continue;
    ++n_runs[k];
    for (const auto& p : r.trace) {
      sum[k][p.iteration] += p.time_s;
      ++count[k][p.iteration];
    }
  }
  TimeRatio out;
  if (n_runs[0] == 0 || n_runs[1] == 0) return out;
  for (const auto& [it, s0] : sum[0]) {
    if (count[0][it] != n_runs[0]) continue;
    const auto f = sum[1].find(it);
    if (f == sum[1].end() || count[1][it] != n_runs[1]) continue;
    const double a = s0 / n_runs[0], b = f->second / n_runs[1];
    if (!(b > 0) || !(a > 0)) continue;
    out.iteration.push_back(static_cast<double>(it));
    out.ratio.push_back(a / b);
  }
  return out;
}

std::string bench_markdown(const BenchReportOptions& o, const std::vector<RunRecord>& runs) {
  std::ostringstream md;
  std::vector<std::string> optimal;
  for (const auto& p : o.planners) {
    if (bench_planner_optimal(p)) optimal.push_back(p);
  }
  for (std::size_t k = 0; k < o.eps.size(); ++k) {
    md << "\n#### Table 1: iterations i and time t (s) to cost <= (1 + " << eps_label(o.eps[k])
       << ") c*\n\n"
       << limits_line(o) << " Over the runs that reached the target; C is their mean cost "
       << "at that moment; Fail counts the runs that did not reach it.\n\n";
    md << "| Scene | Planner | c* | runs | i_min | i_max | i_avg | t_min | t_max | t_avg | C | "
          "Fail |\n";
    md << "|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";
    for (const auto& scene : o.scenes) {
      for (const auto& p : optimal) {
        if (!has_runs(runs, scene, p)) continue;
        const BenchSummary s = summarize(runs, scene, p, k);
        md << "| " << scene_slug(scene) << " | " << p << " | " << fmt(s.optimum, 2) << " | "
           << s.runs << " | " << fmt_int(s.i_min) << " | " << fmt_int(s.i_max) << " | "
           << fmt_int(s.i_avg) << " | " << fmt(s.t_min, 2) << " | " << fmt(s.t_max, 2) << " | "
           << fmt(s.t_avg, 2) << " | " << fmt(s.cost_avg, 2) << " | " << s.fail << " |\n";
      }
    }
  }
  for (std::size_t k = 0; k < o.eps.size(); ++k) {
    md << "\n#### Figure 9: first solution and cost <= (1 + " << eps_label(o.eps[k])
       << ") c* (medians over seeds)\n\n"
       << "i_init, t_init, C_init: the first solution (median over the runs that found one); i*, "
          "t*: the target (median over the runs that reached it); memory: bytes_required for the "
          "nodes held at the target; rate: (C_init - C*) / (t* - t_init) in cost units per "
          "second. BiRRT (not optimal) runs to its first solution only.\n\n";
    md << "| Scene | Planner | runs | solved | i_init | t_init | C_init | nodes_init | i* | t* | "
          "memory at i* | rate | Fail |\n";
    md << "|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";
    for (const auto& scene : o.scenes) {
      for (const auto& p : o.planners) {
        if (!has_runs(runs, scene, p)) continue;
        const BenchSummary s = summarize(runs, scene, p, k);
        const bool opt = bench_planner_optimal(p);
        md << "| " << scene_slug(scene) << " | " << p << " | " << s.runs << " | " << s.solved
           << " | " << fmt_int(s.first_i_med) << " | " << fmt(s.first_t_med, 4) << " | "
           << fmt(s.first_cost_med, 2) << " | " << fmt_int(s.first_memory_med) << " | "
           << (opt ? fmt_int(s.i_med) : "n/a") << " | " << (opt ? fmt(s.t_med, 2) : "n/a") << " | "
           << (opt ? fmt_bytes(s.memory_med) : "n/a") << " | "
           << (opt ? fmt_sig(s.rate_med) : "n/a") << " | " << (opt ? std::to_string(s.fail) : "n/a")
           << " |\n";
      }
    }
  }
  md << "\n#### Work per iteration (means over every iteration of every run)\n\n"
     << "it/s: median iteration rate of a run; near: near-list entries (both trees for IB-RRT*, "
        "extend + connect for B-RRT*); goal tree: the share of inserted vertices that went to the "
        "goal tree.\n\n";
  md << "| Scene | Planner | it/s | near/it | motion checks/it | inserted/it | rewires/it | "
        "rewires/insert | goal tree |\n";
  md << "|---|---|--:|--:|--:|--:|--:|--:|--:|\n";
  for (const auto& scene : o.scenes) {
    for (const auto& p : o.planners) {
      if (!has_runs(runs, scene, p)) continue;
      WorkTotals w;
      double its = 0;
      for (const auto& r : runs) {
        if (r.scene != scene || r.planner != p) continue;
        its += static_cast<double>(r.iterations);
        w.near_entries += r.work.near_entries;
        w.motion_checks += r.work.motion_checks;
        w.inserted += r.work.inserted;
        w.inserted_goal_tree += r.work.inserted_goal_tree;
        w.rewired += r.work.rewired;
      }
      const BenchSummary s = summarize(runs, scene, p, 0);
      auto per = [&](std::uint64_t v) { return its > 0 ? static_cast<double>(v) / its : kNaN; };
      const double ins = static_cast<double>(w.inserted);
      md << "| " << scene_slug(scene) << " | " << p << " | " << fmt_int(s.iterations_per_s_med)
         << " | " << fmt(per(w.near_entries), 1) << " | " << fmt(per(w.motion_checks), 2) << " | "
         << fmt(per(w.inserted), 3) << " | " << fmt(per(w.rewired), 3) << " | "
         << fmt(ins > 0 ? static_cast<double>(w.rewired) / ins : kNaN, 3) << " | "
         << fmt(ins > 0 ? 100.0 * static_cast<double>(w.inserted_goal_tree) / ins : kNaN, 1)
         << "% |\n";
    }
  }
  // Figure 10, where both planners of a ratio ran on a scene, and only when the runs did not
  // stop at a target (BiRRT would stop at its first solution, the others at different times).
  const bool has_ib =
      std::find(o.planners.begin(), o.planners.end(), "ib-rrt-star") != o.planners.end();
  if (has_ib && !o.stop_at_target) {
    for (const auto& scene : o.scenes) {
      const TimeRatio a = time_ratio(runs, scene, "ib-rrt-star", "birrt");
      const TimeRatio b = time_ratio(runs, scene, "ib-rrt-star", "rrt-star");
      if (a.iteration.empty() && b.iteration.empty()) continue;
      md << "\n#### Figure 10 on " << scene_slug(scene)
         << ": running-time ratios (mean cumulative time at iteration i over seeds)\n\n";
      md << "| i | IB-RRT* / BiRRT | IB-RRT* / RRT* |\n|--:|--:|--:|\n";
      std::map<std::int64_t, std::pair<double, double>> rows;
      for (std::size_t i = 0; i < a.iteration.size(); ++i) {
        rows[static_cast<std::int64_t>(a.iteration[i])].first = a.ratio[i];
      }
      for (std::size_t i = 0; i < b.iteration.size(); ++i) {
        rows[static_cast<std::int64_t>(b.iteration[i])].second = b.ratio[i];
      }
      for (const auto& [it, v] : rows) {
        // Powers of two only (the table summarises the chart), from 1024 on: before that the
        // times are microseconds, clock and scheduling noise rather than work.
        if ((it & (it - 1)) != 0 || it < 1024) continue;
        md << "| " << it << " | " << (v.first > 0 ? fmt(v.first, 2) : "–") << " | "
           << (v.second > 0 ? fmt(v.second, 2) : "–") << " |\n";
      }
    }
  }
  return md.str();
}

std::string bench_csv(const BenchReportOptions& o, const std::vector<RunRecord>& runs) {
  std::ostringstream f;
  f.precision(10);
  f << "scene,planner,seed,dim,status,stop_reason,iterations,nodes,elapsed_s,first_iteration,"
       "first_time_s,first_cost,first_nodes,final_cost,optimum,storage_bytes";
  for (double e : o.eps) {
    const std::string l = eps_label(e);
    f << ",reach_iteration_" << l << ",reach_time_s_" << l << ",reach_nodes_" << l << ",reach_cost_"
      << l << ",memory_bytes_" << l << ",rate_" << l;
  }
  f << ",samples,state_checks,motion_checks,near_entries,inserted,inserted_goal_tree,rewired,"
       "propagation_steps,connections,hash_nodes\n";
  for (const auto& r : runs) {
    f << r.scene << "," << r.planner << "," << r.seed << "," << r.dim << "," << r.status << ","
      << r.stop_reason << "," << r.iterations << "," << r.nodes << "," << r.elapsed_s << ","
      << r.first_iteration << "," << r.first_time_s << "," << r.first_cost << "," << r.first_nodes
      << "," << r.final_cost << "," << r.optimum << "," << r.storage_bytes;
    for (std::size_t k = 0; k < o.eps.size(); ++k) {
      const TargetHit h = k < r.targets.size() ? r.targets[k] : TargetHit{};
      f << "," << h.iteration << "," << h.time_s << "," << h.nodes << "," << h.cost << ","
        << h.memory_bytes << "," << h.rate;
    }
    const WorkTotals& w = r.work;
    f << "," << w.samples << "," << w.state_checks << "," << w.motion_checks << ","
      << w.near_entries << "," << w.inserted << "," << w.inserted_goal_tree << "," << w.rewired
      << "," << w.propagation_steps << "," << w.connections << "," << w.hash_nodes << "\n";
  }
  return f.str();
}

std::string bench_trace_csv(const std::vector<RunRecord>& runs) {
  std::ostringstream f;
  f.precision(10);
  f << "scene,planner,seed,iteration,time_s,cost,nodes\n";
  for (const auto& r : runs) {
    for (const auto& p : r.trace) {
      f << r.scene << "," << r.planner << "," << r.seed << "," << p.iteration << "," << p.time_s
        << "," << p.cost << "," << p.nodes << "\n";
    }
  }
  return f.str();
}

std::string bench_json(const BenchReportOptions& o, const std::vector<RunRecord>& runs) {
  Json doc;
  doc["eps"] = o.eps;
  doc["nodes"] = std::int64_t{o.nodes};
  doc["nodes_3d"] = std::int64_t{o.nodes_3d};
  doc["iterations"] = o.iterations;
  doc["time_s"] = o.time_s;
  doc["stop_at_target"] = o.stop_at_target;
  Json& list = doc["runs"] = Json::array();
  for (const auto& r : runs) {
    Json& v = list.emplace_back();
    v["scene"] = r.scene;
    v["planner"] = r.planner;
    v["seed"] = std::uint64_t{r.seed};
    v["dim"] = r.dim;
    v["status"] = r.status;
    v["stop_reason"] = r.stop_reason;
    v["iterations"] = r.iterations;
    v["nodes"] = std::int64_t{r.nodes};
    v["elapsed_s"] = r.elapsed_s;
    v["first_iteration"] = r.first_iteration;
    v["first_time_s"] = r.first_time_s;
    v["first_cost"] = r.first_cost;
    v["first_nodes"] = std::int64_t{r.first_nodes};
    v["final_cost"] = r.final_cost;
    v["optimum"] = r.optimum;
    v["storage_bytes"] = std::uint64_t{r.storage_bytes};
    Json& targets = v["targets"] = Json::array();
    for (const auto& h : r.targets) {
      targets.push_back({{"iteration", h.iteration},
                         {"time_s", h.time_s},
                         {"nodes", std::int64_t{h.nodes}},
                         {"cost", h.cost},
                         {"memory_bytes", std::uint64_t{h.memory_bytes}},
                         {"rate", h.rate}});
    }
    const WorkTotals& k = r.work;
    v["work"] = {{"samples", std::uint64_t{k.samples}},
                 {"state_checks", std::uint64_t{k.state_checks}},
                 {"motion_checks", std::uint64_t{k.motion_checks}},
                 {"near_entries", std::uint64_t{k.near_entries}},
                 {"inserted", std::uint64_t{k.inserted}},
                 {"inserted_goal_tree", std::uint64_t{k.inserted_goal_tree}},
                 {"rewired", std::uint64_t{k.rewired}},
                 {"propagation_steps", std::uint64_t{k.propagation_steps}},
                 {"connections", std::uint64_t{k.connections}},
                 {"hash_nodes", std::uint64_t{k.hash_nodes}}};
    // The trace as parallel arrays (compact).
    Json iteration = Json::array(), time_s = Json::array(), cost = Json::array(),
         nodes = Json::array();
    for (const auto& p : r.trace) {
      iteration.push_back(p.iteration);
      time_s.push_back(p.time_s);
      cost.push_back(p.cost);
      nodes.push_back(std::int64_t{p.nodes});
    }
    v["trace"] = {{"iteration", std::move(iteration)},
                  {"time_s", std::move(time_s)},
                  {"cost", std::move(cost)},
                  {"nodes", std::move(nodes)}};
  }
  return json_line(doc) + "\n";
}

bool bench_from_json(const std::string& text, BenchReportOptions& o, std::vector<RunRecord>& runs,
                     std::string& err) {
  Json doc;
  if (!parse_json(text, doc, err)) return false;
  // Absent, null (a non-finite value written) and non-numbers read as the fallback.
  auto num = [](const Json& v, const char* key, double fallback = -1) {
    return json_number(v, key, fallback);
  };
  auto u64 = [&](const Json& v, const char* key) {
    return static_cast<std::uint64_t>(std::max(0.0, num(v, key, 0)));
  };
  if (!doc.is_object() || !doc.contains("eps") || !doc["eps"].is_array() || !doc.contains("runs") ||
      !doc["runs"].is_array()) {
    err = "not an `ibrrt bench --json` document (no eps / runs)";
    return false;
  }
  o = BenchReportOptions{};
  for (const Json& e : doc["eps"]) o.eps.push_back(e.is_number() ? e.get<double>() : 0.0);
  o.nodes = static_cast<std::int32_t>(num(doc, "nodes", 0));
  o.nodes_3d = static_cast<std::int32_t>(num(doc, "nodes_3d", 0));
  o.iterations = static_cast<std::int64_t>(num(doc, "iterations", 0));
  o.time_s = num(doc, "time_s", 0);
  o.stop_at_target = !doc.contains("stop_at_target") ||
                     (doc["stop_at_target"].is_boolean() && doc["stop_at_target"].get<bool>());
  runs.clear();
  for (const Json& v : doc["runs"]) {
    RunRecord r;
    r.scene = json_string(v, "scene");
    r.planner = json_string(v, "planner");
    r.seed = u64(v, "seed");
    r.dim = static_cast<int>(num(v, "dim", 2));
    r.status = json_string(v, "status");
    r.stop_reason = json_string(v, "stop_reason");
    r.iterations = static_cast<std::int64_t>(num(v, "iterations", 0));
    r.nodes = static_cast<std::int32_t>(num(v, "nodes", 0));
    r.elapsed_s = num(v, "elapsed_s", 0);
    r.first_iteration = static_cast<std::int64_t>(num(v, "first_iteration"));
    r.first_time_s = num(v, "first_time_s");
    r.first_cost = num(v, "first_cost");
    r.first_nodes = static_cast<std::int32_t>(num(v, "first_nodes"));
    r.final_cost = num(v, "final_cost");
    r.optimum = num(v, "optimum");
    r.storage_bytes = static_cast<std::size_t>(u64(v, "storage_bytes"));
    if (v.contains("targets") && v["targets"].is_array()) {
      for (const Json& h : v["targets"]) {
        TargetHit th;
        th.iteration = static_cast<std::int64_t>(num(h, "iteration"));
        th.time_s = num(h, "time_s");
        th.nodes = static_cast<std::int32_t>(num(h, "nodes"));
        th.cost = num(h, "cost");
        th.memory_bytes = static_cast<std::size_t>(u64(h, "memory_bytes"));
        th.rate = num(h, "rate");
        r.targets.push_back(th);
      }
    }
    if (v.contains("work")) {
      const Json& w = v["work"];
      r.work.samples = u64(w, "samples");
      r.work.state_checks = u64(w, "state_checks");
      r.work.motion_checks = u64(w, "motion_checks");
      r.work.near_entries = u64(w, "near_entries");
      r.work.inserted = u64(w, "inserted");
      r.work.inserted_goal_tree = u64(w, "inserted_goal_tree");
      r.work.rewired = u64(w, "rewired");
      r.work.propagation_steps = u64(w, "propagation_steps");
      r.work.connections = u64(w, "connections");
      r.work.hash_nodes = u64(w, "hash_nodes");
    }
    if (v.contains("trace") && v["trace"].is_object()) {
      const Json& t = v["trace"];
      const char* columns[] = {"iteration", "time_s", "cost", "nodes"};
      bool whole = true;
      for (const char* c : columns) whole = whole && t.contains(c) && t[c].is_array();
      if (whole) {
        const Json &it = t["iteration"], &ts = t["time_s"], &c = t["cost"], &n = t["nodes"];
        auto at = [](const Json& column, std::size_t i) {
          return column[i].is_number() ? column[i].get<double>() : 0.0;
        };
        for (std::size_t i = 0; i < it.size() && i < ts.size() && i < c.size() && i < n.size();
             ++i) {
          TracePoint p;
          p.iteration = static_cast<std::int64_t>(at(it, i));
          p.time_s = at(ts, i);
          p.cost = at(c, i);
          p.nodes = static_cast<std::int32_t>(at(n, i));
          r.trace.push_back(p);
        }
      }
    }
    if (std::find(o.scenes.begin(), o.scenes.end(), r.scene) == o.scenes.end()) {
      o.scenes.push_back(r.scene);
    }
    if (std::find(o.planners.begin(), o.planners.end(), r.planner) == o.planners.end()) {
      o.planners.push_back(r.planner);
    }
    runs.push_back(std::move(r));
  }
  return true;
}

}  // namespace ibrrt::host
