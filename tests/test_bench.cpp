// `ibrrt bench` and `ibrrt snapshot`, end to end on tiny runs: the CSV and JSON fields read
// back, the Markdown tables agree with the runs (Fail counts, medians), reached iterations are
// never before the first solution, memory is bytes_required of the nodes held, the charts are
// well-formed SVG with one series per planner; plus the statistics helpers on known inputs.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "ibrrt/ibrrt.hpp"
#include "report/bench.hpp"
#include "report/json.hpp"
#include "report/plot_svg.hpp"
#include "support/cli.hpp"

using namespace ibrrt;
using namespace ibrrt::host;
using namespace ibrrt::test;

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::stringstream ss(s);
  while (std::getline(ss, item, sep)) out.push_back(item);
  return out;
}

// A well-formedness check sufficient for what the tool writes: tags nest and close, attribute
// values are quoted, the root is <svg>. Returns "" or what is wrong.
std::string xml_problem(const std::string& s) {
  std::vector<std::string> stack;
  std::size_t i = 0;
  bool root_seen = false;
  while ((i = s.find('<', i)) != std::string::npos) {
    const std::size_t end = s.find('>', i);
    if (end == std::string::npos) return "unterminated tag";
    const std::string tag = s.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.empty()) return "empty tag";
    if (tag[0] == '?' || tag[0] == '!') continue;
    std::size_t quotes = 0;
    for (char c : tag) quotes += c == '"';
    if (quotes % 2 != 0) return "unbalanced quotes in <" + tag + ">";
    if (tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (stack.empty() || stack.back() != name) return "mismatched </" + name + ">";
      stack.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \n/"));
    if (!root_seen) {
      if (name != "svg") return "root is not <svg>";
      root_seen = true;
    } else if (stack.empty()) {
      return "content after the root element";
    }
    if (tag.back() != '/') stack.push_back(name);
  }
  if (!root_seen) return "no <svg>";
  if (!stack.empty()) return "unclosed <" + stack.back() + ">";
  return "";
}

// The data-series names of a chart, in order.
std::vector<std::string> series_of(const std::string& svg) {
  std::vector<std::string> out;
  const std::string key = "class=\"series\" data-series=\"";
  for (std::size_t i = 0; (i = svg.find(key, i)) != std::string::npos;) {
    i += key.size();
    out.push_back(svg.substr(i, svg.find('"', i) - i));
  }
  return out;
}

#ifdef IBRRT_CLI

// Markdown table rows that follow a heading containing `heading`, split into cells.
std::vector<std::vector<std::string>> table_after(const std::string& md,
                                                  const std::string& heading) {
  std::vector<std::vector<std::string>> rows;
  const std::size_t h = md.find(heading);
  if (h == std::string::npos) return rows;
  std::stringstream ss(md.substr(h));
  std::string line;
  bool in_table = false;
  while (std::getline(ss, line)) {
    if (line.rfind("|", 0) != 0) {
      if (in_table) break;
      continue;
    }
    in_table = true;
    if (line.rfind("|--", 0) == 0 || line.rfind("|---", 0) == 0) continue;
    std::vector<std::string> cells;
    for (std::string c : split(line.substr(1), '|')) {
      while (!c.empty() && c.front() == ' ') c.erase(c.begin());
      while (!c.empty() && c.back() == ' ') c.pop_back();
      cells.push_back(c);
    }
    rows.push_back(cells);
  }
  return rows;  // the header row first
}

struct TinyBench {
  CliRun run;
  Json json;
  std::string csv, md;
  fs::path dir;
};

