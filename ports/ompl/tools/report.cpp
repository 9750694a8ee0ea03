// ibrrt-vs-ompl — statistics, tables and plots (report.hpp). The SVG is written here, by hand:
// no plotting runtime.
#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace ibrrt::vs_ompl {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string printf_string(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string format_count(double v) {
  if (!std::isfinite(v)) return "–";
  if (v >= 1e6) return printf_string("%.2fM", v / 1e6);
  if (v >= 1e4) return printf_string("%.0fk", v / 1e3);
  if (v >= 100) return printf_string("%.0f", v);
  return printf_string("%.3g", v);
}

std::string format_ratio(double cost, double optimum) {
  if (!std::isfinite(cost) || cost < 0) return "–";
  return printf_string("%.4f", cost / optimum);
}

// The reference cost: c*, or the best any run found when the scene has no optimum.
double reference_cost(const SceneRuns& scene) {
  if (scene.optimum > 0) return scene.optimum;
  double best = kInf;
  for (const auto& runs : scene.runs) {
    for (const RunResult& r : runs) {
      if (r.final_cost > 0) best = std::min(best, r.final_cost);
    }
  }
  return best;
}

std::vector<double> first_times(const std::vector<RunResult>& runs) {
  std::vector<double> v;
  for (const RunResult& r : runs) v.push_back(r.first_time_s >= 0 ? r.first_time_s : kInf);
  return v;
}

std::vector<double> reach_times(const std::vector<RunResult>& runs, std::size_t k) {
  std::vector<double> v;
  for (const RunResult& r : runs) {
    const double t = k < r.reach_time_s.size() ? r.reach_time_s[k] : -1;
    v.push_back(t >= 0 ? t : kInf);
  }
  return v;
}

std::vector<double> costs_at(const std::vector<RunResult>& runs, double t) {
  std::vector<double> v;
  for (const RunResult& r : runs) v.push_back(r.cost_at(t));
  return v;
}

std::string time_cell(const Spread& s) {
  if (s.n == 0) return "";
  std::string out;
  if (std::isfinite(s.median)) {
    out = format_seconds(s.median);
    if (s.n > 1) out += " (" + format_seconds(s.lo) + "–" + format_seconds(s.hi) + ")";
  } else {
    out = "–";
  }
  if (s.finite < s.n) out += " " + std::to_string(s.finite) + "/" + std::to_string(s.n);
  return out;
}

std::string cost_cell(const Spread& s, double reference) {
  if (s.n == 0 || !std::isfinite(s.median)) {
    return s.finite > 0 ? "– " + std::to_string(s.finite) + "/" + std::to_string(s.n) : "–";
  }
  std::string out = format_ratio(s.median, reference);
  if (s.n > 1)
    out += " (" + format_ratio(s.lo, reference) + "–" + format_ratio(s.hi, reference) + ")";
  if (s.finite < s.n) out += " " + std::to_string(s.finite) + "/" + std::to_string(s.n);
  return out;
}

std::string eps_label(double eps) { return printf_string("%g", 1 + eps) + " c*"; }

bool optimising(const PlannerInfo& p) { return !p.first_solution; }

double planner_budget(const SceneRuns& scene, const PlannerInfo& p) {
  if (p.first_solution) return scene.first_budget_s;
  return p.library ? scene.ibrrt_budget_s : scene.ompl_budget_s;
}

std::size_t eps_index(const ReportOptions& options, double eps) {
  for (std::size_t k = 0; k < options.eps.size(); ++k) {
    if (std::abs(options.eps[k] - eps) < 1e-12) return k;
  }
  return options.eps.size();
}

