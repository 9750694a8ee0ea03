// The `ibrrt` binary end to end: exit codes 0 / 1 / 2, the JSON report's fields and meaning,
// the one-line error messages, and the SVG output. Runs the built tool (IBRRT_CLI).
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "support/cli.hpp"

#ifdef IBRRT_CLI

using namespace ibrrt::host;
using namespace ibrrt::test;

namespace {

double path_length(const Json& path) {
  double len = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    double d2 = 0;
    for (std::size_t k = 0; k < path[i].size(); ++k) {
      const double d = path[i][k].get<double>() - path[i - 1][k].get<double>();
      d2 += d * d;
    }
    len += std::sqrt(d2);
  }
  return len;
}

// A single line on stderr, starting with prefix and containing word.
void expect_message(const CliRun& r, const std::string& prefix, const std::string& word) {
  INFO("stderr: " << r.err);
  CHECK(r.code == 2);
  CHECK(r.err.rfind(prefix, 0) == 0);
  CHECK(r.err.find(word) != std::string::npos);
  CHECK(!r.err.empty());
  CHECK(r.err.find('\n') == r.err.size() - 1);
}

}  // namespace

TEST_CASE("plan builtin:cluttered-a --json: a path from start to goal, no shorter than optimal") {
  const CliRun r = run_cli("plan builtin:cluttered-a --json --iterations 20000 --seed 1");
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  const Json v = parse_object(r.out);
  for (const char* name :
       {"status", "planner", "seed", "iterations", "nodes", "first_solution_iteration",
        "first_solution_cost", "cost", "path", "elapsed_s", "storage_bytes", "scene", "dim",
        "bytes_per_node", "iterations_per_second"}) {
    CHECK_MESSAGE(v.contains(name), name);
  }
  CHECK(field(v, "status").get<std::string>() == "solved");
  CHECK(field(v, "planner").get<std::string>() == "ib-rrt-star");
  CHECK(field(v, "scene").get<std::string>() == "builtin:cluttered-a");
  CHECK(field(v, "dim").get<double>() == 2);
  CHECK(field(v, "seed").get<double>() == 1);
  CHECK(field(v, "iterations").get<double>() == 20000);
  CHECK(field(v, "nodes").get<double>() >= 2);
  CHECK(field(v, "first_solution_iteration").get<double>() >= 0);
  CHECK(field(v, "first_solution_iteration").get<double>() < 20000);
  CHECK(field(v, "storage_bytes").get<double>() > 0);
  CHECK(field(v, "bytes_per_node").get<double>() > 0);
  CHECK(field(v, "elapsed_s").get<double>() >= 0);
  CHECK(field(v, "iterations_per_second").get<double>() > 0);

  const double cost = field(v, "cost").get<double>();
  CHECK(cost >= 92.4647 - 1e-3);
  CHECK(cost <= field(v, "first_solution_cost").get<double>() + 1e-3);  // anytime: never worse
  const Json& path = field(v, "path");
  REQUIRE(path.size() >= 2);
  CHECK(path_length(path) == doctest::Approx(cost).epsilon(1e-9));
  const Json& first = path.front();
  const Json& last = path.back();
  REQUIRE(first.size() == 2);
  CHECK(first[0].get<double>() == doctest::Approx(-15));
  CHECK(first[1].get<double>() == doctest::Approx(-60));
  CHECK(last[0].get<double>() == doctest::Approx(25));
  CHECK(last[1].get<double>() == doctest::Approx(-75));
}

TEST_CASE("every planner runs, in 2D and 3D") {
  for (const char* planner : {"rrt-star", "b-rrt-star", "ib-rrt-star", "birrt"}) {
    for (const char* scene : {"builtin:cluttered-a", "builtin:barriers-3d"}) {
      const CliRun r =
          run_cli(std::string("plan ") + scene + " --json --iterations " +
                  (std::string(scene).find("3d") != std::string::npos ? "200" : "500") +
                  " --planner " + planner);
      INFO(planner << " " << scene << " stderr: " << r.err);
      CHECK((r.code == 0 || r.code == 1));
      const Json v = parse_object(r.out);
      CHECK(field(v, "planner").get<std::string>() == planner);
      const std::string status = field(v, "status").get<std::string>();
      if (r.code == 0) {
        CHECK(status == "solved");
      } else {
        CHECK((status == "no_solution_yet" || status == "node_budget_reached"));
      }
      if (r.code == 0) {
        const Json& path = field(v, "path");
        REQUIRE(!path.empty());
        CHECK(path[0].size() == field(v, "dim").get<double>());
      }
    }
  }
}