// 2 seeds x 4 planners on builtin:cluttered-a, 12000 nodes: every optimal planner reaches
// (1 + 0.2) c*, some runs reach 1.1 and some do not; BiRRT finds no path: every Fail and n/a
// path of the report is exercised.
const TinyBench& tiny_bench() {
  static const TinyBench b = [] {
    TinyBench t;
    t.dir = temp_dir() / "tiny";
    fs::create_directories(t.dir);
    const std::string d = t.dir.string();
    t.run = run_cli(
        "bench builtin:cluttered-a --seeds 2 --nodes 12000 --eps 0.1,0.2 --jobs 2 --quiet"
        " --csv '" +
        d + "/r.csv' --json '" + d + "/r.json' --markdown '" + d + "/r.md' --trace-csv '" + d +
        "/t.csv' --plots '" + d + "/p-'");
    std::string err;
    if (t.run.code == 0) (void)parse_json(read_file(t.dir / "r.json"), t.json, err);
    t.csv = read_file(t.dir / "r.csv");
    t.md = read_file(t.dir / "r.md");
    return t;
  }();
  return b;
}
#endif

}  // namespace

TEST_CASE("quantile and box_stats: linear interpolation between order statistics") {
  CHECK(quantile({4, 1, 3, 2}, 0.5) == doctest::Approx(2.5));
  CHECK(quantile({1, 2, 3, 4, 5}, 0.25) == doctest::Approx(2));
  CHECK(quantile({7}, 0.9) == 7);
  CHECK(std::isnan(quantile({}, 0.5)));
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(std::isinf(quantile({1, inf, inf}, 0.5)));  // most runs without a value: no median
  const BoxStats b = box_stats({5, 1, 4, 2, 3, inf, std::nan("")});
  CHECK(b.count == 5);
  CHECK(b.min == 1);
  CHECK(b.max == 5);
  CHECK(b.median == 3);
  CHECK(b.q1 == 2);
  CHECK(b.q3 == 4);
}

TEST_CASE("trace_iterations: 1, 2, 3, ... strictly increasing, log-spaced, within the last") {
  const auto t = trace_iterations(1'000'000, 4);
  REQUIRE(t.size() > 4);
  CHECK(t[0] == 1);
  CHECK(t[1] == 2);
  for (std::size_t i = 1; i < t.size(); ++i) CHECK(t[i] > t[i - 1]);
  CHECK(t.back() <= 1'000'000);
  CHECK(t.size() < 100);  // about 4 per doubling
  // Every power of two is a trace point (the Figure 10 table samples them).
  for (std::int64_t p = 1; p <= 1'000'000; p *= 2) {
    CHECK(std::find(t.begin(), t.end(), p) != t.end());
  }
}

TEST_CASE("summarize and time_ratio on synthetic runs") {
  std::vector<RunRecord> runs;
  for (int k = 0; k < 4; ++k) {
    RunRecord r;
    r.scene = "s";
    r.planner = k < 2 ? "ib-rrt-star" : "rrt-star";
    r.first_iteration = 10 * (k + 1);
    r.first_time_s = 0.1;
    r.first_cost = 120;
    r.first_nodes = 10;
    r.elapsed_s = 1;
    r.iterations = 1000;
    TargetHit h;
    if (k != 1) {
      h.iteration = 100 * (k + 1);
      h.time_s = 0.1 + 0.5 * (k + 1);
      h.cost = 100;
      h.rate = 20 / (0.5 * (k + 1));
    }
    r.targets.push_back(h);
    for (std::int64_t i : {1, 2, 4}) {
      TracePoint p;
      p.iteration = i;
      p.time_s = static_cast<double>(i) * (k < 2 ? 2.0 : 1.0);
      r.trace.push_back(p);
    }
    runs.push_back(r);
  }
  const BenchSummary ib = summarize(runs, "s", "ib-rrt-star", 0);
  CHECK(ib.runs == 2);
  CHECK(ib.fail == 1);
  CHECK(ib.i_min == 100);
  CHECK(ib.i_max == 100);
  CHECK(ib.first_i_med == doctest::Approx(15));
  const BenchSummary rrt = summarize(runs, "s", "rrt-star", 0);
  CHECK(rrt.fail == 0);
  CHECK(rrt.i_avg == doctest::Approx(350));
  CHECK(rrt.t_min == doctest::Approx(1.6));
  const TimeRatio tr = time_ratio(runs, "s", "ib-rrt-star", "rrt-star");
  REQUIRE(tr.iteration.size() == 3);
  for (double v : tr.ratio) CHECK(v == doctest::Approx(2.0));
}

