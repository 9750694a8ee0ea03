// ibrrt host port — `ibrrt snapshot`: pictures of both trees and the best path at chosen
// iterations of one run, like the paper's Figures 2-8 (3D scenes as two orthographic views),
// each captioned with the planner, i, t and C. The pictures are svg.hpp's, set inside an outer
// <svg> with room for the caption; drawing time is not counted in t.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "ibrrt/ibrrt.hpp"
#include "report/plot_svg.hpp"
#include "report/svg.hpp"
#include "scene/world_builder.hpp"

namespace ibrrt::host {
namespace {

using Clock = std::chrono::steady_clock;

struct SnapshotOptions {
  std::string scene, planner = "ib-rrt-star", out = "snapshot";
  std::uint64_t seed = 1;
  std::vector<std::int64_t> at{1000, 10000, 100000};
  std::int32_t nodes = 0;  // 0: enough for the last snapshot
};

constexpr const char* kUsage =
    "usage: ibrrt snapshot SCENE [--planner P] [--seed S] [--at I1,I2,...] [--nodes N]\n"
    "                      [--out PREFIX]\n"
    "Runs planner P (ib-rrt-star, b-rrt-star, rrt-star or birrt; default ib-rrt-star) on SCENE\n"
    "with seed S and writes PREFIX-<i>.svg at each iteration i of --at (default\n"
    "1000,10000,100000): the obstacles, the start tree (blue), the goal tree (orange), the best\n"
    "path (red), captioned with i, the planning time t so far and the path cost C. The node cap\n"
    "defaults to the last iteration + 2 (enough for every RRT* variant).\n";

[[noreturn]] void usage_error(const std::string& what) {
  std::cerr << "ibrrt: " << what << "\n";
  std::exit(2);
}

std::int64_t parse_int(const std::string& flag, const std::string& v) {
  char* end = nullptr;
  const long long i = std::strtoll(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || i < 1)
    usage_error(flag + ": not a positive integer: '" + v + "'");
  return i;
}

SnapshotOptions parse_options(int argc, char** argv) {
  SnapshotOptions o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    std::string value;
    bool has_value = false;
    if (a.rfind("--", 0) == 0 && a.find('=') != std::string::npos) {
      value = a.substr(a.find('=') + 1);
      a = a.substr(0, a.find('='));
      has_value = true;
    }
    auto next = [&]() -> std::string {
      if (has_value) return value;
      if (i + 1 >= argc) usage_error(a + ": missing value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      std::exit(0);
    } else if (a == "--planner") {
      o.planner = next();
      if (o.planner != "ib-rrt-star" && o.planner != "b-rrt-star" && o.planner != "rrt-star" &&
          o.planner != "birrt") {
        usage_error("unknown planner '" + o.planner + "'");
      }
    } else if (a == "--seed") {
      o.seed = static_cast<std::uint64_t>(parse_int(a, next()));
    } else if (a == "--at") {
      o.at.clear();
      std::stringstream ss(next());
      std::string item;
      while (std::getline(ss, item, ',')) o.at.push_back(parse_int("--at", item));
      if (o.at.empty()) usage_error("--at needs at least one iteration");
    } else if (a == "--nodes") {
      o.nodes =
          static_cast<std::int32_t>(std::min<std::int64_t>(parse_int(a, next()), kMaxNodesLimit));
    } else if (a == "--out") {
      o.out = next();
    } else if (a.rfind("-", 0) == 0) {
      usage_error("snapshot: unknown option '" + a + "'");
    } else if (o.scene.empty()) {
      o.scene = a;
    } else {
      usage_error("snapshot: one scene only");
    }
  }
  if (o.scene.empty()) usage_error("snapshot: missing SCENE (see 'ibrrt snapshot --help')");
  std::sort(o.at.begin(), o.at.end());
  o.at.erase(std::unique(o.at.begin(), o.at.end()), o.at.end());
  return o;
}

std::string display_name(const std::string& p) {
  if (p == "ib-rrt-star") return "IB-RRT*";
  if (p == "b-rrt-star") return "B-RRT*";
  if (p == "rrt-star") return "RRT*";
  return "BiRRT";
}

// The first width="..." height="..." of an <svg> element.
bool svg_size(const std::string& svg, double& w, double& h) {
  auto attr = [&](const char* name, double& v) {
    const std::size_t p = svg.find(std::string(" ") + name + "=\"");
    if (p == std::string::npos) return false;
    v = std::strtod(svg.c_str() + p + std::char_traits<char>::length(name) + 3, nullptr);
    return v > 0;
  };
  return attr("width", w) && attr("height", h);
}

std::string captioned(const std::string& picture, const std::string& caption) {
  double w = 0, h = 0;
  if (!svg_size(picture, w, h)) return picture;
  const double bar = 34;
  char head[256];
  std::snprintf(head, sizeof head,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.2f\" height=\"%.2f\" "
                "viewBox=\"0 0 %.2f %.2f\">\n",
                w, h + bar, w, h + bar);
  std::string s = head;
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += picture;  // a nested <svg> at (0, 0), its own size
  char text[160];
  std::snprintf(text, sizeof text,
                "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\" font-family=\"sans-serif\" "
                "font-size=\"16\">",
                w / 2, h + 22);
  s += text;
  for (char c : caption) {
    if (c == '<')
      s += "&lt;";
    else if (c == '>')
      s += "&gt;";
    else if (c == '&')
      s += "&amp;";
    else
      s += c;
  }
  s += "</text>\n</svg>\n";
  return s;
}

template <template <int> class P, int Dim>
int run(const SnapshotOptions& o, const SceneDesc& scene, const World<Dim>& world) {
  Params params;
  params.seed = o.seed;
  params.max_nodes = o.nodes > 0
                         ? o.nodes
                         : static_cast<std::int32_t>(std::min<std::int64_t>(
                               std::max<std::int64_t>(o.at.back() + 2, kMinNodes), kMaxNodesLimit));
  AlignedBuffer storage(P<Dim>::bytes_required(params));
  P<Dim> planner;
  if (planner.init(params, world, to_vec<Dim>(scene.start), to_vec<Dim>(scene.goal), storage.data(),
                   storage.size()) != Status::ok) {
    usage_error("snapshot: the planner rejected the query");
  }
  double planning_s = 0;
  for (const std::int64_t target : o.at) {
    const auto t0 = Clock::now();
    while (planner.iterations() < target) {
      if (planner.step() != Status::ok) break;  // node cap: draw what there is
    }
    planning_s += std::chrono::duration<double>(Clock::now() - t0).count();

    SvgDrawing d;
    d.scene = &scene;
    const TreeView<Dim> view = planner.tree_view();
    for (NodeIndex i = 0; i < view.size(); ++i) {
      const NodeIndex parent = view.parent(i);
      if (parent == kNoNode) continue;
      std::vector<double>& e = d.edges[view.tree(i) == kGoalTree ? 1 : 0];
      for (const NodeIndex n : {i, parent}) {
        const Vec<Dim> p = view.position(n);
        for (int k = 0; k < 3; ++k) e.push_back(k < Dim ? static_cast<double>(p[k]) : 0.0);
      }
    }
    double cost = -1;
    if (planner.has_solution()) {
      std::vector<Vec<Dim>> path(static_cast<std::size_t>(planner.best_path_size()));
      std::int32_t count = 0;
      if (planner.best_path(path.data(), static_cast<std::int32_t>(path.size()), &count) ==
          Status::ok) {
        cost = 0;
        for (std::int32_t k = 0; k < count; ++k) {
          const Vec<Dim>& p = path[static_cast<std::size_t>(k)];
          if (k > 0)
            cost += static_cast<double>((p - path[static_cast<std::size_t>(k - 1)]).norm());
          for (int c = 0; c < 3; ++c) d.path.push_back(c < Dim ? static_cast<double>(p[c]) : 0.0);
        }
      }
    }
    char caption[200];
    if (cost >= 0) {
      std::snprintf(caption, sizeof caption, "%s: i=%lld, t=%.2fs, C=%.2f",
                    display_name(o.planner).c_str(), static_cast<long long>(planner.iterations()),
                    planning_s, cost);
    } else {
      std::snprintf(caption, sizeof caption, "%s: i=%lld, t=%.2fs, no path yet",
                    display_name(o.planner).c_str(), static_cast<long long>(planner.iterations()),
                    planning_s);
    }
    const std::string file = o.out + "-" + std::to_string(target) + ".svg";
    std::string err;
    if (!write_text_file(file, captioned(render_svg(d), caption), err)) usage_error(err);
    std::printf("%s  %s (%d nodes)\n", file.c_str(), caption, planner.node_count());
    if (planner.iterations() < target) {
      std::printf("  stopped at the node cap (%d nodes)\n", planner.max_nodes());
      break;
    }
  }
  return 0;
}

template <int Dim>
int run_dim(const SnapshotOptions& o, const SceneDesc& scene, const SceneLines& lines) {
  HostWorld<Dim> world;
  SceneError err;
  if (!build_world(scene, lines, world, err)) {
    std::cerr << err.to_string() << "\n";
    return 2;
  }
  if (o.planner == "rrt-star") return run<RrtStar, Dim>(o, scene, world);
  if (o.planner == "b-rrt-star") return run<BRrtStar, Dim>(o, scene, world);
  if (o.planner == "birrt") return run<BiRrt, Dim>(o, scene, world);
  return run<IbRrtStar, Dim>(o, scene, world);
}

}  // namespace

int cmd_snapshot(int argc, char** argv) {
  const SnapshotOptions o = parse_options(argc, argv);
  SceneDesc scene;
  SceneLines lines;
  SceneError err;
  if (!load_scene(o.scene, scene, lines, err)) {
    std::cerr << err.to_string() << "\n";
    return 2;
  }
  return scene.dim == 2 ? run_dim<2>(o, scene, lines) : run_dim<3>(o, scene, lines);
}

}  // namespace ibrrt::host
