// Scene families (ports/host/generate/generate.hpp): deterministic, the minimum-gap rule holds by
// an independent computation, start and goal are free, the exact solver's verdict is written, and
// the robustness command runs and catches nothing wrong on a small sample.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "generate/generate.hpp"
#include "scene/scene.hpp"
#include "scene/world_builder.hpp"

using namespace ibrrt;
using namespace ibrrt::host;

namespace {

using P3 = std::array<double, 3>;

// Points of an obstacle's core (a box's corners are not enough: the gap is measured between the
// solids), and its radius: the twin samples segments and measures boxes exactly.
struct Solid {
  bool box = false;
  P3 lo{}, hi{};
  P3 a{}, b{};
  double r = 0;
};

Solid solid(const ShapeDesc& s, int dim) {
  Solid o;
  if (s.kind == ShapeDesc::Kind::box) {
    o.box = true;
    for (int i = 0; i < dim; ++i) {
      o.lo[static_cast<std::size_t>(i)] = s.center[i] - s.size[i] / 2;
      o.hi[static_cast<std::size_t>(i)] = s.center[i] + s.size[i] / 2;
    }
    return o;
  }
  for (int i = 0; i < dim; ++i) {
    const auto k = static_cast<std::size_t>(i);
    o.a[k] = s.kind == ShapeDesc::Kind::sphere ? s.center[i] : s.a[i];
    o.b[k] = s.kind == ShapeDesc::Kind::sphere ? s.center[i] : s.b[i];
  }
  o.r = s.radius;
  return o;
}

double point_box(const P3& q, const Solid& s) {
  double d2 = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const double d = std::max({s.lo[i] - q[i], 0.0, q[i] - s.hi[i]});
    d2 += d * d;
  }
  return std::sqrt(d2);
}

P3 along(const Solid& s, double t) {
  P3 p{};
  for (std::size_t i = 0; i < 3; ++i) p[i] = s.a[i] + (s.b[i] - s.a[i]) * t;
  return p;
}

// Distance between two solids: exact for two boxes, by dense sampling otherwise (an
// over-estimate by at most the sampling step, 1/200 of a segment).
double gap(const Solid& x, const Solid& y) {
  if (x.box && y.box) {
    double d2 = 0;
    for (std::size_t i = 0; i < 3; ++i) {
      const double d = std::max({x.lo[i] - y.hi[i], 0.0, y.lo[i] - x.hi[i]});
      d2 += d * d;
    }
    return std::sqrt(d2);
  }
  if (x.box) return gap(y, x);
  // A sphere is a segment of length 0: one sample is exact.
  const int nx = x.a == x.b ? 0 : 200, ny = y.a == y.b ? 0 : 200;
  double best = INFINITY;
  for (int i = 0; i <= nx; ++i) {
    const P3 p = along(x, nx == 0 ? 0 : i / double(nx));
    if (y.box) {
      best = std::min(best, point_box(p, y) - x.r);
      continue;
    }
    for (int j = 0; j <= ny; ++j) {
      const P3 q = along(y, ny == 0 ? 0 : j / double(ny));
      const double d = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
      best = std::min(best, d - x.r - y.r);
    }
  }
  return std::max(0.0, best);
}

const std::vector<std::pair<std::string, int>> kFamilies = {
    {"clutter", 2}, {"pocket", 2}, {"bugtrap", 2}, {"maze", 2},  {"slits", 2}, {"forest", 2},
    {"clutter", 3}, {"pocket", 3}, {"bugtrap", 3}, {"slits", 3}, {"forest", 3}};

}  // namespace

TEST_CASE("generate: every family is deterministic in its seed, and seeds differ") {
  for (const auto& [family, dim] : kFamilies) {
    GenerateOptions o;
    o.family = family;
    o.dim = dim;
    o.seed = 7;
    SceneDesc a, b, c;
    std::string message;
    REQUIRE(generate_scene(o, a, message));
    REQUIRE(generate_scene(o, b, message));
    o.seed = 8;
    REQUIRE(generate_scene(o, c, message));
    INFO(family << " " << dim);
    CHECK(write_scene(a) == write_scene(b));
    CHECK(write_scene(a) != write_scene(c));
    CHECK(!a.obstacles.empty());
  }
}

