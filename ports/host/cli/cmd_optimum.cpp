// `ibrrt optimum SCENE [options]`: the exact optimum of a scene (optimum_3d.hpp), or a certified
// bracket of it, optionally with the optimal path and a picture of it.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <string_view>

#include "cli/commands.hpp"
#include "optimum/optimum_3d.hpp"
#include "report/svg.hpp"
#include "scene/scene.hpp"
#include "scene/world_builder.hpp"

namespace ibrrt::host {
namespace {

constexpr int kDefaultSides = 256;

void print_usage(std::FILE* to) {
  std::fprintf(
      to,
      "usage: ibrrt optimum SCENE [options]\n"
      "  Prints the exact optimum of SCENE (a file or builtin:NAME): the infimum of the\n"
      "  lengths of collision-free paths from start to goal (obstacles are closed), to 6\n"
      "  decimals.\n"
      "    2D: visibility graph; point or box robot among boxes, oboxes and polygons.\n"
      "    3D: wall-and-hole chambers; point or box robot among boxes that form walls with\n"
      "        rectangular holes (see docs/environments.md).\n"
      "  --path        also print the optimal path, one point per line\n"
      "  --bracket     print 'lower L upper U' instead: exact optima of a smaller and a larger\n"
      "                problem (2D: discs, capsules and a disc robot as inscribed and\n"
      "                circumscribed polygons; 3D: a sphere robot as its inscribed and\n"
      "                circumscribed cube)\n"
      "  --sides N     polygon sides for --bracket (default %d)\n"
      "  --svg FILE    draw the scene and the optimal path\n"
      "Exit status: 0 printed, 1 start and goal are not connected, 2 bad input or no exact\n"
      "method (FILE:LINE: why).\n",
      kDefaultSides);
}

int usage_error(const std::string& message) {
  std::fprintf(stderr, "ibrrt: optimum: %s\n", message.c_str());
  return 2;
}

// Pictures of 3D scenes. In the top and side views every wall hides its holes, so the obstacles
// are drawn translucent (where fewer boxes overlap, the view is lighter), and below them each
// wall the optimal path crosses gets a panel: its cross-section, the hole taken (red outline),
// the path's way through it (entry and exit points).
constexpr double kPanel = 150;  // the longest side of a section, pixels
constexpr double kPanelGap = 14;
constexpr double kPanelLabel = 16;
constexpr double kMaxPictureWidth = 1650;

std::string fixed(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.2f", v);
  return b;
}

std::string short_number(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.4g", v);
  return b;
}

// The value of attribute `name` in the first tag of svg (0 if absent).
double attribute(const std::string& svg, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t at = svg.find(key);
  if (at == std::string::npos) return 0;
  return std::atof(svg.c_str() + at + key.size());
}

std::string section_panel(const WallCrossing& w, double ox, double oy) {
  static const char* const kAxis = "xyz";
  const int u = (w.axis + 1) % 3, v = (w.axis + 2) % 3;
  const auto su = static_cast<std::size_t>(u), sv = static_cast<std::size_t>(v);
  const double cw = w.chamber.hi[su] - w.chamber.lo[su], ch = w.chamber.hi[sv] - w.chamber.lo[sv];
  const double scale = kPanel / std::max(cw, ch);
  auto px = [&](double a) { return ox + (a - w.chamber.lo[su]) * scale; };
  auto py = [&](double b) { return oy + kPanelLabel + (w.chamber.hi[sv] - b) * scale; };
  auto rect = [&](const Box3& b, const char* attrs) {
    return "<rect x=\"" + fixed(px(b.lo[su])) + "\" y=\"" + fixed(py(b.hi[sv])) + "\" width=\"" +
           fixed((b.hi[su] - b.lo[su]) * scale) + "\" height=\"" +
           fixed((b.hi[sv] - b.lo[sv]) * scale) + "\" " + attrs + "/>\n";
  };
  std::string s;
  s += "<text x=\"" + fixed(ox) + "\" y=\"" + fixed(oy + 12) +
       "\" font-family=\"sans-serif\" font-size=\"11\">" + kAxis[w.axis] + " " +
       short_number(w.w0) + ".." + short_number(w.w1) + " (" + kAxis[u] + " right, " + kAxis[v] +
       " up)</text>\n";
  s += rect(w.chamber, "fill=\"#fcfcfc\" stroke=\"#888\"");
  s += "<g fill=\"#666\" shape-rendering=\"crispEdges\">\n";
  for (const Box3& b : w.boxes) {
    Box3 clipped = b;
    for (std::size_t a = 0; a < 3; ++a) {
      clipped.lo[a] = std::max(b.lo[a], w.chamber.lo[a]);
      clipped.hi[a] = std::min(b.hi[a], w.chamber.hi[a]);
    }
    s += rect(clipped, "");
  }
  s += "</g>\n";
  s += rect(w.hole, "fill=\"none\" stroke=\"#d62728\" stroke-width=\"1.5\"");
  s += "<line x1=\"" + fixed(px(w.in[su])) + "\" y1=\"" + fixed(py(w.in[sv])) + "\" x2=\"" +
       fixed(px(w.out[su])) + "\" y2=\"" + fixed(py(w.out[sv])) +
       "\" stroke=\"#d62728\" stroke-width=\"1.5\"/>\n";
  for (const Point3& p : {w.in, w.out}) {
    s += "<circle cx=\"" + fixed(px(p[su])) + "\" cy=\"" + fixed(py(p[sv])) +
         "\" r=\"2.5\" fill=\"#d62728\"/>\n";
  }
  return s;
}

std::string picture(const SceneDesc& scene, const ExactOptimum& opt) {
  SvgDrawing d;
  d.scene = &scene;
  for (const Point3& p : opt.path) d.path.insert(d.path.end(), p.begin(), p.end());
  std::string views = render_svg(d);
  if (scene.dim == 2) return views;
  const std::string solid = "<g fill=\"#666\">";
  for (std::size_t at = views.find(solid); at != std::string::npos; at = views.find(solid, at)) {
    views.replace(at, solid.size(), "<g fill=\"#444\" fill-opacity=\"0.18\">");
  }
  const double width = attribute(views, "width"), height = attribute(views, "height");
  const double cell = kPanel + kPanelGap;
  const double picture_width = std::max(width, std::min(kMaxPictureWidth, 4 * cell));
  const auto per_row = static_cast<std::size_t>(std::max(1.0, std::floor(picture_width / cell)));
  const std::size_t rows = (opt.crossings.size() + per_row - 1) / per_row;
  const double total_height =
      height + static_cast<double>(rows) * (kPanel + kPanelLabel + kPanelGap) + (rows ? 24 : 0);
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fixed(picture_width) +
                  "\" height=\"" + fixed(total_height) + "\" viewBox=\"0 0 " +
                  fixed(picture_width) + " " + fixed(total_height) + "\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += views;  // a nested <svg>, at the top left
  if (rows > 0) {
    s += "<text x=\"10\" y=\"" + fixed(height + 16) +
         "\" font-family=\"sans-serif\" font-size=\"13\">the walls the optimal path crosses, "
         "in order (configuration space: obstacles grown by the robot)</text>\n";
  }
  for (std::size_t i = 0; i < opt.crossings.size(); ++i) {
    const double ox = 10 + static_cast<double>(i % per_row) * cell;
    const double oy =
        height + 24 + static_cast<double>(i / per_row) * (kPanel + kPanelLabel + kPanelGap);
    s += section_panel(opt.crossings[i], ox, oy);
  }
  s += "</svg>\n";
  return s;
}

}  // namespace

int cmd_optimum(int argc, char** argv) {
  std::string scene_name, svg;
  bool path = false, bracket = false;
  int sides = kDefaultSides;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      print_usage(stdout);
      return 0;
    }
    if (arg == "--path") {
      path = true;
    } else if (arg == "--bracket") {
      bracket = true;
    } else if (arg == "--sides" || arg == "--svg") {
      if (i + 1 >= argc) return usage_error(std::string(arg) + " needs a value");
      const std::string_view value = argv[++i];
      if (arg == "--svg") {
        if (value.empty()) return usage_error("--svg needs a file name");
        svg = value;
        continue;
      }
      const auto r = std::from_chars(value.data(), value.data() + value.size(), sides);
      if (r.ec != std::errc() || r.ptr != value.data() + value.size() || sides < 3 ||
          sides > 4096) {
        return usage_error("--sides '" + std::string(value) + "' is not an integer in [3, 4096]");
      }
    } else if (arg.size() >= 2 && arg.substr(0, 2) == "--") {
      return usage_error("unknown option '" + std::string(arg) + "' (see 'ibrrt optimum --help')");
    } else if (!scene_name.empty()) {
      return usage_error("unexpected argument '" + std::string(arg) + "'");
    } else {
      scene_name = arg;
    }
  }
  if (scene_name.empty()) return usage_error("missing SCENE (see 'ibrrt optimum --help')");

  SceneDesc scene;
  SceneLines lines;
  SceneError err;
  if (!load_scene(scene_name, scene, lines, err) || !check_scene(scene, lines, err)) {
    std::fprintf(stderr, "%s\n", err.to_string().c_str());
    return 2;
  }

  if (bracket) {
    OptimumBracket b;
    if (!optimum_bracket(scene, lines, sides, b, err)) {
      std::fprintf(stderr, "%s\n", err.to_string().c_str());
      return 2;
    }
    std::printf("lower %.6f upper %.6f\n", b.lower, b.upper);
    return std::isfinite(b.lower) ? 0 : 1;
  }

  ExactOptimum opt;
  if (!exact_optimum(scene, lines, opt, err)) {
    std::fprintf(stderr, "%s\n", err.to_string().c_str());
    return 2;
  }
  if (!std::isfinite(opt.cost)) {
    std::printf("inf\n");
    return 1;
  }
  std::printf("%.6f\n", opt.cost);
  if (path) {
    for (const Point3& p : opt.path) {
      if (scene.dim == 2) {
        std::printf("%.9g %.9g\n", p[0], p[1]);
      } else {
        std::printf("%.9g %.9g %.9g\n", p[0], p[1], p[2]);
      }
    }
  }
  if (!svg.empty()) {
    std::ofstream file(svg, std::ios::binary);
    file << picture(scene, opt);
    file.close();
    if (!file) return usage_error("cannot write '" + svg + "'");
  }
  return 0;
}

}  // namespace ibrrt::host