const char* color_of(const std::string& name) {
  static const std::pair<const char*, const char*> colors[] = {{"ib-rrt-star", "#d62728"},
                                                               {"b-rrt-star", "#ff7f0e"},
                                                               {"rrt-star", "#8c564b"},
                                                               {"birrt", "#e377c2"},
                                                               {"RRTstar", "#1f77b4"},
                                                               {"RRTstar-rdisc", "#17becf"},
                                                               {"InformedRRTstar", "#2ca02c"},
                                                               {"BITstar", "#9467bd"},
                                                               {"RRTConnect", "#555555"},
                                                               {"BiTRRT", "#bcbd22"},
                                                               {"ib-rrt-star-informed", "#c51b7d"},
                                                               {"b-rrt-star-informed", "#fdae61"},
                                                               {"rrt-star-informed", "#000000"},
                                                               {"ib-rrt-star-tuned", "#d62728"},
                                                               {"rrt-star-tuned", "#7f7f7f"},
                                                               {"ib-rrt-star-4096", "#e7969c"},
                                                               {"rrt-star-4096", "#c7c7c7"}};
  for (const auto& c : colors) {
    if (name == c.first) return c.second;
  }
  return "#000000";
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else if (c == '&') {
      out += "&amp;";
    } else {
      out += c;
    }
  }
  return out;
}

std::string time_tick_label(int decade) {
  static const char* labels[] = {"10 µs", "100 µs", "1 ms",  "10 ms", "100 ms",
                                 "1 s",   "10 s",   "100 s", "1000 s"};
  const int i = decade + 5;
  return i >= 0 && i < 9 ? labels[i] : printf_string("1e%g s", decade);
}

std::string excess_tick_label(int decade) {
  static const char* labels[] = {"0.001 %", "0.01 %", "0.1 %", "1 %", "10 %", "100 %", "1000 %"};
  const int i = decade + 5;
  return i >= 0 && i < 7 ? labels[i] : printf_string("1e%g", decade);
}

}  // namespace

std::string format_seconds(double s) {
  if (!std::isfinite(s) || s < 0) return "–";
  if (s < 1e-3) return printf_string("%.3g µs", s * 1e6);
  if (s < 1) return printf_string("%.3g ms", s * 1e3);
  return printf_string("%.3g s", s);
}

Spread spread(std::vector<double> values) {
  Spread s;
  s.n = static_cast<int>(values.size());
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  s.median = n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  s.lo = values.front();
  s.hi = values.back();
  for (double v : values) s.finite += std::isfinite(v) ? 1 : 0;
  return s;
}

Verdict verdict(const SceneRuns& scene, const ReportOptions& options) {
  Verdict v;
  const std::size_t k = eps_index(options, 0.01);
  for (std::size_t i = 0; i < scene.planners.size(); ++i) {
    const PlannerInfo& p = *scene.planners[i];
    const double first = spread(first_times(scene.runs[i])).median;
    if (p.name == std::string("RRTConnect")) v.rrtconnect_first = first;
    if (p.library && std::isfinite(first) &&
        (v.ibrrt_fastest == nullptr || first < v.ibrrt_fastest_first)) {
      v.ibrrt_fastest = &p;
      v.ibrrt_fastest_first = first;
    }
    if (!optimising(p) || k == options.eps.size()) continue;
    const double t = spread(reach_times(scene.runs[i], k)).median;
    if (!std::isfinite(t)) continue;
    if (p.library && (v.ibrrt_time < 0 || t < v.ibrrt_time)) {
      v.ibrrt_best = &p;
      v.ibrrt_time = t;
      v.ibrrt_first = spread(first_times(scene.runs[i])).median;
    }
    if (!p.library && (v.ompl_time < 0 || t < v.ompl_time)) {
      v.ompl_best = &p;
      v.ompl_time = t;
    }
  }
  for (std::size_t i = 0; i < scene.planners.size(); ++i) {
    const PlannerInfo& p = *scene.planners[i];
    if (!optimising(p)) continue;
    const double c = spread(costs_at(scene.runs[i], scene.ibrrt_budget_s)).median;
    if (!std::isfinite(c)) continue;
    if (p.library && (v.ibrrt_cheapest == nullptr || c < v.ibrrt_cost_at_budget)) {
      v.ibrrt_cheapest = &p;
      v.ibrrt_cost_at_budget = c;
    }
    if (!p.library && (v.ompl_cheapest == nullptr || c < v.ompl_cost_at_budget)) {
      v.ompl_cheapest = &p;
      v.ompl_cost_at_budget = c;
    }
  }
  if (v.ibrrt_best == nullptr && v.ibrrt_cheapest != nullptr) {
    for (std::size_t i = 0; i < scene.planners.size(); ++i) {
      if (scene.planners[i] == v.ibrrt_cheapest) {
        v.ibrrt_first = spread(first_times(scene.runs[i])).median;
      }
    }
  }
  if (v.ibrrt_time > 0) {
    v.at_time = std::min(40 * v.ibrrt_time, scene.ompl_budget_s);
    const PlannerInfo* best = nullptr;
    for (std::size_t i = 0; i < scene.planners.size(); ++i) {
      const PlannerInfo& p = *scene.planners[i];
      if (p.library || !optimising(p)) continue;
      const double c = spread(costs_at(scene.runs[i], v.at_time)).median;
      if (std::isfinite(c) && (v.ompl_cost_at_40x < 0 || c < v.ompl_cost_at_40x)) {
        v.ompl_cost_at_40x = c;
        best = &p;
      }
    }
    if (v.ompl_best == nullptr) v.ompl_best = best;
  }
  return v;
}