TEST_CASE("generate: the minimum gap holds between obstacles and to the bounds") {
  for (const double g : {1.0, 2.5}) {
    for (const auto& [family, dim] : kFamilies) {
      for (std::uint64_t seed = 1; seed <= (family == "forest" ? 1u : 5u); ++seed) {
        GenerateOptions o;
        o.family = family;
        o.dim = dim;
        o.seed = seed;
        o.min_gap = g;
        SceneDesc s;
        std::string message;
        REQUIRE(generate_scene(o, s, message));
        const double robot = s.robot == SceneDesc::RobotKind::sphere ? s.robot_radius : 0;
        std::vector<Solid> solids;
        for (const ShapeDesc& d : s.obstacles) solids.push_back(solid(d, dim));
        int narrow = 0;
        const double tolerance = family == "forest" ? 0.05 : 1e-9;
        // True when the 5 x 5 (x 5) grid of points in the middle of the box [lo, hi] all lie in
        // boxes of the scene: walls are built of pieces, and a gap between two pieces that a
        // third one fills is no gap.
        auto filled = [&](const P3& lo, const P3& hi) {
          const int n3 = dim == 3 ? 5 : 1;
          for (int a = 0; a < 5; ++a) {
            for (int c = 0; c < 5; ++c) {
              for (int e = 0; e < n3; ++e) {
                const std::array<int, 3> idx{a, c, e};
                P3 q{};
                for (std::size_t k = 0; k < 3; ++k) {
                  q[k] = lo[k] + (hi[k] - lo[k]) * (idx[k] + 0.5) / 5;
                }
                if (dim == 2) q[2] = 0;
                bool inside = false;
                for (const Solid& other : solids) {
                  inside = inside || (other.box && point_box(q, other) == 0);
                }
                if (!inside) return false;
              }
            }
          }
          return true;
        };
        for (std::size_t i = 0; i < solids.size(); ++i) {
          for (std::size_t j = i + 1; j < solids.size(); ++j) {
            const double free_gap = gap(solids[i], solids[j]) - 2 * robot;
            if (!(free_gap > tolerance && free_gap < g - tolerance)) continue;
            if (solids[i].box && solids[j].box) {
              P3 lo{}, hi{};  // the region between them: gaps where apart, overlaps where not
              for (std::size_t k = 0; k < 3; ++k) {
                lo[k] = std::min(std::max(solids[i].lo[k], solids[j].lo[k]),
                                 std::min(solids[i].hi[k], solids[j].hi[k]));
                hi[k] = std::max(std::max(solids[i].lo[k], solids[j].lo[k]),
                                 std::min(solids[i].hi[k], solids[j].hi[k]));
              }
              if (filled(lo, hi)) continue;
            }
            ++narrow;
          }
          if (solids[i].box) {
            for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
              for (const bool low : {true, false}) {
                const double w = (low ? solids[i].lo[k] : 100 - solids[i].hi[k]) - 2 * robot;
                if (!(w > tolerance && w < g - tolerance)) continue;
                // A gap only if the slab between the face and the bound is not filled.
                P3 lo = solids[i].lo, hi = solids[i].hi;
                lo[k] = low ? 0 : solids[i].hi[k];
                hi[k] = low ? solids[i].lo[k] : 100;
                if (!filled(lo, hi)) ++narrow;
              }
            }
          }
        }
        INFO(family << " " << dim << "d seed " << seed << " g " << g);
        CHECK(narrow == 0);
        // Start and goal are free: the world builds (it checks both).
        SceneError err;
        const SceneLines lines;
        if (dim == 2) {
          HostWorld<2> w;
          CHECK_MESSAGE(build_world<2>(s, lines, w, err), err.message);
        } else {
          HostWorld<3> w;
          CHECK_MESSAGE(build_world<3>(s, lines, w, err), err.message);
        }
      }
    }
  }
}

