// `ibrrt import ...`: a third-party benchmark environment as a v1 scene on stdout (movingai.hpp).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "cli/commands.hpp"
#include "import/mbm.hpp"
#include "import/movingai.hpp"
#include "scene/scene.hpp"

namespace ibrrt::host {
namespace {

void print_usage(std::FILE* to) {
  std::fputs(
      "usage: ibrrt import FORMAT FILES... [options]   (the scene goes to stdout)\n"
      "  movingai MAP SCEN --query K [--optimum-csv FILE | --exact]\n"
      "      MovingAI grid map and scenario; K counts the query lines from 1. The optimum is\n"
      "      euclid_opt_anya from FILE, by default <SCEN "
      "dir>/../anyangle_optimal/<map>.anyangle.csv\n"
      "      when it exists; otherwise (or with --exact) the exact optimum of the scene.\n"
      "  ompl-circles OBSTACLES QUERIES --query K\n"
      "      OMPL's 2D circle world; K counts the start/goal pairs from 1.\n"
      "  ppm FILE.ppm [--no-optimum]\n"
      "      a P6 maze: black pixels are obstacles, the red pixel the start, the green the goal.\n"
      "  mbm SCENE.yaml [--start X Y Z] [--goal X Y Z]\n"
      "      a MotionBenchMaker (MoveIt collision objects) scene for a sphere robot of radius\n"
      "      0.04; the five scenes of data/benchmarks/motion_bench_maker have a documented\n"
      "      start and goal, other files need both options.\n"
      "Exit status: 0 written, 2 bad input or arguments (FILE:LINE: message on stderr).\n",
      to);
}

int usage_error(const std::string& message) {
  std::fprintf(stderr, "import: %s (see 'ibrrt import --help')\n", message.c_str());
  return 2;
}

struct Args {
  std::vector<std::string> files;
  int query = 0;
  bool have_query = false;
  std::string optimum_csv;
  bool exact = false;
  bool no_optimum = false;
  bool have_start = false, have_goal = false;
  double start[3] = {0, 0, 0}, goal[3] = {0, 0, 0};
};

// false: message set.
bool parse_args(int argc, char** argv, Args& a, std::string& message) {
  for (int i = 2; i < argc; ++i) {
    const std::string_view arg = argv[i];
    auto value = [&](std::string_view& v) {
      if (i + 1 >= argc) {
        message = std::string(arg) + " needs a value";
        return false;
      }
      v = argv[++i];
      return true;
    };
    std::string_view v;
    if (arg == "--query") {
      if (!value(v)) return false;
      const auto r = std::from_chars(v.data(), v.data() + v.size(), a.query);
      if (r.ec != std::errc() || r.ptr != v.data() + v.size() || a.query < 1) {
        message = "--query needs a whole number >= 1, not '" + std::string(v) + "'";
        return false;
      }
      a.have_query = true;
    } else if (arg == "--optimum-csv") {
      if (!value(v)) return false;
      a.optimum_csv = std::string(v);
    } else if (arg == "--exact") {
      a.exact = true;
    } else if (arg == "--no-optimum") {
      a.no_optimum = true;
    } else if (arg == "--start" || arg == "--goal") {
      double* p = arg == "--start" ? a.start : a.goal;
      for (int k = 0; k < 3; ++k) {
        if (!value(v)) {
          message = std::string(arg) + " needs three numbers X Y Z";
          return false;
        }
        const auto r = std::from_chars(v.data(), v.data() + v.size(), p[k]);
        if (r.ec != std::errc() || r.ptr != v.data() + v.size() || !std::isfinite(p[k])) {
          message = std::string(arg) + " needs three numbers X Y Z, not '" + std::string(v) + "'";
          return false;
        }
      }
      (arg == "--start" ? a.have_start : a.have_goal) = true;
    } else if (arg.size() > 1 && arg[0] == '-') {
      message = "unknown option '" + std::string(arg) + "'";
      return false;
    } else {
      a.files.emplace_back(arg);
    }
  }
  return true;
}

}  // namespace

int cmd_import(int argc, char** argv) {
  if (argc < 2) {
    print_usage(stderr);
    return 2;
  }
  const std::string_view format = argv[1];
  if (format == "--help" || format == "-h" || format == "help") {
    print_usage(stdout);
    return 0;
  }
  Args a;
  std::string message;
  if (!parse_args(argc, argv, a, message)) return usage_error(message);

  if (format != "mbm" && (a.have_start || a.have_goal)) {
    return usage_error("--start and --goal are for mbm");
  }
  SceneDesc scene;
  SceneError err;
  bool ok = false;
  if (format == "movingai") {
    if (a.files.size() != 2) return usage_error("movingai needs MAP and SCEN");
    if (!a.have_query) return usage_error("movingai needs --query K");
    if (a.no_optimum) return usage_error("--no-optimum is for ppm");
    if (a.exact && !a.optimum_csv.empty())
      return usage_error("--exact and --optimum-csv exclude each other");
    MovingAiOptions options;
    options.optimum_csv = a.optimum_csv;
    options.compute_optimum = a.exact;
    ok = import_movingai(a.files[0], a.files[1], a.query, options, scene, err);
  } else if (format == "ompl-circles") {
    if (a.files.size() != 2) return usage_error("ompl-circles needs OBSTACLES and QUERIES");
    if (!a.have_query) return usage_error("ompl-circles needs --query K");
    if (a.exact || a.no_optimum || !a.optimum_csv.empty()) {
      return usage_error("ompl-circles takes only --query");
    }
    ok = import_ompl_circles(a.files[0], a.files[1], a.query, scene, err);
  } else if (format == "ppm") {
    if (a.files.size() != 1) return usage_error("ppm needs one FILE.ppm");
    if (a.have_query || a.exact || !a.optimum_csv.empty()) {
      return usage_error("ppm takes only --no-optimum");
    }
    ok = import_ppm_maze(a.files[0], !a.no_optimum, scene, err);
  } else if (format == "mbm") {
    if (a.files.size() != 1) return usage_error("mbm needs one SCENE.yaml");
    if (a.have_query || a.exact || a.no_optimum || !a.optimum_csv.empty()) {
      return usage_error("mbm takes only --start and --goal");
    }
    MbmOptions options;
    options.have_start = a.have_start;
    options.have_goal = a.have_goal;
    std::copy(a.start, a.start + 3, options.start);
    std::copy(a.goal, a.goal + 3, options.goal);
    options.command = "ibrrt import mbm " + a.files[0];
    for (const auto& [given, name, p] : {std::tuple{a.have_start, "--start", a.start},
                                         std::tuple{a.have_goal, "--goal", a.goal}}) {
      if (!given) continue;
      options.command += std::string(" ") + name;
      for (int k = 0; k < 3; ++k) {
        char buf[32];
        const auto r = std::to_chars(buf, buf + sizeof buf, p[k]);
        options.command += " " + std::string(buf, r.ptr);
      }
    }
    ok = import_mbm(a.files[0], options, scene, err);
  } else {
    return usage_error("unknown format '" + std::string(format) +
                       "' (movingai, ompl-circles, ppm, mbm)");
  }
  if (!ok) {
    std::fprintf(stderr, "%s\n", err.to_string().c_str());
    return 2;
  }
  const std::string text = write_scene(scene);
  std::fwrite(text.data(), 1, text.size(), stdout);
  return std::fflush(stdout) == 0 ? 0 : 2;
}

}  // namespace ibrrt::host