TEST_CASE("render_line_plot and render_box_plot: well-formed, one group per series") {
  LinePlot p;
  p.title = "t <&>";
  p.log_x = true;
  for (int s = 0; s < 3; ++s) {
    PlotSeries se;
    se.name = "s" + std::to_string(s);
    for (int i = 1; i <= 100; i *= 2) {
      se.x.push_back(i);
      se.y.push_back(100.0 / i + s);
      se.lo.push_back(90.0 / i + s);
      se.hi.push_back(i == 1 ? std::numeric_limits<double>::infinity() : 110.0 / i + s);
    }
    se.y[2] = std::nan("");  // a gap
    p.series.push_back(se);
  }
  p.references.push_back({"c*", 1.5});
  const std::string svg = render_line_plot(p);
  CHECK(xml_problem(svg) == "");
  CHECK(series_of(svg) == std::vector<std::string>{"s0", "s1", "s2"});
  CHECK(svg.find("NaN") == std::string::npos);
  CHECK(svg.find("nan") == std::string::npos);
  CHECK(svg.find("inf") == std::string::npos);

  BoxPlot b;
  b.title = "rates";
  b.log_y = true;
  b.series = {"a", "b"};
  b.groups.push_back({"g1", {box_stats({1, 2, 3}), box_stats({10, 20})}});
  b.groups.push_back({"g2", {box_stats({}), box_stats({5})}});
  const std::string box = render_box_plot(b);
  CHECK(xml_problem(box) == "");
  CHECK(series_of(box) == std::vector<std::string>{"a", "b"});
}

#ifdef IBRRT_CLI