TEST_CASE("generate: the exact solver's verdict is written where it applies") {
  std::string message;
  // Mazes are perfect (every cell reachable): always connected, with an optimum.
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    GenerateOptions o;
    o.family = "maze";
    o.seed = seed;
    SceneDesc s;
    REQUIRE(generate_scene(o, s, message));
    CHECK(annotate_optimum(s) == 1);
    CHECK(s.optimum > std::hypot(s.goal[0] - s.start[0], s.goal[1] - s.start[1]));
  }
  // A pocket without openings is closed: the solver proves it.
  GenerateOptions closed;
  closed.family = "pocket";
  closed.gaps = 0;
  SceneDesc s;
  REQUIRE(generate_scene(closed, s, message));
  CHECK(annotate_optimum(s) == -1);
  const std::string text = write_scene(s);
  CHECK(text.find("# no path: start and goal are not connected") != std::string::npos);
  // 3D slits are walls with holes: the 3D solver applies.
  GenerateOptions slits;
  slits.family = "slits";
  slits.dim = 3;
  SceneDesc t;
  REQUIRE(generate_scene(slits, t, message));
  CHECK(annotate_optimum(t) == 1);
  CHECK(t.optimum >= 94);
  // Discs for a sphere robot: no exact method, and the scene says so.
  GenerateOptions forest;
  forest.family = "forest";
  SceneDesc f;
  REQUIRE(generate_scene(forest, f, message));
  CHECK(annotate_optimum(f) == 0);
  CHECK(write_scene(f).find("# optimum unknown") != std::string::npos);
}

TEST_CASE("generate: bad options are refused with a message") {
  SceneDesc s;
  std::string message;
  GenerateOptions o;
  o.family = "nope";
  CHECK_FALSE(generate_scene(o, s, message));
  CHECK(message.find("unknown family") != std::string::npos);
  o.family = "maze";
  o.dim = 3;
  CHECK_FALSE(generate_scene(o, s, message));
  o.dim = 4;
  o.family = "clutter";
  CHECK_FALSE(generate_scene(o, s, message));
  o.dim = 2;
  o.min_gap = -1;
  CHECK_FALSE(generate_scene(o, s, message));
  o.min_gap = 1;
  o.size_lo = 5;  // without size_hi
  CHECK_FALSE(generate_scene(o, s, message));
}

#ifdef IBRRT_CLI
namespace {
int run_cli(const std::string& args, std::string* out = nullptr) {
  const std::string command = std::string(IBRRT_CLI) + " " + args + " 2>&1";
  FILE* p = popen(command.c_str(), "r");
  if (p == nullptr) return -1;
  std::string text;
  char buffer[4096];
  while (std::fgets(buffer, sizeof(buffer), p) != nullptr) text += buffer;
  const int status = pclose(p);
  if (out != nullptr) *out = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

TEST_CASE("generate and robustness from the command line") {
  std::string out;
  CHECK(run_cli("generate nope", &out) == 2);
  CHECK(out.find("unknown family") != std::string::npos);
  CHECK(run_cli("generate maze --cells 1", &out) == 2);
  CHECK(run_cli("generate clutter --dim", &out) == 2);
  REQUIRE(run_cli("generate maze --seed 3", &out) == 0);
  CHECK(out.rfind("ibrrt-scene 1", 0) == 0);
  CHECK(out.find("# optimum ") != std::string::npos);
  // A tiny campaign: nothing wrong is returned on a closed pocket, and paths are found.
  REQUIRE(run_cli("robustness --families maze-2d,slits-2d --scenes 2 --seeds 2 --iterations 20000 "
                  "--budget 500 --quiet",
                  &out) == 0);
  CHECK(out.find("| maze-2d | 2 / 0 / 0 | ib-rrt-star | 4 of 4 (100.0 %)") != std::string::npos);
  CHECK(out.find("wrong paths") == std::string::npos);
  CHECK(run_cli("robustness --families pocket-3x", &out) == 2);
}
#endif