TEST_CASE("exit 1 when the goal is enclosed") {
  const std::string scene =
      write_temp("enclosed.scene",
                 "ibrrt-scene 1\ndim 2\nbounds 0 0 10 10\nstart 1 1\n"
                 "goal 8 8\n"
                 "box 8 6.5 3 1\nbox 8 9.5 3 1\nbox 6.5 8 1 3\nbox 9.5 8 1 3\n");
  const CliRun r = run_cli("plan '" + scene + "' --json --iterations 2000");
  INFO("stderr: " << r.err);
  CHECK(r.code == 1);
  const Json v = parse_object(r.out);
  CHECK(field(v, "status").get<std::string>() != "solved");
  CHECK(field(v, "path").empty());
  CHECK(field(v, "cost").is_null());
  CHECK(field(v, "first_solution_iteration").is_null());

  // A node budget smaller than the iterations ends the run too.
  const CliRun small = run_cli("plan '" + scene + "' --json --iterations 2000 --nodes 50");
  CHECK(small.code == 1);
  const Json w = parse_object(small.out);
  CHECK(field(w, "nodes").get<double>() <= 50);
  CHECK(field(w, "status").get<std::string>() == "node_budget_reached");
}

TEST_CASE("the stopping rules: cost, time") {
  // A target that the first solution does not meet: 5% above the optimum of 2D-Cluttered (A)
  // (92.4647), where seed 1's first path costs 117.7. The run must go on improving, stop by
  // the cost rule, and report a cost that meets it.
  const double target = 1.05 * 92.4647;
  const CliRun by_cost = run_cli(
      "plan builtin:cluttered-a --json --seed 1 --iterations 1000000 "
      "--nodes 100000 --until-cost " +
      std::to_string(target));
  INFO("stderr: " << by_cost.err);
  REQUIRE(by_cost.code == 0);
  const Json c = parse_object(by_cost.out);
  CHECK(field(c, "stop_reason").get<std::string>() == "cost");
  CHECK(field(c, "first_solution_cost").get<double>() > target);
  CHECK(field(c, "iterations").get<double>() > field(c, "first_solution_iteration").get<double>());
  CHECK(field(c, "iterations").get<double>() < 1000000);
  CHECK(field(c, "tree_cost").get<double>() <= target);
  CHECK(field(c, "cost").get<double>() <= target * (1 + 1e-6));  // the float path, summed in double
  CHECK(field(c, "cost").get<double>() >= 92.4647 - 1e-3);

  // The time rule, without asserting how fast anything runs: an iteration limit no machine
  // reaches in the time given, recycling (so the node budget never ends the run) and no cost
  // target, so only the clock can stop it. The deadline is a lower bound on the run's time.
  const CliRun by_time = run_cli(
      "plan builtin:cluttered-a --json --iterations 100000000 --time-ms 500 "
      "--nodes 100000 --budget-policy recycle");
  INFO("stderr: " << by_time.err);
  CHECK((by_time.code == 0 || by_time.code == 1));
  const Json t = parse_object(by_time.out);
  CHECK(field(t, "stop_reason").get<std::string>() == "time");
  CHECK(field(t, "iterations").get<double>() < 100000000);
  CHECK(field(t, "elapsed_s").get<double>() >= 0.5);

  // And the other two rules name themselves: the iteration limit, and a full budget under the
  // paper's stop policy.
  const CliRun by_iterations = run_cli("plan builtin:cluttered-a --json --iterations 1500");
  const Json i = parse_object(by_iterations.out);
  CHECK(field(i, "stop_reason").get<std::string>() == "iterations");
  CHECK(field(i, "iterations").get<double>() == 1500);
  const CliRun by_nodes = run_cli(
      "plan builtin:cluttered-a --json --iterations 100000 --nodes 300 --budget-policy stop");
  const Json n = parse_object(by_nodes.out);
  CHECK(field(n, "stop_reason").get<std::string>() == "nodes");
  CHECK(field(n, "nodes").get<double>() == 300);
  CHECK(field(n, "iterations").get<double>() < 100000);
}

TEST_CASE("human summary and help") {
  const CliRun r = run_cli("plan builtin:cluttered-a --iterations 2000");
  CHECK((r.code == 0 || r.code == 1));
  CHECK(r.out.find("ib-rrt-star") != std::string::npos);
  CHECK(r.out.find("iterations 2000") != std::string::npos);
  CHECK(r.out.find("storage") != std::string::npos);

  const CliRun help = run_cli("--help");
  CHECK(help.code == 0);
  CHECK(help.out.find("plan") != std::string::npos);
  const CliRun plan_help = run_cli("plan --help");
  CHECK(plan_help.code == 0);
  CHECK(plan_help.out.find("--until-cost") != std::string::npos);
  CHECK(plan_help.out.find("builtin:cluttered-a") != std::string::npos);
}