TEST_CASE("bench: a tiny run's JSON holds every run with consistent events") {
  const TinyBench& b = tiny_bench();
  INFO("stderr: " << b.run.err);
  REQUIRE(b.run.code == 0);
  REQUIRE(b.json.is_object());
  CHECK(field(b.json, "nodes").get<double>() == 12000);
  REQUIRE(field(b.json, "eps").size() == 2);
  const Json& runs = field(b.json, "runs");
  REQUIRE(runs.size() == 8);  // 4 planners x 2 seeds
  std::map<std::string, int> per_planner;
  for (const Json& r : runs) {
    const std::string planner = field(r, "planner").get<std::string>();
    ++per_planner[planner];
    INFO(planner << " seed " << field(r, "seed").get<double>());
    CHECK(field(r, "scene").get<std::string>() == "builtin:cluttered-a");
    CHECK(field(r, "optimum").get<double>() == doctest::Approx(92.4647));
    CHECK(field(r, "nodes").get<double>() <= 12000);
    CHECK(field(r, "storage_bytes").get<double>() ==
          static_cast<double>(PlannerBase<2>::bytes_required([] {
            Params p;
            p.max_nodes = 12000;
            return p;
          }())));
    const double first_it = field(r, "first_iteration").get<double>();
    const double first_t = field(r, "first_time_s").get<double>();
    const double first_cost = field(r, "first_cost").get<double>();
    const std::string stop = field(r, "stop_reason").get<std::string>();
    const Json& targets = field(r, "targets");
    REQUIRE(targets.size() == 2);
    double previous_iteration = 0;
    for (std::size_t k = 0; k < 2; ++k) {
      const Json& h = targets[k];
      const double it = field(h, "iteration").get<double>();
      if (it < 0) continue;
      const double eps = k == 0 ? 0.1 : 0.2;
      CHECK(first_it >= 0);
      CHECK(it >= first_it);  // reached no earlier than the first solution
      CHECK(field(h, "time_s").get<double>() >= first_t);
      CHECK(field(h, "cost").get<double>() <= (1 + eps) * 92.4647 + 1e-9);
      CHECK(field(h, "cost").get<double>() <= first_cost + 1e-9);
      Params p;
      p.max_nodes = static_cast<std::int32_t>(field(h, "nodes").get<double>());
      CHECK(field(h, "memory_bytes").get<double>() ==
            static_cast<double>(PlannerBase<2>::bytes_required(p)));
      const double dt = field(h, "time_s").get<double>() - first_t;
      if (dt > 0) {
        CHECK(field(h, "rate").get<double>() ==
              doctest::Approx((first_cost - field(h, "cost").get<double>()) / dt));
      }
      if (k == 0) previous_iteration = it;
      if (k == 1 && previous_iteration > 0) CHECK(it <= previous_iteration);  // looser: sooner
    }
    if (planner == "birrt") {
      CHECK((stop == "first_solution" || stop == "nodes"));
      CHECK(field(targets[0], "iteration").get<double>() < 0);
    } else {
      CHECK((stop == "target" || stop == "nodes"));
      if (stop == "target")
        CHECK(field(targets[0], "iteration").get<double>() == field(r, "iterations").get<double>());
    }
    // The trace: strictly increasing iterations, non-decreasing time, and (optimal planners)
    // a cost that never rises once there is one.
    const Json& trace = field(r, "trace");
    const auto& ti = field(trace, "iteration");
    const auto& tt = field(trace, "time_s");
    const auto& tc = field(trace, "cost");
    REQUIRE(ti.size() == tt.size());
    REQUIRE(ti.size() == tc.size());
    REQUIRE(!ti.empty());
    CHECK(ti.back().get<double>() == field(r, "iterations").get<double>());
    for (std::size_t i = 1; i < ti.size(); ++i) {
      CHECK(ti[i].get<double>() > ti[i - 1].get<double>());
      CHECK(tt[i].get<double>() >= tt[i - 1].get<double>());
      if (planner != "birrt" && tc[i - 1].get<double>() > 0)
        CHECK(tc[i].get<double>() <= tc[i - 1].get<double>() + 1e-9);
    }
    const Json& work = field(r, "work");
    const double roots = planner == "rrt-star" ? 1 : 2;
    CHECK(field(work, "inserted").get<double>() + roots == field(r, "nodes").get<double>());
    CHECK(field(work, "inserted_goal_tree").get<double>() <= field(work, "inserted").get<double>());
    if (planner == "rrt-star") CHECK(field(work, "inserted_goal_tree").get<double>() == 0);
    if (planner == "birrt") CHECK(field(work, "rewired").get<double>() == 0);
  }
  CHECK(per_planner.size() == 4);
  for (const auto& [name, n] : per_planner) CHECK(n == 2);
}

TEST_CASE("bench: the CSV has a header, one row per run, and agrees with the JSON") {
  const TinyBench& b = tiny_bench();
  REQUIRE(b.run.code == 0);
  const auto lines = split(b.csv, '\n');
  REQUIRE(lines.size() >= 9);
  const auto header = split(lines[0], ',');
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
  for (const char* name : {"scene",
                           "planner",
                           "seed",
                           "status",
                           "stop_reason",
                           "iterations",
                           "nodes",
                           "elapsed_s",
                           "first_iteration",
                           "first_time_s",
                           "first_cost",
                           "final_cost",
                           "optimum",
                           "storage_bytes",
                           "reach_iteration_0.1",
                           "reach_time_s_0.1",
                           "reach_nodes_0.1",
                           "reach_cost_0.1",
                           "memory_bytes_0.1",
                           "rate_0.1",
                           "reach_iteration_0.2",
                           "rewired",
                           "inserted",
                           "inserted_goal_tree",
                           "motion_checks",
                           "near_entries"}) {
    CHECK_MESSAGE(col.count(name) == 1, name);
  }
  const auto& runs = field(b.json, "runs");
  int rows = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    const auto cells = split(lines[i], ',');
    REQUIRE(cells.size() == header.size());
    const Json& r = runs[static_cast<std::size_t>(rows)];
    CHECK(cells[col["planner"]] == field(r, "planner").get<std::string>());
    CHECK(std::stod(cells[col["iterations"]]) == field(r, "iterations").get<double>());
    CHECK(std::stod(cells[col["reach_iteration_0.1"]]) ==
          field(field(r, "targets")[0], "iteration").get<double>());
    ++rows;
  }
  CHECK(rows == 8);
  const auto trace = split(read_file(b.dir / "t.csv"), '\n');
  CHECK(trace[0] == "scene,planner,seed,iteration,time_s,cost,nodes");
  CHECK(trace.size() > 8 * 5);
}

