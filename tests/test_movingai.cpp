// The benchmark importers (ports/host movingai): MovingAI maps and queries, OMPL's circle world
// and PPM mazes; their error messages; rectangle merging checked cell by cell; and the
// visibility graph on imported MovingAI queries against the published any-angle optima
// (euclid_opt_anya), within the nudge error 2 * sqrt(2) * kLatticeNudge.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <queue>
#include <random>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "import/movingai.hpp"
#include "optimum/visibility_graph.hpp"
#include "scene/scene.hpp"

namespace fs = std::filesystem;
using namespace ibrrt::host;

namespace {

const std::string kData = std::string(IBRRT_DATA_DIR) + "/benchmarks/";
constexpr double kNudgeError = 2 * 1.4142135623730951 * kLatticeNudge;

// A scratch directory laid out like the benchmark data: maps/, scen/, anyangle_optimal/.
struct Scratch {
  fs::path root;
  Scratch() {
    root = fs::temp_directory_path() /
           ("ibrrt_test_movingai_" + std::to_string(std::random_device{}()));
    fs::create_directories(root / "maps");
    fs::create_directories(root / "scen");
    fs::create_directories(root / "anyangle_optimal");
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
  std::string write(const std::string& rel, const std::string& text) const {
    const fs::path p = root / rel;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
};

// "name:LINE: ..." of an error, for checks.
std::string where(const SceneError& e) { return e.file + ":" + std::to_string(e.line); }

// Every blocked cell in exactly one rectangle, no free cell in any.
bool exact_cover(const GridMap& m, const std::vector<GridRect>& rects) {
  std::vector<int> hits(m.blocked.size(), 0);
  for (const GridRect& r : rects) {
    if (r.w <= 0 || r.h <= 0 || r.x < 0 || r.y < 0 || r.x + r.w > m.width || r.y + r.h > m.height) {
      return false;
    }
    for (int y = r.y; y < r.y + r.h; ++y) {
      for (int x = r.x; x < r.x + r.w; ++x) {
        ++hits[static_cast<std::size_t>(y) * static_cast<std::size_t>(m.width) +
               static_cast<std::size_t>(x)];
      }
    }
  }
  for (std::size_t i = 0; i < hits.size(); ++i) {
    if (hits[i] != (m.blocked[i] ? 1 : 0)) return false;
  }
  return true;
}

const char* kSmallMap =
    "type octile\n"
    "height 4\n"
    "width 5\n"
    "map\n"
    ".....\n"
    ".@@..\n"
    ".@T..\n"
    ".....\n";

const char* kSmallScen =
    "version 1\n"
    "0\tsmall.map\t5\t4\t0\t2\t4\t2\t4.82843\n"
    "0\tsmall.map\t5\t4\t0\t0\t5\t4\t6.5\n";

}  // namespace

TEST_CASE("a small hand-made map: cells, merging, nudging, the scene") {
  GridMap m;
  SceneError err;
  REQUIRE(parse_movingai_map(kSmallMap, "small.map", m, err));
  CHECK(m.width == 5);
  CHECK(m.height == 4);
  CHECK(m.is_blocked(1, 1));
  CHECK(m.is_blocked(2, 2));  // 'T' is blocked too
  CHECK_FALSE(m.is_blocked(0, 0));
  CHECK(m.is_blocked(-1, 0));  // outside
  CHECK(m.is_blocked(5, 0));
  const std::vector<GridRect> rects = merge_blocked_cells(m);
  REQUIRE(rects.size() == 1);
  CHECK(rects[0].x == 1);
  CHECK(rects[0].y == 1);
  CHECK(rects[0].w == 2);
  CHECK(rects[0].h == 2);

  double p[2];
  REQUIRE(nudge_into_free_cell(m, 0, 2, 1e-4, p));  // cell (0, 2) is free
  CHECK(p[0] == 1e-4);
  CHECK(p[1] == 2 + 1e-4);
  CHECK_FALSE(nudge_into_free_cell(m, 2, 2, 1e-4, p));  // all four cells around it are blocked
  REQUIRE(nudge_into_free_cell(m, 3, 2, 1e-4, p));      // (3, 2) free
  CHECK(p[0] == 3 + 1e-4);
  REQUIRE(nudge_into_free_cell(m, 5, 4, 1e-4, p));  // only (4, 3) is inside the map
  CHECK(p[0] == 5 - 1e-4);
  CHECK(p[1] == 4 - 1e-4);
  REQUIRE(nudge_into_free_cell(m, 1, 1, 1e-4, p));  // (1,1) blocked, (0,1) free
  CHECK(p[0] == 1 - 1e-4);
  CHECK(p[1] == 1 + 1e-4);
  double two[2][2];
  CHECK(nudge_choices(m, 1, 1, 1e-4, two) == 1);  // three free cells around: no gap
  CHECK(nudge_choices(m, 2, 2, 1e-4, two) == 0);

  // Diagonal gaps of both kinds: two choices, the nudge_into_free_cell one first.
  GridMap gap;
  REQUIRE(parse_movingai_map("type octile\nheight 2\nwidth 2\nmap\n@.\n.@\n", "gap.map", gap, err));
  REQUIRE(nudge_choices(gap, 1, 1, 1e-4, two) == 2);  // free (1, 0) and (0, 1)
  CHECK(two[0][0] == 1 - 1e-4);
  CHECK(two[0][1] == 1 + 1e-4);
  CHECK(two[1][0] == 1 + 1e-4);
  CHECK(two[1][1] == 1 - 1e-4);
  REQUIRE(parse_movingai_map("type octile\nheight 2\nwidth 2\nmap\n.@\n@.\n", "gap.map", gap, err));
  REQUIRE(nudge_choices(gap, 1, 1, 1e-4, two) == 2);  // free (0, 0) and (1, 1)
  CHECK(two[0][0] == 1 + 1e-4);
  CHECK(two[1][0] == 1 - 1e-4);
  CHECK(two[1][1] == 1 - 1e-4);
  // The gap is shut: from one free cell to the other there is no way.
  const SceneDesc shut = grid_scene(gap, merge_blocked_cells(gap), two[0], two[1]);
  CHECK(optimal_cost_2d(shut) == std::numeric_limits<double>::infinity());

  // Around the block [1, 3] x [1, 3] from (0, 2) to (4, 2): two diagonals and the top edge.
  std::vector<MovingAiQuery> qs;
  REQUIRE(parse_movingai_scen(kSmallScen, "small.map.scen", qs, err));
  REQUIRE(qs.size() == 2);
  CHECK(qs[0].line == 2);
  double s[2], g[2];
  REQUIRE(nudge_into_free_cell(m, qs[0].sx, qs[0].sy, kLatticeNudge, s));
  REQUIRE(nudge_into_free_cell(m, qs[0].gx, qs[0].gy, kLatticeNudge, g));
  const SceneDesc scene = grid_scene(m, rects, s, g);
  CHECK(scene.hi[0] == 5);
  CHECK(scene.hi[1] == 4);
  CHECK(std::abs(optimal_cost_2d(scene) - (2 + 2 * std::sqrt(2.0))) < kNudgeError);
}

TEST_CASE("import movingai: the CSV optimum, the fallback to the visibility graph, round trip") {
  Scratch dir;
  const std::string map = dir.write("maps/small.map", kSmallMap);
  const std::string scen = dir.write("scen/small.map.scen", kSmallScen);
  MovingAiOptions opt;
  SceneDesc s;
  SceneError err;

  // No CSV next to the scen folder: the exact optimum of the nudged scene.
  REQUIRE(import_movingai(map, scen, 1, opt, s, err));
  CHECK(std::abs(s.optimum - (2 + 2 * std::sqrt(2.0))) < kNudgeError);
  CHECK(s.obstacles.size() == 1);
  CHECK(s.start[0] == 1e-4);

  // With the CSV in ../anyangle_optimal, its euclid_opt_anya (the CSV's value is made up).
  dir.write("anyangle_optimal/small.anyangle.csv",
            "# comment\n"
            "scen_line;bucket;sx;sy;gx;gy;octile_opt_movingai;euclid_opt_anya\n"
            "1;0;0;2;4;2;4.82843;4.828427124746\n"
            "2;0;0;0;5;4;6.5;6.767828935632369\n");
  REQUIRE(import_movingai(map, scen, 2, opt, s, err));
  CHECK(s.optimum == 6.767828935632369);
  CHECK(s.goal[0] == 5 - 1e-4);
  CHECK(s.goal[1] == 4 - 1e-4);
  // The visibility graph on the nudged scene agrees: (0, 0) to (5, 4) round the corner (3, 1).
  opt.compute_optimum = true;
  SceneDesc exact;
  REQUIRE(import_movingai(map, scen, 2, opt, exact, err));
  CHECK(std::abs(exact.optimum - (std::sqrt(10.0) + std::sqrt(13.0))) < kNudgeError);

  // The scene text round-trips through the scene parser, optimum included.
  const std::string text = write_scene(s);
  CHECK(text.find("# optimum 6.767828935632369") != std::string::npos);
  SceneDesc back;
  REQUIRE(parse_scene(text, "round-trip", back, err));
  CHECK(back.optimum == s.optimum);
  CHECK(back.obstacles.size() == s.obstacles.size());
  CHECK(back.start[0] == s.start[0]);
  CHECK(back.goal[1] == s.goal[1]);
  CHECK(back.hi[0] == 5);

  // An explicit CSV that disagrees with the query is an error at the CSV row.
  const std::string bad = dir.write("bad.csv",
                                    "scen_line;sx;sy;gx;gy;euclid_opt_anya\n"
                                    "1;0;2;4;3;4.9\n");
  opt = MovingAiOptions{};
  opt.optimum_csv = bad;
  CHECK_FALSE(import_movingai(map, scen, 1, opt, s, err));
  CHECK(where(err) == bad + ":2");
  opt.optimum_csv = dir.root.string() + "/missing.csv";
  CHECK_FALSE(import_movingai(map, scen, 1, opt, s, err));
  CHECK(err.line == 0);
}

TEST_CASE("import movingai: errors name the file and line") {
  Scratch dir;
  GridMap m;
  std::vector<MovingAiQuery> qs;
  SceneError err;
  struct Case {
    const char* text;
    int line;
  };
  const Case maps[] = {
      {"", 1},
      {"tipe octile\nheight 1\nwidth 1\nmap\n.\n", 1},
      {"type octile\nheight x\nwidth 1\nmap\n.\n", 2},
      {"type octile\nheight 1\nwidth 0\nmap\n.\n", 3},
      {"type octile\nheight 1\nheight 1\nmap\n.\n", 3},
      {"type octile\nheight 1\nwidth 1\nmaps\n.\n", 4},
      {"type octile\nheight 2\nwidth 3\nmap\n...\n..\n", 6},
      {"type octile\nheight 3\nwidth 3\nmap\n...\n...\n", 6},
      {"type octile\nheight 1\nwidth 3\nmap\n...\n@@@\n", 6},
  };
  for (const Case& c : maps) {
    INFO(c.text);
    CHECK_FALSE(parse_movingai_map(c.text, "m.map", m, err));
    CHECK(err.line == c.line);
    CHECK(err.file == "m.map");
    CHECK_FALSE(err.message.empty());
  }
  CHECK(parse_movingai_map("type octile\r\nheight 1\r\nwidth 2\r\nmap\r\n.@\r\n\r\n", "crlf.map", m,
                           err));
  CHECK(m.is_blocked(1, 0));

  const Case scens[] = {
      {"", 1},
      {"versio 1\n", 1},
      {"version 1\n0\tm.map\t5\t4\t0\t2\t4\t2\n", 2},
      {"version 1\n0\tm.map\t5\t4\t0\t2\t4\t2\t1\n0\tm.map\t5\t4\tx\t2\t4\t2\t1\n", 3},
      {"version 1\n0\tm.map\t5\t4\t6\t2\t4\t2\t1\n", 2},
      {"version 1\n0\tm.map\t5\t4\t0\t2\t4\t2\tnan\n", 2},
      {"version 1\n0\tm.map\t5\t4\t0\t2\t4\t2\t1\n\n0\tm.map\t5\t4\t0\t2\t4\t2\t1\n", 3},
  };
  for (const Case& c : scens) {
    INFO(c.text);
    CHECK_FALSE(parse_movingai_scen(c.text, "m.scen", qs, err));
    CHECK(err.line == c.line);
  }

  const std::string map = dir.write("maps/small.map", kSmallMap);
  const std::string scen = dir.write("scen/small.map.scen", kSmallScen);
  const std::string wrong =
      dir.write("scen/wrong.map.scen", "version 1\n0\tx.map\t6\t4\t0\t0\t1\t1\t1\n");
  const std::string inside =
      dir.write("scen/inside.map.scen", "version 1\n0\tsmall.map\t5\t4\t2\t2\t0\t0\t1\n");
  SceneDesc s;
  const MovingAiOptions opt;
  CHECK_FALSE(import_movingai(map, scen, 3, opt, s, err));  // two queries only
  CHECK(where(err) == scen + ":3");
  CHECK_FALSE(import_movingai(map, scen, 0, opt, s, err));
  CHECK_FALSE(import_movingai(map, wrong, 1, opt, s, err));  // 6x4 query on a 5x4 map
  CHECK(where(err) == wrong + ":2");
  CHECK_FALSE(import_movingai(map, inside, 1, opt, s, err));  // (2, 2) touches no free cell
  CHECK(where(err) == inside + ":2");
  CHECK_FALSE(import_movingai(dir.root.string() + "/maps/none.map", scen, 1, opt, s, err));
  CHECK(err.line == 0);

  // The CLI: exit 2 on every one of these, 0 on a good import.
  auto run = [](std::vector<std::string> args) {
    std::vector<char*> argv;
    argv.reserve(args.size());
    for (std::string& a : args) argv.push_back(a.data());
    return cmd_import(static_cast<int>(argv.size()), argv.data());
  };
  CHECK(run({"import", "movingai", map, scen, "--query", "3"}) == 2);
  CHECK(run({"import", "movingai", map, scen, "--query", "0"}) == 2);
  CHECK(run({"import", "movingai", map, scen}) == 2);
  CHECK(run({"import", "movingai", map, "--query", "1"}) == 2);
  CHECK(run({"import", "nosuch", map, "--query", "1"}) == 2);
  CHECK(run({"import", "movingai", map, scen, "--query", "1", "--bogus"}) == 2);
  std::fflush(stdout);
  CHECK(run({"import", "movingai", map, scen, "--query", "1", "--exact"}) == 0);
  std::fflush(stdout);
}

TEST_CASE("merging covers the blocked cells of every benchmark map exactly") {
  const char* maps[] = {"arena",         "Berlin_0_256", "Denver_1_256", "AR0500SR",
                        "NewYork_1_512", "maze512-2-5",  "maze512-32-9", "random512-20-0"};
  for (const char* name : maps) {
    GridMap m;
    SceneError err;
    REQUIRE_MESSAGE(read_movingai_map(kData + "movingai/maps/" + name + ".map", m, err),
                    err.to_string());
    const std::vector<GridRect> rects = merge_blocked_cells(m);
    std::size_t cells = 0;
    for (std::uint8_t b : m.blocked) cells += b;
    std::printf("%-16s %dx%d: %7zu blocked cells -> %6zu boxes\n", name, m.width, m.height, cells,
                rects.size());
    CHECK(exact_cover(m, rects));
  }
}

TEST_CASE("the visibility graph reproduces euclid_opt_anya on imported MovingAI queries") {
  // A sample spread over each file; on random512-20-0 (36,598 boxes) short queries only, to keep
  // this Debug test quick, among them diagonal-gap starts (15, 116) and goals (3, 138). The full
  // sets agree too (12,350 queries, docs/benchmarks.md).
  struct Sample {
    const char* map;
    const char* scen;
    std::vector<int> queries;  // empty: `count` spread over the file
    int count;
  };
  const Sample samples[] = {
      {"arena", "arena.map.scen", {}, 8},
      {"Berlin_0_256", "Berlin_0_256.map.scen", {}, 8},
      {"maze512-32-9", "maze512-32-9.map.scen", {}, 8},
      {"random512-20-0", "random512-20-0.map.scen200", {3, 15, 22, 53, 116, 138}, 6}};
  int compared = 0;
  for (const Sample& sm : samples) {
    GridMap m;
    std::vector<MovingAiQuery> qs;
    SceneError err;
    const std::string map_path = kData + "movingai/maps/" + sm.map + ".map";
    const std::string scen_path = kData + "movingai/scen/" + sm.scen;
    REQUIRE_MESSAGE(read_movingai_map(map_path, m, err), err.to_string());
    REQUIRE_MESSAGE(read_movingai_scen(scen_path, qs, err), err.to_string());
    const std::string csv = default_anyangle_csv(map_path, scen_path);
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<GridRect> rects = merge_blocked_cells(m);
    const double none[2] = {0, 0};
    VisibilityGraph2d vg(grid_scene(m, rects, none, none));
    std::vector<int> pick = sm.queries;
    for (int i = 0; pick.size() < static_cast<std::size_t>(sm.count); ++i) {
      pick.push_back(1 + static_cast<int>(qs.size() * static_cast<std::size_t>(i) /
                                          static_cast<std::size_t>(sm.count)));
    }
    double worst = 0;
    for (const int k : pick) {
      const MovingAiQuery& q = qs[static_cast<std::size_t>(k) - 1];
      double expected = 0;
      REQUIRE_MESSAGE(read_anyangle_optimum(csv, q, expected, err), err.to_string());
      // The importer's nudges: the start into cell (sx, sy), a diagonal-gap goal into the
      // better of its two free cells.
      double s[2], g[2][2];
      REQUIRE(nudge_into_free_cell(m, q.sx, q.sy, kLatticeNudge, s));
      const int ng = nudge_choices(m, q.gx, q.gy, kLatticeNudge, g);
      REQUIRE(ng >= 1);
      double cost = std::numeric_limits<double>::infinity();
      for (int j = 0; j < ng; ++j) {
        cost = std::min(cost, vg.shortest_path({s[0], s[1]}, {g[j][0], g[j][1]}).cost);
      }
      INFO(sm.map << " query " << k << ": vg " << cost << " anya " << expected);
      CHECK(std::abs(cost - expected) <= kNudgeError + 1e-6);
      worst = std::max(worst, std::abs(cost - expected));
      ++compared;
    }
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf(
        "%-16s %6zu boxes, %6zu corner nodes: %zu queries, worst |vg - anya| %.2e, %.2f s\n",
        sm.map, rects.size(), vg.node_count(), pick.size(), worst, secs);
  }
  CHECK(compared == 30);

  // One query through the whole importer: the scene carries the CSV's value.
  SceneDesc s;
  SceneError err;
  REQUIRE(import_movingai(kData + "movingai/maps/arena.map", kData + "movingai/scen/arena.map.scen",
                          3, MovingAiOptions{}, s, err));
  CHECK(s.optimum == 3.162277660168);
  CHECK(s.start[0] == 1 + kLatticeNudge);
  CHECK(s.start[1] == 13 + kLatticeNudge);
  // A diagonal-gap goal, (180, 21): the default cell (180, 21) would give 157.8044; the
  // importer takes the other free cell, (179, 20), whose path is Anya's 157.5218.
  REQUIRE(import_movingai(kData + "movingai/maps/random512-20-0.map",
                          kData + "movingai/scen/random512-20-0.map.scen200", 138,
                          MovingAiOptions{}, s, err));
  CHECK(s.goal[0] == 180 - kLatticeNudge);
  CHECK(s.goal[1] == 21 - kLatticeNudge);
  CHECK(s.optimum == 157.521767287481);
  std::printf("random512-20-0 query 138 imported: %zu boxes\n", s.obstacles.size());
}

TEST_CASE("import ompl-circles") {
  const std::string obstacles = kData + "ompl/circle_obstacles.txt";
  const std::string queries = kData + "ompl/circle_queries.txt";
  SceneDesc s;
  SceneError err;
  REQUIRE_MESSAGE(import_ompl_circles(obstacles, queries, 1, s, err), err.to_string());
  CHECK(s.obstacles.size() == 70);
  CHECK(s.obstacles[0].kind == ShapeDesc::Kind::sphere);
  CHECK(s.start[0] == 42.3113);
  CHECK(s.goal[1] == 35.0738);
  CHECK(s.lo[0] == 5.0 - 3.0);   // disc 25 at x = 5, r = 3
  CHECK(s.lo[1] == -2.4 - 2.2);  // disc 64 at y = -2.4, r = 2.2
  REQUIRE(import_ompl_circles(obstacles, queries, 100, s, err));
  CHECK_FALSE(import_ompl_circles(obstacles, queries, 101, s, err));
  CHECK(err.file == queries);
  CHECK_FALSE(import_ompl_circles(obstacles, queries, 0, s, err));
  SceneDesc back;
  REQUIRE(parse_scene(write_scene(s), "circles", back, err));
  CHECK(back.obstacles.size() == 70);

  Scratch dir;
  const std::string bad = dir.write("bad.txt", "units\nx y r\n1 2 3 4\n2 5 x 1\n");
  CHECK_FALSE(import_ompl_circles(bad, queries, 1, s, err));
  CHECK(where(err) == bad + ":4");
  const std::string badq = dir.write("q.txt", "0 start: 1 2\n0 end: 3 4\n");
  CHECK_FALSE(import_ompl_circles(obstacles, badq, 1, s, err));
  CHECK(where(err) == badq + ":2");
}

TEST_CASE("import ppm: OMPL's mazes; the exact optimum against an 8-connected grid bound") {
  for (const char* name : {"normal", "thick"}) {
    SceneDesc s;
    SceneError err;
    REQUIRE_MESSAGE(import_ppm_maze(kData + "ompl/" + name + ".ppm", true, s, err),
                    err.to_string());
    std::printf("%-7s ppm: %zu boxes, start (%g, %g), goal (%g, %g), optimum %.6f\n", name,
                s.obstacles.size(), s.start[0], s.start[1], s.goal[0], s.goal[1], s.optimum);
    CHECK(s.hi[0] == 450);
    if (std::string(name) == "normal") {
      CHECK(s.start[0] == 166.5);
      CHECK(s.start[1] == 281.5);
      CHECK(s.goal[0] == 51.5);
      CHECK(s.goal[1] == 54.5);
    }
    // An independent bound: Dijkstra over free pixel centres, 8-connected without cutting a
    // blocked corner. Each such step is a free segment, so the result is >= the optimum, and
    // octile paths are at most 1.083 times longer than straight ones.
    GridMap m;
    m.width = 450;
    m.height = 450;
    constexpr std::size_t kCells = std::size_t{450} * 450;
    m.blocked.assign(kCells, 0);
    for (const ShapeDesc& o : s.obstacles) {
      for (int y = static_cast<int>(o.center[1] - o.size[1] / 2);
           y < static_cast<int>(o.center[1] + o.size[1] / 2); ++y) {
        for (int x = static_cast<int>(o.center[0] - o.size[0] / 2);
             x < static_cast<int>(o.center[0] + o.size[0] / 2); ++x) {
          m.blocked[static_cast<std::size_t>(y) * 450 + static_cast<std::size_t>(x)] = 1;
        }
      }
    }
    std::vector<double> d(kCells, std::numeric_limits<double>::infinity());
    using E = std::pair<double, int>;
    std::priority_queue<E, std::vector<E>, std::greater<>> open;
    const int from = static_cast<int>(s.start[1]) * 450 + static_cast<int>(s.start[0]);
    const int to = static_cast<int>(s.goal[1]) * 450 + static_cast<int>(s.goal[0]);
    d[static_cast<std::size_t>(from)] = 0;
    open.push({0, from});
    while (!open.empty()) {
      const auto [du, u] = open.top();
      open.pop();
      if (du > d[static_cast<std::size_t>(u)]) continue;
      if (u == to) break;
      const int ux = u % 450, uy = u / 450;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx == 0 && dy == 0) || m.is_blocked(ux + dx, uy + dy) || m.is_blocked(ux + dx, uy) ||
              m.is_blocked(ux, uy + dy)) {
            continue;
          }
          const int v = (uy + dy) * 450 + ux + dx;
          const double nd = du + ((dx != 0 && dy != 0) ? std::sqrt(2.0) : 1.0);
          if (nd < d[static_cast<std::size_t>(v)]) {
            d[static_cast<std::size_t>(v)] = nd;
            open.push({nd, v});
          }
        }
      }
    }
    const double grid = d[static_cast<std::size_t>(to)];
    std::printf("        8-connected grid bound %.6f (ratio %.4f)\n", grid, grid / s.optimum);
    CHECK(s.optimum <= grid + 1e-9);
    CHECK(grid <= 1.0824 * s.optimum + 2);
  }

  Scratch dir;
  SceneDesc s;
  SceneError err;
  const std::string p3 = dir.write("a.ppm", "P3\n2 2\n255\n");
  CHECK_FALSE(import_ppm_maze(p3, false, s, err));
  CHECK(err.line == 1);
  std::string pixels(std::size_t{12}, '\xff');  // 2 x 2 white pixels
  const std::string nored = dir.write("b.ppm", "P6\n# two by two\n2 2\n255\n" + pixels);
  CHECK_FALSE(import_ppm_maze(nored, false, s, err));
  CHECK(err.message.find("red") != std::string::npos);
  pixels[0] = '\xff', pixels[1] = 0, pixels[2] = 0;    // red at (0, 0)
  pixels[9] = 0, pixels[10] = '\xff', pixels[11] = 0;  // green at (1, 1)
  const std::string ok = dir.write("c.ppm", "P6\n2 2\n255\n" + pixels);
  REQUIRE(import_ppm_maze(ok, true, s, err));
  CHECK(s.obstacles.empty());
  CHECK(std::abs(s.optimum - std::sqrt(2.0)) < 1e-12);
  const std::string cut = dir.write("d.ppm", "P6\n2 2\n255\n" + pixels.substr(0, 7));
  CHECK_FALSE(import_ppm_maze(cut, false, s, err));
  CHECK(err.message.find("truncated") != std::string::npos);
}
