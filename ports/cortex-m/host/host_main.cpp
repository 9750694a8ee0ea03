// ibrrt cortex-m port — ibrrt_cm_host: the firmware's jobs on the host build of lib/, and the
// checks of the firmware's output that need host code. Built by ports/cortex-m/tests.cmake.
//
//   ibrrt_cm_host [--seed N] [--iterations N] [--job 2d|3d]
//       prints the lines the firmware prints for its jobs, less the "target " ones
//   ibrrt_cm_host --check-scenes
//       the firmware's scene tables against the host tool's builtin: scenes
//   ibrrt_cm_host --compare-cli CLI_JSON FIRMWARE_OUTPUT
//       `ibrrt plan builtin:cluttered-a ... --json` against the firmware's cluttered-a job,
//       bit for bit (status, counts, cost, every path coordinate)
// Exit status 0 when the check holds, 1 when it does not, 2 on bad usage.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "job.hpp"
#include "scenes.hpp"

#ifdef IBRRT_CM_HAVE_HOST
#include "report/json.hpp"
#include "scene/scene.hpp"
#endif

namespace {

using namespace ibrrt;

constexpr std::int32_t kNodes = 4096;  // the firmware images' budget
constexpr std::int32_t kMaxObstacles = 16;

StaticWorld<2, kMaxObstacles> g_world_2d;
StaticPlanner<IbRrtStar, 2, kNodes> g_planner_2d;
StaticWorld<3, kMaxObstacles> g_world_3d;
StaticPlanner<IbRrtStar, 3, kNodes> g_planner_3d;

void console(const char* line) { std::printf("%s\n", line); }

int usage() {
  std::fprintf(stderr,
               "usage: ibrrt_cm_host [--seed N] [--iterations N] [--job 2d|3d]\n"
               "       ibrrt_cm_host --check-scenes\n"
               "       ibrrt_cm_host --compare-cli CLI_JSON FIRMWARE_OUTPUT\n");
  return 2;
}

int run_jobs(int argc, char** argv) {
  cm::JobSpec spec;
  spec.max_nodes = kNodes;
  long long iterations = 0;
  std::string only;
  for (int i = 1; i < argc; i += 2) {
    if (i + 1 >= argc) return usage();
    const std::string flag = argv[i];
    if (flag == "--seed") {
      spec.seed = std::stoull(argv[i + 1]);
    } else if (flag == "--iterations") {
      iterations = std::stoll(argv[i + 1]);
    } else if (flag == "--job") {
      only = argv[i + 1];
    } else {
      return usage();
    }
  }
  int status = 0;
  const cm::Timing none;
  if (only.empty() || only == "2d") {
    spec.iterations = iterations > 0 ? iterations : cm::kDefaultIterations2d;
    status = std::max(
        status, cm::plan_scene(cm::kClutteredA, g_world_2d, g_planner_2d, spec, none, console));
  }
  if (only.empty() || only == "3d") {
    spec.iterations = iterations > 0 ? iterations : cm::kDefaultIterations3d;
    status = std::max(
        status, cm::plan_scene(cm::kBarriers3d, g_world_3d, g_planner_3d, spec, none, console));
  }
  return status;
}

#ifdef IBRRT_CM_HAVE_HOST

bool same(double scene_value, float table_value) {
  return static_cast<float>(scene_value) == table_value;
}

// Every number of every table against the host's parsed builtin scene.
int check_scenes() {
  int bad = 0;
  auto fail = [&bad](const char* scene, const std::string& what) {
    std::printf("scene %s: %s differs from the host's builtin\n", scene, what.c_str());
    ++bad;
  };
  for (const cm::SceneTable* t : {&cm::kClutteredA, &cm::kBarriers3d}) {
    host::SceneDesc d;
    host::SceneError err;
    if (!host::load_scene(std::string("builtin:") + t->name, d, err)) {
      fail(t->name, "the scene itself (" + err.to_string() + ")");
      continue;
    }
    if (d.dim != t->dim) fail(t->name, "dim");
    for (int k = 0; k < t->dim; ++k) {
      if (!same(d.lo[k], t->lo[k]) || !same(d.hi[k], t->hi[k])) fail(t->name, "bounds");
      if (!same(d.start[k], t->start[k])) fail(t->name, "start");
      if (!same(d.goal[k], t->goal[k])) fail(t->name, "goal");
    }
    const bool sphere_robot = d.robot == host::SceneDesc::RobotKind::sphere;
    if (sphere_robot != (t->robot == RobotKind::sphere) ||
        (d.robot == host::SceneDesc::RobotKind::box) ||
        (sphere_robot && !same(d.robot_radius, t->robot_radius))) {
      fail(t->name, "robot");
    }
    if (d.obstacles.size() != static_cast<std::size_t>(t->shape_count)) {
      fail(t->name, "obstacle count");
      continue;
    }
    for (std::int32_t i = 0; i < t->shape_count; ++i) {
      const host::ShapeDesc& s = d.obstacles[static_cast<std::size_t>(i)];
      const cm::SceneShape& u = t->shapes[i];
      const std::string which =
          "obstacle " + std::to_string(i) + " (line " + std::to_string(s.line) + ")";
      const bool box = s.kind == host::ShapeDesc::Kind::box;
      const bool sphere = s.kind == host::ShapeDesc::Kind::sphere;
      if ((!box && !sphere) || box != (u.kind == ShapeKind::box)) {
        fail(t->name, which + " kind");
        continue;
      }
      for (int k = 0; k < t->dim; ++k) {
        if (!same(s.center[k], u.center[k])) fail(t->name, which + " centre");
        if (box && !same(s.size[k], u.size[k])) fail(t->name, which + " size");
      }
      if (sphere && !same(s.radius, u.radius)) fail(t->name, which + " radius");
    }
    if (bad == 0) {
      std::printf("scene %s: the firmware's table equals builtin:%s (%d obstacles)\n", t->name,
                  t->name, t->shape_count);
    }
  }
  return bad == 0 ? 0 : 1;
}

std::string read_file(const char* path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::uint32_t bits_of(double v) { return cm::float_bits(static_cast<float>(v)); }

// The firmware's cluttered-a job, parsed back from its output lines.
struct FirmwareJob {
  bool found = false;
  std::string status;
  long long iterations = -1, nodes = -1, first_solution_iteration = -2;
  std::uint32_t cost_bits = 0;
  std::vector<std::vector<std::uint32_t>> points;
};

FirmwareJob parse_firmware(const std::string& text, const std::string& scene) {
  FirmwareJob job;
  std::istringstream lines(text);
  std::string line;
  bool in_job = false;
  while (std::getline(lines, line)) {
    std::istringstream w(line);
    std::string head;
    w >> head;
    if (head == "job") {
      std::string name;
      w >> name;
      in_job = name == scene && !job.found;
      job.found = job.found || in_job;
    } else if (!in_job) {
      continue;
    } else if (head == "result") {
      std::string k;
      w >> job.status >> k >> job.iterations >> k >> job.nodes >> k >> job.first_solution_iteration;
    } else if (head == "cost") {
      std::string dec, hex;
      w >> dec >> hex;
      job.cost_bits = static_cast<std::uint32_t>(std::stoul(hex, nullptr, 16));
    } else if (head == "point") {
      std::vector<std::string> words;
      std::string s;
      while (w >> s) words.push_back(s);
      const std::size_t dim = (words.size() - 1) / 2;
      std::vector<std::uint32_t> p;
      for (std::size_t k = 0; k < dim; ++k) {
        p.push_back(static_cast<std::uint32_t>(std::stoul(words[1 + dim + k], nullptr, 16)));
      }
      job.points.push_back(p);
    }
  }
  return job;
}

int compare_cli(const char* json_path, const char* firmware_path) {
  host::Json cli;
  std::string err;
  if (!host::parse_json(read_file(json_path), cli, err)) {
    std::printf("compare-cli: %s: %s\n", json_path, err.c_str());
    return 1;
  }
  const FirmwareJob fw = parse_firmware(read_file(firmware_path), "cluttered-a");
  if (!fw.found) {
    std::printf("compare-cli: no cluttered-a job in %s\n", firmware_path);
    return 1;
  }
  int bad = 0;
  // JSON has no infinity: the tool writes null for "no path", and for that the firmware has inf.
  auto number = [&cli](const char* key) {
    if (cli.contains(key) && cli[key].is_null()) return std::numeric_limits<double>::infinity();
    return host::json_number(cli, key, -1.0);
  };
  auto check = [&bad](bool ok, const std::string& what) {
    if (!ok) {
      std::printf("compare-cli: %s differs\n", what.c_str());
      ++bad;
    }
  };
  check(cli.contains("status") && host::json_string(cli, "status") == fw.status, "status");
  check(static_cast<long long>(number("iterations")) == fw.iterations, "iterations");
  check(static_cast<long long>(number("nodes")) == fw.nodes, "nodes");
  const double first = number("first_solution_iteration");
  check((std::isinf(first) ? -1LL : static_cast<long long>(first)) == fw.first_solution_iteration,
        "first_solution_iteration");
  check(bits_of(number("tree_cost")) == fw.cost_bits, "cost (tree_cost)");
  const host::Json path = cli.contains("path") ? cli["path"] : host::Json::array();
  const std::size_t n = path.is_array() ? path.size() : 0;
  check(n == fw.points.size(), "path length");
  for (std::size_t i = 0; i < n && i < fw.points.size(); ++i) {
    const host::Json& p = path[i];
    bool ok = p.is_array() && p.size() == fw.points[i].size();
    for (std::size_t k = 0; ok && k < p.size(); ++k) {
      ok = p[k].is_number() && bits_of(p[k].get<double>()) == fw.points[i][k];
    }
    check(ok, "path point " + std::to_string(i));
  }
  if (bad == 0) {
    std::printf(
        "compare-cli: ibrrt plan and the firmware agree bit for bit: %s, %lld "
        "iterations, %lld nodes, %zu path points, cost bits %08x\n",
        fw.status.c_str(), fw.iterations, fw.nodes, n, fw.cost_bits);
  }
  return bad == 0 ? 0 : 1;
}

#endif  // IBRRT_CM_HAVE_HOST

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && std::strcmp(argv[1], "--check-scenes") == 0) {
#ifdef IBRRT_CM_HAVE_HOST
    return check_scenes();
#else
    std::fprintf(stderr, "ibrrt_cm_host: built without ports/host\n");
    return 2;
#endif
  }
  if (argc >= 2 && std::strcmp(argv[1], "--compare-cli") == 0) {
#ifdef IBRRT_CM_HAVE_HOST
    return argc == 4 ? compare_cli(argv[2], argv[3]) : usage();
#else
    std::fprintf(stderr, "ibrrt_cm_host: built without ports/host\n");
    return 2;
#endif
  }
  return run_jobs(argc, argv);
}
