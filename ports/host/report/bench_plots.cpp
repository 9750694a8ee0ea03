// ibrrt host port — the bench charts: convergence (best cost against iterations and against
// time, median and interquartile band over seeds, c* dashed), Figure 10's running-time ratios,
// and box plots of the Figure 9 quantities over scenes.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "report/bench.hpp"
#include "report/plot_svg.hpp"

namespace ibrrt::host {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Fixed colours per planner, so every chart agrees.
std::string planner_colour(const std::string& p) {
  const auto& all = bench_planners();
  const auto it = std::find(all.begin(), all.end(), p);
  return plot_colour(static_cast<std::size_t>(it - all.begin()));
}

std::string display_name(const std::string& p) {
  if (p == "ib-rrt-star") return "IB-RRT*";
  if (p == "b-rrt-star") return "B-RRT*";
  if (p == "rrt-star") return "RRT*";
  if (p == "birrt") return "BiRRT";
  return p;
}

// Median and quartiles of a run's cost at each x, where cost_at(run, x) gives +inf before the
// run's first solution (so a band may be open at the top).
template <class CostAt>
PlotSeries cost_series(const std::vector<const RunRecord*>& runs, const std::vector<double>& xs,
                       CostAt cost_at) {
  PlotSeries s;
  for (double x : xs) {
    std::vector<double> c;
    for (const RunRecord* r : runs) c.push_back(cost_at(*r, x));
    s.x.push_back(x);
    const double med = quantile(c, 0.5);
    s.y.push_back(std::isfinite(med) ? med : kNaN);
    s.lo.push_back(quantile(c, 0.25));
    s.hi.push_back(quantile(c, 0.75));
  }
  return s;
}

// The cost of the last trace point at or before key(p) <= x; the last point holds after the
// run ended (it stopped at its target or a cap).
template <class Key>
double cost_before(const RunRecord& r, double x, Key key) {
  double c = kInf;
  for (const TracePoint& p : r.trace) {
    if (key(p) > x) break;
    c = p.cost > 0 ? p.cost : kInf;
  }
  return c;
}

// Starts the x axis just before the first point any series has.
void x_range_from_data(LinePlot& plot) {
  double first = kInf;
  for (const PlotSeries& s : plot.series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (std::isfinite(s.y[i]) && s.x[i] > 0) {
        first = std::min(first, s.x[i]);
        break;
      }
    }
  }
  if (std::isfinite(first)) plot.x_min = plot.log_x ? first / 1.5 : first;
}

void y_range_for_costs(LinePlot& plot, double optimum) {
  x_range_from_data(plot);
  double top = -kInf, bottom = kInf;
  for (const PlotSeries& s : plot.series) {
    for (double v : s.y) {
      if (std::isfinite(v)) top = std::max(top, v);
    }
    for (double v : s.lo) {
      if (std::isfinite(v)) bottom = std::min(bottom, v);
    }
  }
  if (optimum > 0) bottom = std::min(bottom, optimum);
  if (std::isfinite(top) && std::isfinite(bottom) && top > bottom) {
    plot.y_min = bottom - (top - bottom) * 0.02;
    plot.y_max = top + (top - bottom) * 0.05;
  }
}

}  // namespace

std::string scene_slug(const std::string& scene) {
  std::string s = scene;
  if (s.rfind("builtin:", 0) == 0) s = s.substr(8);
  const std::size_t slash = s.find_last_of('/');
  if (slash != std::string::npos) s = s.substr(slash + 1);
  if (s.size() > 6 && s.compare(s.size() - 6, 6, ".scene") == 0) s.resize(s.size() - 6);
  for (char& c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  }
  return s;
}

