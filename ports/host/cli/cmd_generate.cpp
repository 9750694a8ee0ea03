// `ibrrt generate FAMILY [options]`: scenes from the families of generate.hpp, one to stdout or
// to a file, or a numbered series into a folder (for `ibrrt bench DIR` and scripts/robustness.sh).
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "args/args.hpp"
#include "cli/commands.hpp"
#include "generate/generate.hpp"
#include "scene/scene.hpp"

namespace ibrrt::host {
namespace {

void print_usage(std::FILE* to) {
  std::fputs(
      "usage: ibrrt generate FAMILY [--dim 2|3] [--seed N] [--min-gap G] [--count N]\n"
      "                      [--size LO HI] [--robot-radius R] [--gaps K] [--walls K]\n"
      "                      [--cells N] [--loops P] [--no-optimum]\n"
      "                      [--out FILE | --out-dir DIR --scenes M]\n"
      "Writes a v1 scene of FAMILY in [0, 100]^dim, deterministic in its seed and options\n"
      "(to stdout, to --out FILE, or M scenes with seeds N .. N+M-1 as\n"
      "DIR/FAMILY-<dim>d-<seed>.scene, FAMILY-gap0-... for G = 0). Between any two obstacles, and "
      "between an obstacle and\n"
      "the bounds, the gap the robot sees is closed or at least G (--min-gap, default 1: 1 % of\n"
      "the extent; 0 allows any gap). Where an exact solver applies (2D point robot among boxes,\n"
      "3D walls with holes) the scene gets '# optimum C' or '# no path: ...'; --no-optimum skips\n"
      "it. The robot is a point (--robot-radius 0), or a sphere (forest: radius 1 by default).\n"
      "Families:\n",
      to);
  for (const auto& [name, what] : generate_families()) {
    std::fprintf(to, "  %-8s %s\n", name.c_str(), what.c_str());
  }
  std::fputs("Exit status: 0 written, 2 bad arguments or an unwritable file.\n", to);
}

int usage_error(const std::string& message) {
  std::fprintf(stderr, "ibrrt: generate: %s (see 'ibrrt generate --help')\n", message.c_str());
  return 2;
}

}  // namespace

int cmd_generate(int argc, char** argv) {
  GenerateOptions o;
  std::string out_file, out_dir;
  int scenes = 1;
  bool optimum = true;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--help" || a == "-h") {
      print_usage(stdout);
      return 0;
    }
    auto next = [&](std::string_view& v) {
      if (i + 1 >= argc) return false;
      v = argv[++i];
      return true;
    };
    std::string_view v, w;
    bool ok = true;
    if (a == "--dim") {
      ok = next(v) && parse_exact(v, o.dim);
    } else if (a == "--seed") {
      ok = next(v) && parse_exact(v, o.seed);
    } else if (a == "--min-gap") {
      ok = next(v) && parse_exact(v, o.min_gap);
    } else if (a == "--count") {
      ok = next(v) && parse_exact(v, o.count) && o.count >= 0;
    } else if (a == "--size") {
      ok = next(v) && next(w) && parse_exact(v, o.size_lo) && parse_exact(w, o.size_hi);
    } else if (a == "--robot-radius") {
      ok = next(v) && parse_exact(v, o.robot_radius) && o.robot_radius >= 0;
    } else if (a == "--gaps") {
      ok = next(v) && parse_exact(v, o.gaps);
    } else if (a == "--walls") {
      ok = next(v) && parse_exact(v, o.walls);
    } else if (a == "--cells") {
      ok = next(v) && parse_exact(v, o.cells);
    } else if (a == "--loops") {
      ok = next(v) && parse_exact(v, o.loops);
    } else if (a == "--no-optimum") {
      optimum = false;
    } else if (a == "--out") {
      ok = next(v);
      out_file = std::string(v);
    } else if (a == "--out-dir") {
      ok = next(v);
      out_dir = std::string(v);
    } else if (a == "--scenes") {
      ok = next(v) && parse_exact(v, scenes) && scenes >= 1 && scenes <= 100000;
    } else if (!a.empty() && a[0] == '-') {
      return usage_error("unknown option '" + std::string(a) + "'");
    } else if (o.family.empty()) {
      o.family = std::string(a);
    } else {
      return usage_error("one family only (got '" + o.family + "' and '" + std::string(a) + "')");
    }
    if (!ok) return usage_error(std::string(a) + ": missing or bad value");
  }
  if (o.family.empty()) return usage_error("missing FAMILY");
  if (scenes > 1 && out_dir.empty()) return usage_error("--scenes needs --out-dir");
  if (!out_dir.empty() && !out_file.empty())
    return usage_error("--out and --out-dir exclude each other");

  const std::uint64_t first = o.seed;
  for (int k = 0; k < scenes; ++k) {
    o.seed = first + static_cast<std::uint64_t>(k);
    SceneDesc scene;
    std::string message;
    if (!generate_scene(o, scene, message)) return usage_error(message);
    if (optimum) (void)annotate_optimum(scene);
    const std::string text = write_scene(scene);
    std::string path = out_file;
    if (!out_dir.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(out_dir, ec);
      path = out_dir + "/" + scene.name + ".scene";
    }
    if (path.empty()) {
      std::fputs(text.c_str(), stdout);
      continue;
    }
    std::ofstream f(path, std::ios::binary);
    f << text;
    if (!f.good()) {
      std::fprintf(stderr, "ibrrt: generate: %s: cannot write the file\n", path.c_str());
      return 2;
    }
  }
  return 0;
}

}  // namespace ibrrt::host