std::string summary_markdown(const std::vector<SceneRuns>& scenes, const ReportOptions& options) {
  std::ostringstream md;
  md << "| scene | c* | ibrrt's best: time to 1.01 c* | OMPL's best optimiser: time to 1.01 c* "
        "| ratio ibrrt / OMPL | OMPL's best cost at 40 × ibrrt's time | 40× sooner? "
        "| cost at ibrrt's budget: ibrrt's best / OMPL's best "
        "| first solution: ibrrt's best / RRTConnect | no later? "
        "| ibrrt's fastest first solution |\n"
     << "|---|---:|---|---|---:|---|:-:|---|---|:-:|---|\n";
  for (const SceneRuns& s : scenes) {
    const Verdict v = verdict(s, options);
    md << "| " << s.name << " | " << (s.optimum > 0 ? printf_string("%.4f", s.optimum) : "–")
       << " | ";
    if (v.ibrrt_best != nullptr) {
      md << format_seconds(v.ibrrt_time) << " (" << v.ibrrt_best->label << ")";
    } else {
      md << "not within " << format_seconds(s.ibrrt_budget_s);
    }
    md << " | ";
    const bool ompl_reached = v.ompl_time > 0;
    if (ompl_reached) {
      md << format_seconds(v.ompl_time) << " (" << v.ompl_best->label << ")";
    } else {
      md << "not within " << format_seconds(s.ompl_budget_s);
    }
    md << " | ";
    if (v.ibrrt_time > 0 && ompl_reached) {
      const double r = v.ibrrt_time / v.ompl_time;
      md << printf_string("%.3g", r) << " (1/" << printf_string("%.0f", 1 / r) << ")";
    } else if (v.ibrrt_time > 0) {
      const double r = v.ibrrt_time / s.ompl_budget_s;
      md << "< " << printf_string("%.3g", r) << " (1/" << printf_string("%.0f", 1 / r) << ")";
    } else {
      md << "–";
    }
    md << " | ";
    if (v.ompl_cost_at_40x > 0) {
      md << format_ratio(v.ompl_cost_at_40x, s.optimum) << " c* at " << format_seconds(v.at_time);
      if (v.ompl_best != nullptr && !ompl_reached) md << " (" << v.ompl_best->label << ")";
    } else {
      md << "–";
    }
    md << " | ";
    if (v.ibrrt_time > 0 && ompl_reached) {
      md << (40 * v.ibrrt_time <= v.ompl_time ? "yes" : "no");
    } else if (v.ibrrt_time > 0) {
      // OMPL did not get there within its budget: that settles it if the budget is >= 40 x.
      md << (40 * v.ibrrt_time <= s.ompl_budget_s ? "yes" : "? (budget < 40×)");
    } else {
      md << "–";
    }
    md << " | ";
    if (v.ibrrt_cheapest != nullptr) {
      md << format_ratio(v.ibrrt_cost_at_budget, s.optimum) << " (" << v.ibrrt_cheapest->label
         << ")";
    } else {
      md << "–";
    }
    md << " / ";
    if (v.ompl_cheapest != nullptr) {
      md << format_ratio(v.ompl_cost_at_budget, s.optimum) << " (" << v.ompl_cheapest->label << ")";
    } else {
      md << "–";
    }
    md << " at " << format_seconds(s.ibrrt_budget_s);
    md << " | " << format_seconds(v.ibrrt_first) << " / " << format_seconds(v.rrtconnect_first)
       << " | ";
    if (v.ibrrt_first > 0 && v.rrtconnect_first > 0) {
      md << (v.ibrrt_first <= v.rrtconnect_first ? "yes" : "no");
    } else {
      md << "–";
    }
    md << " | ";
    if (v.ibrrt_fastest != nullptr) {
      md << format_seconds(v.ibrrt_fastest_first) << " (" << v.ibrrt_fastest->label << ")";
    } else {
      md << "–";
    }
    md << " |\n";
  }
  return md.str();
}