TEST_CASE("bench: the Markdown tables agree with the runs (Fail counts, BiRRT n/a)") {
  const TinyBench& b = tiny_bench();
  REQUIRE(b.run.code == 0);
  CHECK(b.run.out == b.md);  // the table is printed and written
  const auto& runs = field(b.json, "runs");
  for (std::size_t k = 0; k < 2; ++k) {
    const std::string heading = std::string("cost <= (1 + ") + (k == 0 ? "0.1" : "0.2") + ") c*";
    const auto rows = table_after(b.md, "Table 1: iterations i and time t (s) to " + heading);
    REQUIRE(rows.size() == 4);  // header + the three optimal planners (BiRRT is not in Table 1)
    const auto& h = rows[0];
    REQUIRE(h.size() >= 12);
    CHECK(h[0] == "Scene");
    CHECK(h[4] == "i_min");
    CHECK(h[11] == "Fail");
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const std::string planner = rows[i][1];
      int fail = 0, n = 0;
      double i_min = 1e300;
      for (const Json& r : runs) {
        if (field(r, "planner").get<std::string>() != planner) continue;
        ++n;
        const double it = field(field(r, "targets")[k], "iteration").get<double>();
        if (it < 0)
          ++fail;
        else
          i_min = std::min(i_min, it);
      }
      INFO(planner << " eps index " << k);
      CHECK(rows[i][3] == std::to_string(n));
      CHECK(rows[i][11] == std::to_string(fail));
      if (fail < n) {
        CHECK(std::stod(rows[i][4]) == i_min);
      } else {
        CHECK(rows[i][4] == "–");
      }
    }
  }
  const auto fig9 = table_after(b.md, "Figure 9:");
  REQUIRE(fig9.size() == 5);  // header + 4 planners
  bool saw_birrt = false;
  for (std::size_t i = 1; i < fig9.size(); ++i) {
    const std::string planner = fig9[i][1];
    int solved = 0;
    for (const Json& r : runs) {
      if (field(r, "planner").get<std::string>() == planner &&
          field(r, "first_iteration").get<double>() >= 0)
        ++solved;
    }
    INFO(planner);
    CHECK(fig9[i][3] == std::to_string(solved));
    CHECK((fig9[i][4] == "–") == (solved == 0));  // the median first-solution iteration
    if (planner != "birrt") continue;
    saw_birrt = true;
    CHECK(fig9[i][8] == "n/a");  // no optimum for BiRRT
  }
  CHECK(saw_birrt);
  const auto work = table_after(b.md, "Work per iteration");
  CHECK(work.size() == 5);
}