std::vector<std::string> write_bench_plots(const BenchReportOptions& o,
                                           const std::vector<RunRecord>& runs,
                                           const std::string& prefix, std::string& err) {
  std::vector<std::string> files;
  auto emit = [&](const std::string& name, const std::string& svg) {
    const std::string file = prefix + name;
    if (!write_text_file(file, svg, err)) return false;
    files.push_back(file);
    return true;
  };

  for (const std::string& scene : o.scenes) {
    const std::string slug = scene_slug(scene);
    double optimum = -1;
    std::set<std::int64_t> iterations;
    double t_lo = kInf, t_hi = 0;
    std::vector<std::pair<std::string, std::vector<const RunRecord*>>> by_planner;
    for (const std::string& p : o.planners) {
      // BiRRT stops at its first solution: its cost curve is one point, so it is drawn only
      // when the runs went on (no target to stop at).
      if (!bench_planner_optimal(p) && o.stop_at_target) continue;
      std::vector<const RunRecord*> rs;
      for (const RunRecord& r : runs) {
        if (r.scene != scene || r.planner != p) continue;
        rs.push_back(&r);
        optimum = r.optimum;
        for (const TracePoint& t : r.trace) {
          iterations.insert(t.iteration);
          if (t.time_s > 0) t_lo = std::min(t_lo, t.time_s);
        }
        t_hi = std::max(t_hi, r.elapsed_s);
      }
      if (!rs.empty()) by_planner.emplace_back(p, std::move(rs));
    }
    if (by_planner.empty()) continue;

    LinePlot by_it;
    by_it.title = "Best cost on " + slug + " (median and interquartile range over seeds)";
    by_it.x_label = "iterations";
    by_it.y_label = "best path cost";
    by_it.log_x = true;
    const std::vector<double> xs(iterations.begin(), iterations.end());
    for (const auto& [p, rs] : by_planner) {
      PlotSeries s = cost_series(rs, xs, [](const RunRecord& r, double x) {
        return cost_before(r, x,
                           [](const TracePoint& t) { return static_cast<double>(t.iteration); });
      });
      s.name = display_name(p);
      s.colour = planner_colour(p);
      by_it.series.push_back(std::move(s));
    }
    if (optimum > 0)
      by_it.references.push_back({"c* = " + std::to_string(optimum).substr(0, 8), optimum});
    y_range_for_costs(by_it, optimum);
    if (!emit(slug + "-cost-iterations.svg", render_line_plot(by_it))) return files;

    LinePlot by_t = by_it;
    by_t.title = "Best cost on " + slug + " against time (median and interquartile range)";
    by_t.x_label = "time (s)";
    by_t.series.clear();
    by_t.x_min = by_t.x_max = by_t.y_min = by_t.y_max = kNaN;
    std::vector<double> ts;
    if (std::isfinite(t_lo) && t_hi > t_lo) {
      const int n = 80;
      for (int i = 0; i <= n; ++i) {
        ts.push_back(t_lo * std::pow(t_hi / t_lo, static_cast<double>(i) / n));
      }
    }
    for (const auto& [p, rs] : by_planner) {
      PlotSeries s = cost_series(rs, ts, [](const RunRecord& r, double x) {
        return cost_before(r, x, [](const TracePoint& t) { return t.time_s; });
      });
      s.name = display_name(p);
      s.colour = planner_colour(p);
      by_t.series.push_back(std::move(s));
    }
    y_range_for_costs(by_t, optimum);
    if (!emit(slug + "-cost-time.svg", render_line_plot(by_t))) return files;

    LinePlot ratio;
    ratio.title = "Running-time ratios on " + slug + " (Figure 10)";
    ratio.x_label = "iterations";
    ratio.y_label = "cumulative time ratio";
    ratio.log_x = true;
    for (const char* den : {"birrt", "rrt-star"}) {
      if (o.stop_at_target) break;  // runs of different lengths: see bench_markdown
      const TimeRatio tr = time_ratio(runs, scene, "ib-rrt-star", den);
      if (tr.iteration.empty()) continue;
      PlotSeries s;
      s.name = "IB-RRT* / " + display_name(den);
      s.colour = planner_colour(den);
      // Below 64 iterations the times are a few microseconds: clock noise, not work.
      for (std::size_t i = 0; i < tr.iteration.size(); ++i) {
        if (tr.iteration[i] < 64) continue;
        s.x.push_back(tr.iteration[i]);
        s.y.push_back(tr.ratio[i]);
      }
      ratio.series.push_back(std::move(s));
    }
    if (!ratio.series.empty()) {
      ratio.references.push_back({"1", 1.0});
      ratio.y_min = 0;
      if (!emit(slug + "-time-ratio.svg", render_line_plot(ratio))) return files;
    }
  }

  // Box plots over scenes: Figure 9(a)-(f). The first-solution charts once; the target
  // charts (iterations, time, memory, convergence rate) once per eps, named ...-eps<E>-boxplot.
  struct Metric {
    const char* name;
    const char* title;
    const char* y_label;
    bool per_target;
    double (*value)(const RunRecord&, std::size_t k);
  };
  static const Metric metrics[] = {
      {"first-iterations", "Iterations to the first solution, Figure 9(a)", "iterations", false,
       [](const RunRecord& r, std::size_t) {
         return r.first_iteration > 0 ? static_cast<double>(r.first_iteration) : kNaN;
       }},
      {"first-time", "Time to the first solution, Figure 9(b)", "seconds", false,
       [](const RunRecord& r, std::size_t) { return r.first_time_s > 0 ? r.first_time_s : kNaN; }},
      {"target-iterations", "Iterations to the target, Figure 9(c)", "iterations", true,
       [](const RunRecord& r, std::size_t k) {
         return k < r.targets.size() && r.targets[k].iteration > 0
                    ? static_cast<double>(r.targets[k].iteration)
                    : kNaN;
       }},
      {"target-time", "Time to the target, Figure 9(d)", "seconds", true,
       [](const RunRecord& r, std::size_t k) {
         return k < r.targets.size() && r.targets[k].time_s > 0 ? r.targets[k].time_s : kNaN;
       }},
      {"memory", "Memory at the target (bytes_required for its nodes), Figure 9(e)", "bytes", true,
       [](const RunRecord& r, std::size_t k) {
         return k < r.targets.size() && r.targets[k].iteration >= 0
                    ? static_cast<double>(r.targets[k].memory_bytes)
                    : kNaN;
       }},
      {"rate", "Convergence rate (C_init - C*) / (t* - t_init), Figure 9(f)",
       "cost units per second", true,
       [](const RunRecord& r, std::size_t k) {
         return k < r.targets.size() && r.targets[k].rate > 0 ? r.targets[k].rate : kNaN;
       }},
  };
  for (const Metric& m : metrics) {
    const std::size_t n_targets = m.per_target ? o.eps.size() : 1;
    for (std::size_t k = 0; k < n_targets; ++k) {
      char eps[32];
      std::snprintf(eps, sizeof eps, "%g", k < o.eps.size() ? o.eps[k] : 0.0);
      BoxPlot box;
      box.title =
          std::string(m.title) + (m.per_target ? std::string(", target (1 + ") + eps + ") c*" : "");
      box.y_label = m.y_label;
      box.log_y = true;
      std::vector<std::string> planners;
      for (const auto& p : o.planners) {
        if (!m.per_target || bench_planner_optimal(p)) planners.push_back(p);
      }
      for (const auto& p : planners) {
        box.series.push_back(display_name(p));
        box.colours.push_back(planner_colour(p));
      }
      bool any = false;
      for (const std::string& scene : o.scenes) {
        BoxGroup g;
        g.label = scene_slug(scene);
        for (const auto& p : planners) {
          std::vector<double> v;
          for (const RunRecord& r : runs) {
            if (r.scene == scene && r.planner == p) v.push_back(m.value(r, k));
          }
          g.boxes.push_back(box_stats(v));
          any = any || g.boxes.back().count > 0;
        }
        box.groups.push_back(std::move(g));
      }
      if (!any) continue;
      const std::string file =
          std::string(m.name) + (m.per_target ? std::string("-eps") + eps : "") + "-boxplot.svg";
      if (!emit(file, render_box_plot(box))) return files;
    }
  }
  return files;
}

}  // namespace ibrrt::host