std::string scene_markdown(const SceneRuns& scene, const ReportOptions& options) {
  std::ostringstream md;
  const double ref = reference_cost(scene);
  md << "### " << scene.name << "\n\n`" << scene.source << "`: " << scene.dim << "D, "
     << scene.obstacles << " obstacles, ";
  if (scene.optimum > 0) {
    md << "c* = " << printf_string("%.6g", scene.optimum);
  } else {
    md << "no known optimum (costs relative to the best path found, c*)";
  }
  md << ". Budgets per run: ibrrt's optimisers " << format_seconds(scene.ibrrt_budget_s)
     << ", OMPL's " << format_seconds(scene.ompl_budget_s) << ", feasible planners "
     << format_seconds(scene.first_budget_s) << " (each stops at its first solution)"
     << (options.stop_at_target && !options.eps.empty()
             ? "; optimisers stop early at " + eps_label(options.eps.back())
             : std::string())
     << "; " << options.seeds << " seeds.\n\n";
  md << "![" << scene.name << ": cost against time](" << options.img_link << scene.name
     << ".svg)\n\n";

  md << "| planner | first solution |";
  for (double e : options.eps) md << " to " << eps_label(e) << " |";
  md << "\n|---|---|";
  for (std::size_t k = 0; k < options.eps.size(); ++k) md << "---|";
  md << "\n";
  for (std::size_t i = 0; i < scene.planners.size(); ++i) {
    const PlannerInfo& p = *scene.planners[i];
    md << "| " << p.label << " | " << time_cell(spread(first_times(scene.runs[i]))) << " |";
    for (std::size_t k = 0; k < options.eps.size(); ++k) {
      md << " " << (optimising(p) ? time_cell(spread(reach_times(scene.runs[i], k))) : "") << " |";
    }
    md << "\n";
  }
  md << "\n| planner | first cost |";
  for (double b : options.budgets) md << " cost at " << format_seconds(b) << " |";
  md << " returned path |\n|---|---|";
  for (std::size_t k = 0; k < options.budgets.size(); ++k) md << "---|";
  md << "---|\n";
  for (std::size_t i = 0; i < scene.planners.size(); ++i) {
    const PlannerInfo& p = *scene.planners[i];
    std::vector<double> first, final_costs;
    for (const RunResult& r : scene.runs[i]) {
      first.push_back(r.first_cost > 0 ? r.first_cost : kInf);
      final_costs.push_back(r.final_cost > 0 ? r.final_cost : kInf);
    }
    md << "| " << p.label << " | " << cost_cell(spread(first), ref) << " |";
    for (double b : options.budgets) {
      md << " "
         << (optimising(p) && b <= planner_budget(scene, p) * 1.0001
                 ? cost_cell(spread(costs_at(scene.runs[i], b)), ref)
                 : "")
         << " |";
    }
    md << " " << cost_cell(spread(final_costs), ref) << " |\n";
  }
  md << "\n| planner | iterations/s | bytes/vertex | vertices | heap allocations/iteration "
        "| worst iteration | paths checked ok | core share "
        "|\n|---|---:|---:|---:|---:|---|---:|---:|\n";
  for (std::size_t i = 0; i < scene.planners.size(); ++i) {
    const PlannerInfo& p = *scene.planners[i];
    std::vector<double> rate, bytes, vertices, allocs, worst, share;
    int ok = 0;
    int with_path = 0;
    for (const RunResult& r : scene.runs[i]) {
      if (r.elapsed_s > 0) rate.push_back(static_cast<double>(r.iterations) / r.elapsed_s);
      if (r.elapsed_s > 0) share.push_back(r.cpu_s / r.elapsed_s);
      bytes.push_back(r.bytes_per_vertex);
      vertices.push_back(static_cast<double>(r.vertices));
      allocs.push_back(r.iterations > 0
                           ? static_cast<double>(r.allocations) / static_cast<double>(r.iterations)
                           : 0);
      worst.push_back(r.worst_iteration_s);
      if (r.final_cost > 0) {
        ++with_path;
        ok += r.path_ok ? 1 : 0;
      } else if (!r.path_ok) {
        ++with_path;  // a solution seen but not returned
      }
    }
    const Spread w = spread(worst);
    md << "| " << p.label << " | " << format_count(spread(rate).median) << " | "
       << printf_string("%.1f", spread(bytes).median) << " | "
       << format_count(spread(vertices).median) << " | "
       << printf_string("%.3g", spread(allocs).median) << " | " << format_seconds(w.median)
       << " (max " << format_seconds(w.hi) << ") | " << ok << "/" << with_path << " | "
       << (share.empty() ? std::string("–") : printf_string("%.0f %%", 100 * spread(share).median))
       << " |\n";
  }
  md << "\n";
  return md.str();
}