TEST_CASE("bench --plots: valid SVG charts, one series per planner") {
  const TinyBench& b = tiny_bench();
  REQUIRE(b.run.code == 0);
  const std::vector<std::string> optimal{"IB-RRT*", "B-RRT*", "RRT*"};
  for (const char* name : {"p-cluttered-a-cost-iterations.svg", "p-cluttered-a-cost-time.svg"}) {
    const std::string svg = read_file(b.dir / name);
    INFO(name);
    REQUIRE(!svg.empty());
    CHECK(xml_problem(svg) == "");
    CHECK(series_of(svg) == optimal);
    CHECK(svg.find("class=\"reference\"") != std::string::npos);  // c*
  }
  const std::string first = read_file(b.dir / "p-first-iterations-boxplot.svg");
  CHECK(xml_problem(first) == "");
  CHECK(series_of(first) == std::vector<std::string>{"IB-RRT*", "B-RRT*", "RRT*", "BiRRT"});
  // Targets reached: one chart per eps for the target quantities.
  for (const char* name : {"p-rate-eps0.2-boxplot.svg", "p-target-iterations-eps0.2-boxplot.svg",
                           "p-memory-eps0.2-boxplot.svg"}) {
    const std::string svg = read_file(b.dir / name);
    INFO(name);
    REQUIRE(!svg.empty());
    CHECK(xml_problem(svg) == "");
    CHECK(series_of(svg) == optimal);
  }
  // Figure 10 needs runs that do not stop at a target.
  CHECK(!fs::exists(b.dir / "p-cluttered-a-time-ratio.svg"));
  CHECK(b.md.find("Figure 10") == std::string::npos);
}

TEST_CASE("bench --no-stop: Figure 10 ratios; --from-json redraws the same report") {
  const fs::path dir = temp_dir() / "nostop";
  fs::create_directories(dir);
  const std::string d = dir.string();
  const CliRun r = run_cli(
      "bench builtin:cluttered-a --planners ib-rrt-star,rrt-star,birrt --no-stop"
      " --iterations 4100 --seeds 2 --quiet --json '" +
      d + "/r.json' --plots '" + d + "/p-'");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto rows = table_after(r.out, "Figure 10 on cluttered-a");
  REQUIRE(rows.size() == 4);  // header, i = 1024, 2048, 4096
  CHECK(rows[1][0] == "1024");
  CHECK(rows[3][0] == "4096");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    CHECK(std::stod(rows[i][1]) > 0);
    CHECK(std::stod(rows[i][2]) > 0);
  }
  const std::string ratio = read_file(dir / "p-cluttered-a-time-ratio.svg");
  CHECK(xml_problem(ratio) == "");
  CHECK(series_of(ratio) == std::vector<std::string>{"IB-RRT* / BiRRT", "IB-RRT* / RRT*"});
  // BiRRT ran on: its cost curve is drawn too.
  CHECK(series_of(read_file(dir / "p-cluttered-a-cost-iterations.svg")).size() == 3);

  const CliRun again = run_cli("bench --from-json '" + d + "/r.json' --plots '" + d + "/q-'");
  INFO(again.err);
  REQUIRE(again.code == 0);
  CHECK(again.out == r.out);
  CHECK(read_file(dir / "q-cluttered-a-time-ratio.svg") == ratio);
  CHECK(run_cli("bench --from-json '" + (dir / "missing.json").string() + "'").code == 2);
}

