// The `ibrrt` binary end to end: exit codes 0 / 1 / 2, the JSON report's fields and meaning,
// the one-line error messages, and the SVG output. Runs the built tool (IBRRT_CLI).
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "report/json.hpp"

#ifdef IBRRT_CLI

using namespace ibrrt::host;
namespace fs = std::filesystem;

namespace {

const fs::path& temp_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("ibrrt_test_cli_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path p = temp_dir() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

struct Run {
  int code = -1;
  std::string out, err;
};

// Runs `ibrrt ARGS` (ARGS are passed through the shell as written).
Run run(const std::string& args) {
  const fs::path out = temp_dir() / "stdout.txt", err = temp_dir() / "stderr.txt";
  const std::string cmd = std::string("'") + IBRRT_CLI + "' " + args + " >'" + out.string() +
                          "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  Run r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

JsonValue parse_report(const Run& r) {
  JsonValue v;
  std::string err;
  REQUIRE_MESSAGE(parse_json(r.out, v, err), err, "\n", r.out);
  REQUIRE(v.type == JsonValue::Type::object);
  return v;
}

const JsonValue& field(const JsonValue& v, const char* name) {
  const JsonValue* f = v.find(name);
  REQUIRE_MESSAGE(f != nullptr, "missing field ", name);
  return *f;
}

double path_length(const JsonValue& path) {
  double len = 0;
  for (std::size_t i = 1; i < path.items.size(); ++i) {
    double d2 = 0;
    for (std::size_t k = 0; k < path.items[i].items.size(); ++k) {
      const double d = path.items[i].items[k].number - path.items[i - 1].items[k].number;
      d2 += d * d;
    }
    len += std::sqrt(d2);
  }
  return len;
}

// A single line on stderr, starting with prefix and containing word.
void expect_message(const Run& r, const std::string& prefix, const std::string& word) {
  INFO("stderr: " << r.err);
  CHECK(r.code == 2);
  CHECK(r.err.rfind(prefix, 0) == 0);
  CHECK(r.err.find(word) != std::string::npos);
  CHECK(!r.err.empty());
  CHECK(r.err.find('\n') == r.err.size() - 1);
}

}  // namespace

TEST_CASE("plan builtin:cluttered-a --json: a path from start to goal, no shorter than optimal") {
  const Run r = run("plan builtin:cluttered-a --json --iterations 20000 --seed 1");
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  const JsonValue v = parse_report(r);
  for (const char* name :
       {"status", "planner", "seed", "iterations", "nodes", "first_solution_iteration",
        "first_solution_cost", "cost", "path", "elapsed_s", "storage_bytes", "scene", "dim",
        "bytes_per_node", "iterations_per_second"}) {
    CHECK_MESSAGE(v.find(name) != nullptr, name);
  }
  CHECK(field(v, "status").string == "solved");
  CHECK(field(v, "planner").string == "ib-rrt-star");
  CHECK(field(v, "scene").string == "builtin:cluttered-a");
  CHECK(field(v, "dim").number == 2);
  CHECK(field(v, "seed").number == 1);
  CHECK(field(v, "iterations").number == 20000);
  CHECK(field(v, "nodes").number >= 2);
  CHECK(field(v, "first_solution_iteration").number >= 0);
  CHECK(field(v, "first_solution_iteration").number < 20000);
  CHECK(field(v, "storage_bytes").number > 0);
  CHECK(field(v, "bytes_per_node").number > 0);
  CHECK(field(v, "elapsed_s").number >= 0);
  CHECK(field(v, "iterations_per_second").number > 0);

  const double cost = field(v, "cost").number;
  CHECK(cost >= 92.4647 - 1e-3);
  CHECK(cost <= field(v, "first_solution_cost").number + 1e-3);  // anytime: never worse
  const JsonValue& path = field(v, "path");
  REQUIRE(path.items.size() >= 2);
  CHECK(path_length(path) == doctest::Approx(cost).epsilon(1e-9));
  const JsonValue& first = path.items.front();
  const JsonValue& last = path.items.back();
  REQUIRE(first.items.size() == 2);
  CHECK(first.items[0].number == doctest::Approx(-15));
  CHECK(first.items[1].number == doctest::Approx(-60));
  CHECK(last.items[0].number == doctest::Approx(25));
  CHECK(last.items[1].number == doctest::Approx(-75));
}

TEST_CASE("every planner runs, in 2D and 3D") {
  for (const char* planner : {"rrt-star", "b-rrt-star", "ib-rrt-star", "birrt"}) {
    for (const char* scene : {"builtin:cluttered-a", "builtin:barriers-3d"}) {
      const Run r = run(std::string("plan ") + scene + " --json --iterations " +
                        (std::string(scene).find("3d") != std::string::npos ? "200" : "500") +
                        " --planner " + planner);
      INFO(planner << " " << scene << " stderr: " << r.err);
      CHECK((r.code == 0 || r.code == 1));
      const JsonValue v = parse_report(r);
      CHECK(field(v, "planner").string == planner);
      const std::string status = field(v, "status").string;
      if (r.code == 0) {
        CHECK(status == "solved");
      } else {
        CHECK((status == "no_solution_yet" || status == "node_budget_reached"));
      }
      if (r.code == 0) {
        const JsonValue& path = field(v, "path");
        REQUIRE(!path.items.empty());
        CHECK(path.items[0].items.size() == field(v, "dim").number);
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
  const Run r = run("plan '" + scene + "' --json --iterations 2000");
  INFO("stderr: " << r.err);
  CHECK(r.code == 1);
  const JsonValue v = parse_report(r);
  CHECK(field(v, "status").string != "solved");
  CHECK(field(v, "path").items.empty());
  CHECK(field(v, "cost").type == JsonValue::Type::null);
  CHECK(field(v, "first_solution_iteration").type == JsonValue::Type::null);

  // A node budget smaller than the iterations ends the run too.
  const Run small = run("plan '" + scene + "' --json --iterations 2000 --nodes 50");
  CHECK(small.code == 1);
  const JsonValue w = parse_report(small);
  CHECK(field(w, "nodes").number <= 50);
  CHECK(field(w, "status").string == "node_budget_reached");
}

TEST_CASE("the stopping rules: cost, time") {
  // A target that the first solution does not meet: 5% above the optimum of 2D-Cluttered (A)
  // (92.4647), where seed 1's first path costs 117.7. The run must go on improving, stop by
  // the cost rule, and report a cost that meets it.
  const double target = 1.05 * 92.4647;
  const Run by_cost =
      run("plan builtin:cluttered-a --json --seed 1 --iterations 1000000 "
          "--nodes 100000 --until-cost " +
          std::to_string(target));
  INFO("stderr: " << by_cost.err);
  REQUIRE(by_cost.code == 0);
  const JsonValue c = parse_report(by_cost);
  CHECK(field(c, "stop_reason").string == "cost");
  CHECK(field(c, "first_solution_cost").number > target);
  CHECK(field(c, "iterations").number > field(c, "first_solution_iteration").number);
  CHECK(field(c, "iterations").number < 1000000);
  CHECK(field(c, "tree_cost").number <= target);
  CHECK(field(c, "cost").number <= target * (1 + 1e-6));  // the float path, summed in double
  CHECK(field(c, "cost").number >= 92.4647 - 1e-3);

  // The time rule, without asserting how fast anything runs: an iteration limit no machine
  // reaches in the time given, recycling (so the node budget never ends the run) and no cost
  // target, so only the clock can stop it. The deadline is a lower bound on the run's time.
  const Run by_time =
      run("plan builtin:cluttered-a --json --iterations 100000000 --time-ms 500 "
          "--nodes 100000 --budget-policy recycle");
  INFO("stderr: " << by_time.err);
  CHECK((by_time.code == 0 || by_time.code == 1));
  const JsonValue t = parse_report(by_time);
  CHECK(field(t, "stop_reason").string == "time");
  CHECK(field(t, "iterations").number < 100000000);
  CHECK(field(t, "elapsed_s").number >= 0.5);

  // And the other two rules name themselves: the iteration limit, and a full budget under the
  // paper's stop policy.
  const Run by_iterations = run("plan builtin:cluttered-a --json --iterations 1500");
  const JsonValue i = parse_report(by_iterations);
  CHECK(field(i, "stop_reason").string == "iterations");
  CHECK(field(i, "iterations").number == 1500);
  const Run by_nodes =
      run("plan builtin:cluttered-a --json --iterations 100000 --nodes 300 --budget-policy stop");
  const JsonValue n = parse_report(by_nodes);
  CHECK(field(n, "stop_reason").string == "nodes");
  CHECK(field(n, "nodes").number == 300);
  CHECK(field(n, "iterations").number < 100000);
}

TEST_CASE("human summary and help") {
  const Run r = run("plan builtin:cluttered-a --iterations 2000");
  CHECK((r.code == 0 || r.code == 1));
  CHECK(r.out.find("ib-rrt-star") != std::string::npos);
  CHECK(r.out.find("iterations 2000") != std::string::npos);
  CHECK(r.out.find("storage") != std::string::npos);

  const Run help = run("--help");
  CHECK(help.code == 0);
  CHECK(help.out.find("plan") != std::string::npos);
  const Run plan_help = run("plan --help");
  CHECK(plan_help.code == 0);
  CHECK(plan_help.out.find("--until-cost") != std::string::npos);
  CHECK(plan_help.out.find("builtin:cluttered-a") != std::string::npos);
}

TEST_CASE("bad arguments: exit 2 and one line 'ibrrt: ...'") {
  expect_message(run("plan builtin:cluttered-a --bogus"), "ibrrt: ", "--bogus");
  expect_message(run("plan builtin:cluttered-a --seed"), "ibrrt: ", "needs a value");
  expect_message(run("plan builtin:cluttered-a --seed abc"), "ibrrt: ", "'abc'");
  expect_message(run("plan builtin:cluttered-a --iterations -5"), "ibrrt: ", "--iterations");
  expect_message(run("plan builtin:cluttered-a --iterations 10x"), "ibrrt: ", "10x");
  expect_message(run("plan builtin:cluttered-a --nodes 1"), "ibrrt: ", "--nodes");
  expect_message(run("plan builtin:cluttered-a --time-ms nan"), "ibrrt: ", "--time-ms");
  expect_message(run("plan builtin:cluttered-a --planner rrt"), "ibrrt: ", "unknown planner");
  expect_message(run("plan"), "ibrrt: ", "SCENE");
  expect_message(run("plan a.scene b.scene"), "ibrrt: ", "unexpected argument");
  expect_message(run("frobnicate"), "ibrrt: ", "unknown command");
  expect_message(run(""), "ibrrt: ", "missing command");
}

TEST_CASE("bad scenes: exit 2 and one line 'FILE:LINE: ...'") {
  const std::string bad = write_temp("bad.scene",
                                     "ibrrt-scene 1\ndim 2\nbounds 0 0 10 10\nstart 1 1\n"
                                     "goal 8 8\nbox 5 5 -1 1\n");
  expect_message(run("plan '" + bad + "'"), bad + ":6: ", "positive");

  const std::string blocked = write_temp("blocked.scene",
                                         "ibrrt-scene 1\ndim 2\nbounds 0 0 10 10\nstart 1 1\n"
                                         "goal 8 8\nbox 1 1 1 1\n");
  expect_message(run("plan '" + blocked + "'"), blocked + ":4: ", "collision");

  const std::string missing = (temp_dir() / "no-such.scene").string();
  expect_message(run("plan '" + missing + "'"), missing + ":", "cannot open");
  expect_message(run("plan builtin:nope"), "builtin:nope:", "unknown builtin");
}

TEST_CASE("--svg writes a picture of the scene, trees and path") {
  const fs::path svg2 = temp_dir() / "a.svg";
  const Run r = run("plan builtin:cluttered-a --iterations 3000 --svg '" + svg2.string() + "'");
  CHECK((r.code == 0 || r.code == 1));
  const std::string s = read_file(svg2);
  CHECK(s.find("<svg") != std::string::npos);
  CHECK(s.find("</svg>") != std::string::npos);
  CHECK(s.find("<rect") != std::string::npos);  // the boxes
  CHECK(s.find("<path") != std::string::npos);  // a tree

  const fs::path svg3 = temp_dir() / "b.svg";
  const Run r3 = run("plan builtin:barriers-3d --iterations 1000 --svg '" + svg3.string() + "'");
  CHECK((r3.code == 0 || r3.code == 1));
  const std::string s3 = read_file(svg3);
  CHECK(s3.find("<svg") != std::string::npos);
  CHECK(s3.find("side view") != std::string::npos);

  const fs::path svg_shapes = temp_dir() / "c.svg";
  const Run rs = run("plan builtin:shapes-2d --iterations 500 --svg '" + svg_shapes.string() + "'");
  CHECK((rs.code == 0 || rs.code == 1));
  const std::string ss = read_file(svg_shapes);
  CHECK(ss.find("<polygon") != std::string::npos);
  CHECK(ss.find("<circle") != std::string::npos);
  CHECK(ss.find("stroke-linecap=\"round\"") != std::string::npos);

  const Run unwritable = run("plan builtin:cluttered-a --iterations 10 --svg /no/such/dir/x.svg");
  expect_message(unwritable, "ibrrt: ", "cannot write");
}

TEST_CASE("clean up") { fs::remove_all(temp_dir()); }

#else
TEST_CASE("the ibrrt binary is not built" * doctest::skip()) {}
#endif
