#include "scene/builtin_scenes.hpp"

namespace ibrrt::host {
namespace {

// The paper's 2D-Cluttered (A), as the authors' code defines it: eleven closed boxes forming a
// maze of narrow channels between start and goal. The optimum is exact (visibility graph).
constexpr const char* kClutteredA = R"(ibrrt-scene 1
# 2D-Cluttered (A) of Qureshi & Ayaz, as the authors' code defines it.
# optimum 92.4647
dim 2
bounds -100 -100 100 100
robot point
start -15 -60
goal 25 -75
box 31 -67.5 2 27
box 10 -80 43 2
box 10 -55 43 2
box 20 -65 3 10
box 20 -75 3 10
box 10 -60 3 10
box 10 -70 3 10
box 0 -65 3 10
box 0 -75 3 10
box -10 -60 3 10
box -10 -70 3 10
)";

// Two walls across x, each with one square hole (15 x 15) at opposite corners, and a ball
// between them: the path must thread both holes. Each wall is four boxes around its hole.
constexpr const char* kBarriers3d = R"(ibrrt-scene 1
# Two walls with holes at opposite corners and a ball between them.
dim 3
bounds -50 -50 -50 50 50 50
robot sphere 1
start -40 0 0
goal 40 0 0
# wall at x = -15, hole y, z in [12.5, 27.5]
box -15 -18.75 0 2 62.5 100
box -15 38.75 0 2 22.5 100
box -15 20 -18.75 2 15 62.5
box -15 20 38.75 2 15 22.5
# wall at x = 15, hole y, z in [-27.5, -12.5]
box 15 -38.75 0 2 22.5 100
box 15 18.75 0 2 62.5 100
box 15 -20 -38.75 2 15 22.5
box 15 -20 18.75 2 15 62.5
sphere 0 0 0 8
)";

// Every 2D shape kind once, with a disc robot: a smoke test for the parser, world and SVG.
constexpr const char* kShapes2d = R"(ibrrt-scene 1
# One obstacle of every 2D kind, disc robot.
dim 2
bounds 0 0 100 100
robot sphere 1
start 5 5
goal 95 95
box 25 50 4 60
obox 50 30 30 4 30
sphere 50 70 8
capsule 70 20 80 60 3
polygon 4 60 80 80 75 85 90 65 92
)";

constexpr BuiltinScene kScenes[] = {
    {"cluttered-a", "the paper's 2D-Cluttered (A): 11 boxes, point robot, optimum 92.4647",
     kClutteredA},
    {"barriers-3d", "3D: two walls with offset holes and a ball, sphere robot", kBarriers3d},
    {"shapes-2d", "2D: one obstacle of every kind, disc robot", kShapes2d},
};

}  // namespace

std::span<const BuiltinScene> builtin_scenes() { return kScenes; }

const BuiltinScene* find_builtin_scene(std::string_view name) {
  for (const BuiltinScene& s : kScenes) {
    if (name == s.name) return &s;
  }
  return nullptr;
}

}  // namespace ibrrt::host