TEST_CASE("bench: scene directories and @lists; bad arguments exit 2") {
  const fs::path dir = temp_dir() / "scenes";
  fs::create_directories(dir);
  const std::string scene =
      "ibrrt-scene 1\n# optimum 20\ndim 2\nbounds 0 0 20 20\nstart 0.5 10\ngoal 19.5 10\n"
      "box 10 5 2 10\n";
  std::ofstream(dir / "b.scene") << scene;
  std::ofstream(dir / "a.scene") << scene;
  std::ofstream(dir / "list.txt") << "# the list\nb.scene\n\na.scene  # comment\n";
  const CliRun from_dir =
      run_cli("bench '" + dir.string() + "' --planners rrt-star --seeds 1 --nodes 3000 --quiet");
  INFO(from_dir.err);
  REQUIRE(from_dir.code == 0);
  const auto rows = table_after(from_dir.out, "Table 1");
  REQUIRE(rows.size() == 3);
  CHECK(rows[1][0] == "a");  // sorted
  CHECK(rows[2][0] == "b");
  const CliRun from_list = run_cli("bench '@" + (dir / "list.txt").string() +
                                   "' --planners rrt-star --seeds 1 --nodes 3000 --quiet");
  REQUIRE(from_list.code == 0);
  const auto rows2 = table_after(from_list.out, "Table 1");
  REQUIRE(rows2.size() == 3);
  CHECK(rows2[1][0] == "b");  // list order
  CHECK(rows2[2][0] == "a");

  CHECK(run_cli("bench --planners rrt --seeds 1").code == 2);
  CHECK(run_cli("bench --seeds 0").code == 2);
  CHECK(run_cli("bench --nodes 1").code == 2);
  // The shared suite options (args/suite.hpp): each eps > 0, at least one, errors as
  // `ibrrt: WHAT`.
  const CliRun eps0 = run_cli("bench --eps 0.01,0 --seeds 1");
  CHECK(eps0.code == 2);
  CHECK(eps0.err.find("ibrrt: --eps values must be > 0") != std::string::npos);
  CHECK(run_cli("bench --eps , --seeds 1").code == 2);
  CHECK(run_cli("bench --first-seed -1 --seeds 1").code == 2);
  CHECK(run_cli("bench --bogus").code == 2);
  const CliRun missing = run_cli("bench nowhere.scene --seeds 1");
  CHECK(missing.code == 2);
  CHECK(missing.err.find("nowhere.scene") != std::string::npos);
  CHECK(run_cli("bench --help").code == 0);
}

TEST_CASE("bench --extend-other: IB-RRT*'s starved tree follows the samples") {
  // The worst bugtrap run of tests/test_regression_scenes.cpp: 13,019 iterations to the first
  // path without the rule, 3,688 with it (tuned flags otherwise).
  const fs::path dir = temp_dir() / "extend_other";
  fs::create_directories(dir);
  const std::string scene = (dir / "bugtrap.scene").string();
  REQUIRE(run_cli("generate bugtrap --seed 2 --out '" + scene + "'").code == 0);
  std::int64_t first[2] = {0, 0};
  for (int on = 0; on < 2; ++on) {
    const std::string json = (dir / (on ? "on.json" : "off.json")).string();
    const CliRun r = run_cli("bench '" + scene +
                             "' --planners ib-rrt-star --first-seed 2 --seeds 1 --nodes 20000 "
                             "--iterations 20000 --quiet --sampling informed --prune on "
                             "--path-bias 0.5 --path-bias-radius 0.5 --budget-policy recycle "
                             "--extend-other " +
                             (on ? "on" : "off") + " --json '" + json + "'");
    INFO(r.err);
    REQUIRE(r.code == 0);
    Json v;
    std::string err;
    REQUIRE(parse_json(read_file(json), v, err));
    const Json& runs = field(v, "runs");
    REQUIRE(runs.size() == 1);
    first[on] = static_cast<std::int64_t>(field(runs[0], "first_iteration").get<double>());
  }
  CHECK(first[0] == 13019);
  CHECK(first[1] == 3688);
  CHECK(run_cli("bench --extend-other maybe").code == 2);
}

TEST_CASE("bench --nodes-3d: the 3D scenes get their own node cap") {
  const fs::path dir = temp_dir() / "nodes3d";
  fs::create_directories(dir);
  // An optimum below the straight line: no run reaches it, every run ends at its node cap.
  std::ofstream(dir / "a2.scene") << "ibrrt-scene 1\n# optimum 1\ndim 2\nbounds 0 0 20 20\n"
                                     "start 0.5 10\ngoal 19.5 10\nbox 10 5 2 10\n";
  std::ofstream(dir / "b3.scene") << "ibrrt-scene 1\n# optimum 1\ndim 3\nbounds 0 0 0 20 20 20\n"
                                     "start 0.5 10 10\ngoal 19.5 10 10\nbox 10 5 5 2 10 10\n";
  const std::string cmd = "bench '" + dir.string() +
                          "' --planners rrt-star --seeds 1 --nodes 3000 --nodes-3d 500 --eps 0.001 "
                          "--quiet --json '" +
                          (dir / "r.json").string() + "'";
  const CliRun r = run_cli(cmd);
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("Node cap 3000 in 2D and 500 in 3D") != std::string::npos);
  Json v;
  std::string err;
  REQUIRE(parse_json(read_file(dir / "r.json"), v, err));
  CHECK(field(v, "nodes_3d").get<double>() == 500);
  const Json& runs = field(v, "runs");
  REQUIRE(runs.size() == 2);
  for (const Json& x : runs) {
    const bool three = field(x, "dim").get<double>() == 3;
    INFO(field(x, "scene").get<std::string>());
    CHECK(field(x, "stop_reason").get<std::string>() == "nodes");
    CHECK(field(x, "nodes").get<double>() == (three ? 500 : 3000));
  }
  CHECK(run_cli("bench --nodes-3d 1").code == 2);
}