std::string convergence_svg(const SceneRuns& scene, const ReportOptions& options) {
  const double ref = reference_cost(scene);
  const double kWidth = 860, kHeight = 470;
  const double x0 = 80, x1 = 590, y0 = 40, y1 = 420;
  double t_min = kInf, t_max = 0;
  for (std::size_t i = 0; i < scene.planners.size(); ++i) {
    t_max = std::max(t_max, planner_budget(scene, *scene.planners[i]));
    for (const RunResult& r : scene.runs[i]) {
      if (r.first_time_s > 0) t_min = std::min(t_min, r.first_time_s);
    }
  }
  if (!std::isfinite(t_min)) t_min = 1e-3;
  const int dx0 = std::max(-5, static_cast<int>(std::floor(std::log10(t_min))));
  const int dx1 = std::max(dx0 + 1, static_cast<int>(std::ceil(std::log10(t_max) - 1e-9)));
  const int dy0 = -4;
  const int dy1 = 1;  // 0.01 % .. 1000 %
  auto px = [&](double t) { return x0 + (std::log10(t) - dx0) / (dx1 - dx0) * (x1 - x0); };
  auto py = [&](double excess) {
    const double e = std::clamp(excess, std::pow(10.0, dy0), std::pow(10.0, dy1));
    return y1 - (std::log10(e) - dy0) / (dy1 - dy0) * (y1 - y0);
  };

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight
      << "\" viewBox=\"0 0 " << kWidth << " " << kHeight
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg << "<text x=\"" << x0 << "\" y=\"22\" font-size=\"14\">" << xml_escape(scene.name)
      << ": cost against time, median of " << options.seeds << " seeds"
      << (scene.optimum > 0 ? "" : " (c*: best path found)") << "</text>\n";
  // Grid and axes.
  for (int d = dx0; d <= dx1; ++d) {
    const double x = px(std::pow(10.0, d));
    svg << "<line x1=\"" << x << "\" y1=\"" << y0 << "\" x2=\"" << x << "\" y2=\"" << y1
        << "\" stroke=\"#e0e0e0\"/>\n<text x=\"" << x << "\" y=\"" << y1 + 18
        << "\" text-anchor=\"middle\">" << time_tick_label(d) << "</text>\n";
  }
  for (int d = dy0; d <= dy1; ++d) {
    const double y = py(std::pow(10.0, d));
    svg << "<line x1=\"" << x0 << "\" y1=\"" << y << "\" x2=\"" << x1 << "\" y2=\"" << y
        << "\" stroke=\"#e0e0e0\"/>\n<text x=\"" << x0 - 6 << "\" y=\"" << y + 4
        << "\" text-anchor=\"end\">" << excess_tick_label(d) << "</text>\n";
  }
  for (double e : options.eps) {
    const double y = py(e);
    svg << "<line x1=\"" << x0 << "\" y1=\"" << y << "\" x2=\"" << x1 << "\" y2=\"" << y
        << "\" stroke=\"#999\" stroke-dasharray=\"2,3\"/>\n<text x=\"" << x1 - 4 << "\" y=\""
        << y - 4 << "\" text-anchor=\"end\" fill=\"#777\">" << xml_escape(eps_label(e))
        << "</text>\n";
  }
  svg << "<rect x=\"" << x0 << "\" y=\"" << y0 << "\" width=\"" << x1 - x0 << "\" height=\""
      << y1 - y0 << "\" fill=\"none\" stroke=\"black\"/>\n"
      << "<text x=\"" << (x0 + x1) / 2 << "\" y=\"" << kHeight - 14
      << "\" text-anchor=\"middle\">time since the start of planning (log)</text>\n"
      << "<text transform=\"translate(18," << (y0 + y1) / 2
      << ") rotate(-90)\" text-anchor=\"middle\">cost / c* − 1 (log)</text>\n";
  svg << "<clipPath id=\"plot\"><rect x=\"" << x0 << "\" y=\"" << y0 << "\" width=\"" << x1 - x0
      << "\" height=\"" << y1 - y0 << "\"/></clipPath>\n";

  // Curves: the median over seeds, sampled on a log grid up to each planner's budget.
  constexpr int kSamples = 300;
  double legend_y = y0 + 8;
  for (std::size_t i = 0; i < scene.planners.size(); ++i) {
    const PlannerInfo& p = *scene.planners[i];
    const char* color = color_of(p.name);
    const char* dash = p.library ? "" : " stroke-dasharray=\"7,4\"";
    if (optimising(p)) {
      std::ostringstream d;
      bool pen = false;
      const double budget = planner_budget(scene, p);
      for (int s = 0; s <= kSamples; ++s) {
        const double t = std::pow(10.0, dx0 + (dx1 - dx0) * s / static_cast<double>(kSamples));
        if (t > budget * 1.0001) break;
        const double c = spread(costs_at(scene.runs[i], t)).median;
        if (!std::isfinite(c)) {
          pen = false;
          continue;
        }
        d << (pen ? " L" : " M") << printf_string("%.1f", px(t)) << ","
          << printf_string("%.1f", py(c / ref - 1));
        pen = true;
      }
      svg << "<path clip-path=\"url(#plot)\" d=\"" << d.str() << "\" fill=\"none\" stroke=\""
          << color << "\" stroke-width=\"" << (p.library ? 2.2 : 1.6) << "\"" << dash << "/>\n";
      svg << "<line x1=\"" << x1 + 16 << "\" y1=\"" << legend_y << "\" x2=\"" << x1 + 46
          << "\" y2=\"" << legend_y << "\" stroke=\"" << color << "\" stroke-width=\"2\"" << dash
          << "/>\n";
    } else {
      const double t = spread(first_times(scene.runs[i])).median;
      std::vector<double> costs;
      for (const RunResult& r : scene.runs[i])
        costs.push_back(r.first_cost > 0 ? r.first_cost : kInf);
      const double c = spread(costs).median;
      if (std::isfinite(t) && std::isfinite(c)) {
        svg << "<circle cx=\"" << px(t) << "\" cy=\"" << py(c / ref - 1) << "\" r=\"5\" fill=\""
            << color << "\" stroke=\"black\"/>\n";
      }
      svg << "<circle cx=\"" << x1 + 31 << "\" cy=\"" << legend_y << "\" r=\"5\" fill=\"" << color
          << "\" stroke=\"black\"/>\n";
    }
    svg << "<text x=\"" << x1 + 54 << "\" y=\"" << legend_y + 4 << "\">" << xml_escape(p.label)
        << "</text>\n";
    legend_y += 20;
  }
  svg << "<text x=\"" << x1 + 16 << "\" y=\"" << legend_y + 12
      << "\" fill=\"#555\" font-size=\"11\">dots: first solution (median)</text>\n";
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace ibrrt::vs_ompl