TEST_CASE("bad arguments: exit 2 and one line 'ibrrt: ...'") {
  expect_message(run_cli("plan builtin:cluttered-a --bogus"), "ibrrt: ", "--bogus");
  expect_message(run_cli("plan builtin:cluttered-a --seed"), "ibrrt: ", "needs a value");
  expect_message(run_cli("plan builtin:cluttered-a --seed abc"), "ibrrt: ", "'abc'");
  expect_message(run_cli("plan builtin:cluttered-a --iterations -5"), "ibrrt: ", "--iterations");
  expect_message(run_cli("plan builtin:cluttered-a --iterations 10x"), "ibrrt: ", "10x");
  expect_message(run_cli("plan builtin:cluttered-a --nodes 1"), "ibrrt: ", "--nodes");
  expect_message(run_cli("plan builtin:cluttered-a --time-ms nan"), "ibrrt: ", "--time-ms");
  expect_message(run_cli("plan builtin:cluttered-a --planner rrt"), "ibrrt: ", "unknown planner");
  expect_message(run_cli("plan"), "ibrrt: ", "SCENE");
  expect_message(run_cli("plan a.scene b.scene"), "ibrrt: ", "unexpected argument");
  expect_message(run_cli("frobnicate"), "ibrrt: ", "unknown command");
  expect_message(run_cli(""), "ibrrt: ", "missing command");
}

TEST_CASE("bad scenes: exit 2 and one line 'FILE:LINE: ...'") {
  const std::string bad = write_temp("bad.scene",
                                     "ibrrt-scene 1\ndim 2\nbounds 0 0 10 10\nstart 1 1\n"
                                     "goal 8 8\nbox 5 5 -1 1\n");
  expect_message(run_cli("plan '" + bad + "'"), bad + ":6: ", "positive");

  const std::string blocked = write_temp("blocked.scene",
                                         "ibrrt-scene 1\ndim 2\nbounds 0 0 10 10\nstart 1 1\n"
                                         "goal 8 8\nbox 1 1 1 1\n");
  expect_message(run_cli("plan '" + blocked + "'"), blocked + ":4: ", "collision");

  const std::string missing = (temp_dir() / "no-such.scene").string();
  expect_message(run_cli("plan '" + missing + "'"), missing + ":", "cannot open");
  expect_message(run_cli("plan builtin:nope"), "builtin:nope:", "unknown builtin");
}

TEST_CASE("--svg writes a picture of the scene, trees and path") {
  const fs::path svg2 = temp_dir() / "a.svg";
  const CliRun r =
      run_cli("plan builtin:cluttered-a --iterations 3000 --svg '" + svg2.string() + "'");
  CHECK((r.code == 0 || r.code == 1));
  const std::string s = read_file(svg2);
  CHECK(s.find("<svg") != std::string::npos);
  CHECK(s.find("</svg>") != std::string::npos);
  CHECK(s.find("<rect") != std::string::npos);  // the boxes
  CHECK(s.find("<path") != std::string::npos);  // a tree

  const fs::path svg3 = temp_dir() / "b.svg";
  const CliRun r3 =
      run_cli("plan builtin:barriers-3d --iterations 1000 --svg '" + svg3.string() + "'");
  CHECK((r3.code == 0 || r3.code == 1));
  const std::string s3 = read_file(svg3);
  CHECK(s3.find("<svg") != std::string::npos);
  CHECK(s3.find("side view") != std::string::npos);

  const fs::path svg_shapes = temp_dir() / "c.svg";
  const CliRun rs =
      run_cli("plan builtin:shapes-2d --iterations 500 --svg '" + svg_shapes.string() + "'");
  CHECK((rs.code == 0 || rs.code == 1));
  const std::string ss = read_file(svg_shapes);
  CHECK(ss.find("<polygon") != std::string::npos);
  CHECK(ss.find("<circle") != std::string::npos);
  CHECK(ss.find("stroke-linecap=\"round\"") != std::string::npos);

  const CliRun unwritable =
      run_cli("plan builtin:cluttered-a --iterations 10 --svg /no/such/dir/x.svg");
  expect_message(unwritable, "ibrrt: ", "cannot write");
}

TEST_CASE("clean up") { fs::remove_all(temp_dir()); }

#else
TEST_CASE("the ibrrt binary is not built" * doctest::skip()) {}
#endif