TEST_CASE("bench --movingai: cost / c* distribution per planner over sampled queries") {
  const fs::path data = fs::path(IBRRT_DATA_DIR) / "benchmarks" / "movingai";
  REQUIRE(fs::exists(data / "maps" / "arena.map"));  // data/benchmarks/ is part of the repository
  const CliRun r =
      run_cli("bench --movingai '" + (data / "maps" / "arena.map").string() + "' '" +
              (data / "scen" / "arena.map.scen").string() +
              "' --queries 3 --iterations 3000 --seeds 1 --planners ib-rrt-star,rrt-star"
              " --quiet --json '" +
              (temp_dir() / "m.json").string() + "'");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto rows = table_after(r.out, "MovingAI");
  REQUIRE(rows.size() == 3);
  CHECK(rows[1][0] == "arena");
  CHECK(rows[1][2] == "3");  // runs: 3 queries x 1 seed
  Json v;
  std::string err;
  REQUIRE(parse_json(read_file(temp_dir() / "m.json"), v, err));
  std::set<std::string> scenes;
  for (const Json& run_v : field(v, "runs")) {
    scenes.insert(field(run_v, "scene").get<std::string>());
    CHECK(field(run_v, "iterations").get<double>() ==
          3000);  // a fixed budget: no stop at the target
    CHECK(field(run_v, "optimum").get<double>() > 0);
    if (field(run_v, "final_cost").get<double>() > 0) {
      CHECK(field(run_v, "final_cost").get<double>() >=
            field(run_v, "optimum").get<double>() * (1 - 1e-5));
    }
  }
  CHECK(scenes.size() == 3);
}

TEST_CASE("snapshot: captioned SVG pictures at the chosen iterations") {
  const std::string prefix = (temp_dir() / "snap").string();
  const CliRun r =
      run_cli("snapshot builtin:cluttered-a --planner ib-rrt-star --seed 2 --at 4000,500 --out '" +
              prefix + "'");
  INFO(r.err);
  REQUIRE(r.code == 0);
  for (const char* at : {"500", "4000"}) {
    const std::string svg = read_file(prefix + "-" + at + ".svg");
    INFO(at);
    REQUIRE(!svg.empty());
    CHECK(xml_problem(svg) == "");
    CHECK(svg.find(std::string("i=") + at + ",") != std::string::npos);
    CHECK(svg.find("t=") != std::string::npos);
  }
  CHECK(read_file(prefix + "-4000.svg").find("C=") != std::string::npos);  // solved by then
  const std::string prefix3 = (temp_dir() / "snap3").string();
  const CliRun r3 =
      run_cli("snapshot builtin:barriers-3d --planner birrt --at 300 --out '" + prefix3 + "'");
  REQUIRE(r3.code == 0);
  const std::string svg3 = read_file(prefix3 + "-300.svg");
  CHECK(xml_problem(svg3) == "");
  CHECK(svg3.find("side view") != std::string::npos);  // 3D: two orthographic views
  CHECK(run_cli("snapshot").code == 2);
  CHECK(run_cli("snapshot builtin:cluttered-a --planner nope").code == 2);
}

#endif
