// Importers for MovingAI grid maps, OMPL's circle world and OMPL's PPM mazes (movingai.hpp).
#include "import/movingai.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>
#include <tuple>
#include <utility>

#include "optimum/visibility_graph.hpp"

namespace ibrrt::host {
namespace {

constexpr const char* kMovingAiSource =
    "source: N. Sturtevant, \"Benchmarks for Grid-Based Pathfinding\", IEEE TCIAIG 4(2), 2012 "
    "(Open Data Commons Attribution 1.0)";
constexpr const char* kOmplSource = "source: ompl/ompl (BSD-3-Clause)";
constexpr int kMaxGridSide = 1 << 15;

bool read_text(const std::string& path, std::string& text, SceneError& err) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    err = SceneError{path, 0, "cannot open the file"};
    return false;
  }
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) {
    err = SceneError{path, 0, "cannot read the file"};
    return false;
  }
  text = s.str();
  return true;
}

// Lines without their end-of-line characters.
std::vector<std::string_view> split_lines(const std::string& text) {
  std::vector<std::string_view> lines;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view l(text.data() + pos, end - pos);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    lines.push_back(l);
    pos = end + 1;
  }
  return lines;
}

std::vector<std::string_view> split_fields(std::string_view line, std::string_view separators) {
  std::vector<std::string_view> f;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && separators.find(line[i]) != std::string_view::npos) ++i;
    const std::size_t start = i;
    while (i < line.size() && separators.find(line[i]) == std::string_view::npos) ++i;
    if (i > start) f.push_back(line.substr(start, i - start));
  }
  return f;
}

bool to_int(std::string_view t, int& v) {
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

bool to_double(std::string_view t, double& v) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc() && r.ptr == t.data() + t.size() && std::isfinite(v);
}

bool blank(std::string_view l) { return l.find_first_not_of(" \t") == std::string_view::npos; }

std::string in_quotes(std::string_view t) { return "'" + std::string(t) + "'"; }

std::string file_name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

std::string format_number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

// The scene's own optimum by the visibility graph, or a note that there is no path.
void set_exact_optimum(SceneDesc& scene) {
  const double c = optimal_cost_2d(scene);
  if (std::isfinite(c)) {
    scene.optimum = c;
    scene.comments.push_back("the optimum is exact for this scene (visibility graph)");
  } else {
    scene.comments.push_back("no path joins start and goal (visibility graph)");
  }
}

}  // namespace

bool parse_movingai_map(const std::string& text, const std::string& name, GridMap& out,
                        SceneError& err) {
  out = GridMap{};
  const std::vector<std::string_view> lines = split_lines(text);
  auto fail = [&](std::size_t index, std::string message) {
    err = SceneError{name, static_cast<int>(index) + 1, std::move(message)};
    return false;
  };
  std::size_t at = 0;
  if (lines.empty()) return fail(0, "empty map file (expected 'type octile')");
  {
    const auto f = split_fields(lines[0], " \t");
    if (f.size() != 2 || f[0] != "type") {
      return fail(0, "bad map header: expected 'type octile', not " + in_quotes(lines[0]));
    }
  }
  at = 1;
  int height = -1, width = -1;
  while (at < lines.size() && (height < 0 || width < 0)) {
    const auto f = split_fields(lines[at], " \t");
    if (f.size() == 2 && (f[0] == "height" || f[0] == "width")) {
      int v = 0;
      if (!to_int(f[1], v) || v <= 0 || v > kMaxGridSide) {
        return fail(at, "bad map header: " + std::string(f[0]) + " " + in_quotes(f[1]) +
                            " is not a whole number in [1, " + std::to_string(kMaxGridSide) + "]");
      }
      int& slot = f[0] == "height" ? height : width;
      if (slot >= 0) return fail(at, "bad map header: duplicate '" + std::string(f[0]) + "'");
      slot = v;
      ++at;
      continue;
    }
    return fail(at,
                "bad map header: expected 'height N' and 'width N', not " + in_quotes(lines[at]));
  }
  if (height < 0 || width < 0) {
    return fail(lines.size() - 1, "bad map header: missing 'height N' or 'width N'");
  }
  if (at >= lines.size() ||
      split_fields(lines[at], " \t") != std::vector<std::string_view>{"map"}) {
    return fail(std::min(at, lines.size() - 1),
                "bad map header: expected 'map' before the rows" +
                    (at < lines.size() ? ", not " + in_quotes(lines[at]) : std::string()));
  }
  ++at;
  out.width = width;
  out.height = height;
  out.blocked.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  for (int y = 0; y < height; ++y, ++at) {
    if (at >= lines.size()) {
      return fail(lines.size() - 1, "the map has " + std::to_string(y) + " rows, the header says " +
                                        std::to_string(height));
    }
    const std::string_view row = lines[at];
    if (row.size() != static_cast<std::size_t>(width)) {
      return fail(at, "map row " + std::to_string(y) + " has " + std::to_string(row.size()) +
                          " cells, the header says width " + std::to_string(width));
    }
    for (int x = 0; x < width; ++x) {
      out.blocked[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                  static_cast<std::size_t>(x)] = row[static_cast<std::size_t>(x)] == '.' ? 0 : 1;
    }
  }
  for (; at < lines.size(); ++at) {
    if (!blank(lines[at])) {
      return fail(at, "extra line after the " + std::to_string(height) + " map rows");
    }
  }
  return true;
}

bool parse_movingai_scen(const std::string& text, const std::string& name,
                         std::vector<MovingAiQuery>& out, SceneError& err) {
  out.clear();
  const std::vector<std::string_view> lines = split_lines(text);
  auto fail = [&](std::size_t index, std::string message) {
    err = SceneError{name, static_cast<int>(index) + 1, std::move(message)};
    return false;
  };
  if (lines.empty()) return fail(0, "empty scenario file (expected 'version 1')");
  {
    const auto f = split_fields(lines[0], " \t");
    double v = 0;
    if (f.size() != 2 || f[0] != "version" || !to_double(f[1], v)) {
      return fail(0, "bad scenario header: expected 'version 1', not " + in_quotes(lines[0]));
    }
  }
  std::size_t last = lines.size();
  while (last > 1 && blank(lines[last - 1])) --last;
  for (std::size_t i = 1; i < last; ++i) {
    const std::string_view l = lines[i];
    // Fields are tab-separated (a map name may hold spaces); accept spaces when there are no tabs.
    const auto f = split_fields(l, l.find('\t') != std::string_view::npos ? "\t" : " ");
    if (f.size() != 9) {
      return fail(i, "bad query line: expected 9 fields 'bucket map W H sx sy gx gy opt', found " +
                         std::to_string(f.size()));
    }
    MovingAiQuery q;
    q.line = static_cast<int>(i) + 1;
    q.map = std::string(f[1]);
    int* ints[] = {&q.bucket, &q.width, &q.height, &q.sx, &q.sy, &q.gx, &q.gy};
    const char* names[] = {"bucket", "W", "H", "sx", "sy", "gx", "gy"};
    const std::size_t index[] = {0, 2, 3, 4, 5, 6, 7};
    for (std::size_t k = 0; k < 7; ++k) {
      if (!to_int(f[index[k]], *ints[k])) {
        return fail(i, std::string("bad query line: ") + names[k] + " " + in_quotes(f[index[k]]) +
                           " is not a whole number");
      }
    }
    if (!to_double(f[8], q.grid_optimum)) {
      return fail(i, "bad query line: opt " + in_quotes(f[8]) + " is not a number");
    }
    if (q.width <= 0 || q.height <= 0) return fail(i, "bad query line: W and H must be positive");
    for (const auto& [x, y, what] : {std::tuple{q.sx, q.sy, "start"}, {q.gx, q.gy, "goal"}}) {
      if (x < 0 || y < 0 || x > q.width || y > q.height) {
        return fail(i, std::string("bad query line: ") + what + " (" + std::to_string(x) + ", " +
                           std::to_string(y) + ") is outside the " + std::to_string(q.width) + "x" +
                           std::to_string(q.height) + " map");
      }
    }
    out.push_back(std::move(q));
  }
  return true;
}

bool read_movingai_map(const std::string& path, GridMap& out, SceneError& err) {
  std::string text;
  return read_text(path, text, err) && parse_movingai_map(text, path, out, err);
}

bool read_movingai_scen(const std::string& path, std::vector<MovingAiQuery>& out, SceneError& err) {
  std::string text;
  return read_text(path, text, err) && parse_movingai_scen(text, path, out, err);
}

std::vector<GridRect> merge_blocked_cells(const GridMap& map) {
  std::vector<GridRect> rects;
  std::vector<std::uint8_t> used(map.blocked.size(), 0);
  const auto w = static_cast<std::size_t>(map.width);
  auto free_to_take = [&](int x, int y) {
    const std::size_t i = static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x);
    return map.blocked[i] != 0 && used[i] == 0;
  };
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      if (!free_to_take(x, y)) continue;
      int rw = 1;
      while (x + rw < map.width && free_to_take(x + rw, y)) ++rw;
      int rh = 1;
      for (; y + rh < map.height; ++rh) {
        bool row = true;
        for (int k = 0; k < rw && row; ++k) row = free_to_take(x + k, y + rh);
        if (!row) break;
      }
      for (int j = 0; j < rh; ++j) {
        for (int k = 0; k < rw; ++k) {
          used[static_cast<std::size_t>(y + j) * w + static_cast<std::size_t>(x + k)] = 1;
        }
      }
      rects.push_back({x, y, rw, rh});
    }
  }
  return rects;
}

bool nudge_into_free_cell(const GridMap& map, int x, int y, double eps, double out[2]) {
  // The cell with (x, y) as its top-left corner first: the one the query names.
  const int dx[] = {0, -1, 0, -1};
  const int dy[] = {0, 0, -1, -1};
  for (int k = 0; k < 4; ++k) {
    if (map.is_blocked(x + dx[k], y + dy[k])) continue;
    out[0] = x + (dx[k] == 0 ? eps : -eps);
    out[1] = y + (dy[k] == 0 ? eps : -eps);
    return true;
  }
  return false;
}

int nudge_choices(const GridMap& map, int x, int y, double eps, double out[2][2]) {
  if (!nudge_into_free_cell(map, x, y, eps, out[0])) return 0;
  const bool nw = !map.is_blocked(x - 1, y - 1), ne = !map.is_blocked(x, y - 1);
  const bool sw = !map.is_blocked(x - 1, y), se = !map.is_blocked(x, y);
  if (se && nw && !ne && !sw) {  // out[0] is in (x, y)
    out[1][0] = x - eps;
    out[1][1] = y - eps;
    return 2;
  }
  if (ne && sw && !nw && !se) {  // out[0] is in (x - 1, y)
    out[1][0] = x + eps;
    out[1][1] = y - eps;
    return 2;
  }
  return 1;
}

SceneDesc grid_scene(const GridMap& map, const std::vector<GridRect>& rects, const double start[2],
                     const double goal[2]) {
  SceneDesc s;
  s.dim = 2;
  s.hi[0] = map.width;
  s.hi[1] = map.height;
  s.robot = SceneDesc::RobotKind::point;
  for (int i = 0; i < 2; ++i) {
    s.start[i] = start[i];
    s.goal[i] = goal[i];
  }
  s.obstacles.reserve(rects.size());
  for (const GridRect& r : rects) {
    ShapeDesc b;
    b.kind = ShapeDesc::Kind::box;
    b.center[0] = r.x + r.w / 2.0;
    b.center[1] = r.y + r.h / 2.0;
    b.size[0] = r.w;
    b.size[1] = r.h;
    s.obstacles.push_back(b);
  }
  return s;
}

std::string default_anyangle_csv(const std::string& map_path, const std::string& scen_path) {
  std::string map = file_name(map_path);
  if (map.size() > 4 && map.compare(map.size() - 4, 4, ".map") == 0) map.resize(map.size() - 4);
  const std::filesystem::path scen_dir = std::filesystem::path(scen_path).parent_path();
  return (scen_dir / ".." / "anyangle_optimal" / (map + ".anyangle.csv"))
      .lexically_normal()
      .string();
}

bool read_anyangle_optimum(const std::string& csv_path, const MovingAiQuery& query, double& value,
                           SceneError& err) {
  std::string text;
  if (!read_text(csv_path, text, err)) return false;
  const std::vector<std::string_view> lines = split_lines(text);
  auto fail = [&](std::size_t index, std::string message) {
    err = SceneError{csv_path, static_cast<int>(index) + 1, std::move(message)};
    return false;
  };
  const char* wanted[] = {"scen_line", "sx", "sy", "gx", "gy", "euclid_opt_anya"};
  std::size_t col[6] = {0, 0, 0, 0, 0, 0};
  bool header = false;
  std::size_t columns = 0;
  const int k = query.line - 1;  // the query's number, as the scen_line column counts
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (blank(lines[i]) || lines[i].front() == '#') continue;
    const auto f = split_fields(lines[i], ";");
    if (!header) {
      for (std::size_t c = 0; c < 6; ++c) {
        std::size_t j = 0;
        while (j < f.size() && f[j] != wanted[c]) ++j;
        if (j == f.size())
          return fail(i, std::string("bad CSV header: no '") + wanted[c] + "' column");
        col[c] = j;
      }
      columns = f.size();
      header = true;
      continue;
    }
    if (f.size() != columns) {
      return fail(i, "bad CSV row: " + std::to_string(f.size()) + " fields, the header has " +
                         std::to_string(columns));
    }
    int line = 0;
    if (!to_int(f[col[0]], line)) return fail(i, "bad CSV row: scen_line " + in_quotes(f[col[0]]));
    if (line != k) continue;
    int p[4];
    for (std::size_t c = 0; c < 4; ++c) {
      if (!to_int(f[col[c + 1]], p[c])) {
        return fail(i,
                    std::string("bad CSV row: ") + wanted[c + 1] + " " + in_quotes(f[col[c + 1]]));
      }
    }
    if (p[0] != query.sx || p[1] != query.sy || p[2] != query.gx || p[3] != query.gy) {
      return fail(i, "row for query " + std::to_string(k) + " joins (" + std::to_string(p[0]) +
                         ", " + std::to_string(p[1]) + ") and (" + std::to_string(p[2]) + ", " +
                         std::to_string(p[3]) + "), the query joins (" + std::to_string(query.sx) +
                         ", " + std::to_string(query.sy) + ") and (" + std::to_string(query.gx) +
                         ", " + std::to_string(query.gy) + ")");
    }
    if (!to_double(f[col[5]], value) || value < 0) {
      return fail(i, "bad CSV row: euclid_opt_anya " + in_quotes(f[col[5]]));
    }
    return true;
  }
  if (!header) return fail(lines.empty() ? 0 : lines.size() - 1, "no CSV header");
  return fail(lines.empty() ? 0 : lines.size() - 1,
              "no row for query " + std::to_string(k) + " (scen_line " + std::to_string(k) + ")");
}

bool import_movingai(const std::string& map_path, const std::string& scen_path, int query,
                     const MovingAiOptions& options, SceneDesc& out, SceneError& err) {
  GridMap map;
  std::vector<MovingAiQuery> queries;
  if (!read_movingai_map(map_path, map, err)) return false;
  if (!read_movingai_scen(scen_path, queries, err)) return false;
  if (query < 1 || static_cast<std::size_t>(query) > queries.size()) {
    err = SceneError{scen_path, queries.empty() ? 1 : queries.back().line,
                     "query " + std::to_string(query) + " is out of range (the file has " +
                         std::to_string(queries.size()) + " queries, counted from 1)"};
    return false;
  }
  const MovingAiQuery& q = queries[static_cast<std::size_t>(query) - 1];
  if (q.width != map.width || q.height != map.height) {
    err = SceneError{scen_path, q.line,
                     "the query is for a " + std::to_string(q.width) + "x" +
                         std::to_string(q.height) + " map, " + file_name(map_path) + " is " +
                         std::to_string(map.width) + "x" + std::to_string(map.height)};
    return false;
  }
  // As Anya, which computed euclid_opt_anya: a diagonal-gap start is left through cell (x, y)
  // only, a diagonal-gap goal is reached from either free cell (see movingai.hpp).
  double starts[2][2], goals[2][2];
  const int ns = nudge_into_free_cell(map, q.sx, q.sy, kLatticeNudge, starts[0]) ? 1 : 0;
  const int ng = nudge_choices(map, q.gx, q.gy, kLatticeNudge, goals);
  for (const auto& [x, y, count, what] :
       {std::tuple{q.sx, q.sy, ns, "start"}, std::tuple{q.gx, q.gy, ng, "goal"}}) {
    if (count == 0) {
      err = SceneError{scen_path, q.line,
                       std::string(what) + " (" + std::to_string(x) + ", " + std::to_string(y) +
                           ") is a corner of no free cell"};
      return false;
    }
  }
  const std::vector<GridRect> rects = merge_blocked_cells(map);
  std::size_t cells = 0;
  for (std::uint8_t b : map.blocked) cells += b;
  SceneDesc scene = grid_scene(map, rects, starts[0], goals[0]);
  double exact = -1;  // known when the nudges had to be chosen
  if (ng > 1) {
    VisibilityGraph2d vg(scene);
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < ns; ++i) {
      for (int j = 0; j < ng; ++j) {
        const double c =
            vg.shortest_path({starts[i][0], starts[i][1]}, {goals[j][0], goals[j][1]}).cost;
        if (c < best) {
          best = c;
          for (int k = 0; k < 2; ++k) {
            scene.start[k] = starts[i][k];
            scene.goal[k] = goals[j][k];
          }
        }
      }
    }
    if (std::isfinite(best)) exact = best;
  }
  scene.name = file_name(map_path) + " query " + std::to_string(query);
  scene.comments.push_back("MovingAI " + file_name(map_path) + ", query " + std::to_string(query) +
                           " (" + file_name(scen_path) + " line " + std::to_string(q.line) +
                           "): lattice start (" + std::to_string(q.sx) + ", " +
                           std::to_string(q.sy) + "), goal (" + std::to_string(q.gx) + ", " +
                           std::to_string(q.gy) + ")");
  scene.comments.push_back("cell (x, y) = [x, x+1] x [y, y+1], y the row from the top; " +
                           std::to_string(cells) + " blocked cells merged into " +
                           std::to_string(rects.size()) + " boxes");
  scene.comments.push_back("start and goal nudged by " + format_number(kLatticeNudge) +
                           " into a free cell: the optimum moves by at most 2*sqrt(2)*" +
                           format_number(kLatticeNudge));
  if (ng > 1) {
    scene.comments.push_back(
        "the goal is a diagonal gap: nudged into the free cell of the "
        "shorter path");
  }
  scene.comments.push_back(kMovingAiSource);

  std::string csv = options.optimum_csv;
  const bool explicit_csv = !csv.empty();
  if (!explicit_csv) csv = default_anyangle_csv(map_path, scen_path);
  std::error_code ec;
  if (!options.compute_optimum && (explicit_csv || std::filesystem::exists(csv, ec))) {
    double value = 0;
    if (!read_anyangle_optimum(csv, q, value, err)) return false;
    scene.optimum = value;
    scene.comments.push_back(
        "the optimum is euclid_opt_anya (Anya, Harabor et al. 2016, for the "
        "lattice points) from " +
        file_name(csv));
  } else if (exact >= 0) {
    scene.optimum = exact;
    scene.comments.push_back("the optimum is exact for this scene (visibility graph)");
  } else {
    set_exact_optimum(scene);
  }
  out = std::move(scene);
  return true;
}

bool import_ompl_circles(const std::string& obstacles_path, const std::string& queries_path,
                         int query, SceneDesc& out, SceneError& err) {
  std::string text;
  if (!read_text(obstacles_path, text, err)) return false;
  SceneDesc scene;
  scene.dim = 2;
  scene.robot = SceneDesc::RobotKind::point;
  const std::vector<std::string_view> lines = split_lines(text);
  constexpr double inf = std::numeric_limits<double>::infinity();
  double lo[2] = {inf, inf}, hi[2] = {-inf, -inf};
  for (std::size_t i = 2; i < lines.size(); ++i) {  // as OMPL's Circles2D: two header lines
    if (blank(lines[i])) continue;
    const auto f = split_fields(lines[i], " \t");
    double v[3];
    int id = 0;
    if (f.size() != 4 || !to_int(f[0], id) || !to_double(f[1], v[0]) || !to_double(f[2], v[1]) ||
        !to_double(f[3], v[2])) {
      err = SceneError{obstacles_path, static_cast<int>(i) + 1,
                       "bad disc line: expected 'id x y r', not " + in_quotes(lines[i])};
      return false;
    }
    if (!(v[2] > 0)) {
      err = SceneError{obstacles_path, static_cast<int>(i) + 1, "disc radius must be positive"};
      return false;
    }
    ShapeDesc d;
    d.kind = ShapeDesc::Kind::sphere;
    d.center[0] = v[0];
    d.center[1] = v[1];
    d.radius = v[2];
    scene.obstacles.push_back(d);
    for (int k = 0; k < 2; ++k) {
      lo[k] = std::min(lo[k], v[k] - v[2]);
      hi[k] = std::max(hi[k], v[k] + v[2]);
    }
  }
  if (scene.obstacles.empty()) {
    err = SceneError{obstacles_path, static_cast<int>(lines.size()),
                     "no discs after the two header lines"};
    return false;
  }
  for (int k = 0; k < 2; ++k) {
    scene.lo[k] = lo[k];
    scene.hi[k] = hi[k];
  }

  if (!read_text(queries_path, text, err)) return false;
  const std::vector<std::string_view> qlines = split_lines(text);
  struct Pair {
    double start[2], goal[2];
    int start_line, goal_line;
  };
  std::vector<Pair> pairs;
  bool want_goal = false;
  int last_line = 1;
  for (std::size_t i = 0; i < qlines.size(); ++i) {
    if (blank(qlines[i])) continue;
    last_line = static_cast<int>(i) + 1;
    const auto f = split_fields(qlines[i], " \t");
    const char* expected = want_goal ? "goal:" : "start:";
    double x = 0, y = 0;
    int id = 0;
    if (f.size() != 4 || !to_int(f[0], id) || f[1] != expected || !to_double(f[2], x) ||
        !to_double(f[3], y)) {
      err = SceneError{queries_path, last_line,
                       std::string("bad query line: expected 'i ") + expected + " x y', not " +
                           in_quotes(qlines[i])};
      return false;
    }
    if (!want_goal) {
      pairs.push_back(Pair{{x, y}, {0, 0}, last_line, 0});
    } else {
      pairs.back().goal[0] = x;
      pairs.back().goal[1] = y;
      pairs.back().goal_line = last_line;
    }
    want_goal = !want_goal;
  }
  if (want_goal) {
    err = SceneError{queries_path, last_line, "the last start has no goal line"};
    return false;
  }
  if (query < 1 || static_cast<std::size_t>(query) > pairs.size()) {
    err = SceneError{queries_path, last_line,
                     "query " + std::to_string(query) + " is out of range (the file has " +
                         std::to_string(pairs.size()) + " start/goal pairs, counted from 1)"};
    return false;
  }
  const Pair& q = pairs[static_cast<std::size_t>(query) - 1];
  for (const auto& [p, at, what] :
       {std::tuple{q.start, q.start_line, "start"}, std::tuple{q.goal, q.goal_line, "goal"}}) {
    if (p[0] < lo[0] || p[0] > hi[0] || p[1] < lo[1] || p[1] > hi[1]) {
      err = SceneError{queries_path, at,
                       std::string(what) + " (" + format_number(p[0]) + ", " + format_number(p[1]) +
                           ") is outside the discs' bounding box"};
      return false;
    }
  }
  for (int k = 0; k < 2; ++k) {
    scene.start[k] = q.start[k];
    scene.goal[k] = q.goal[k];
  }
  scene.name = file_name(obstacles_path) + " query " + std::to_string(query);
  scene.comments.push_back("OMPL 2D circles: " + std::to_string(scene.obstacles.size()) +
                           " discs (" + file_name(obstacles_path) + "), query " +
                           std::to_string(query) + " of " + file_name(queries_path) + " (id " +
                           std::to_string(query - 1) + ")");
  scene.comments.push_back(
      "bounds: the discs' bounding box, as OMPL's Circles2D; OMPL's discs are "
      "open, these closed (the same infimum)");
  scene.comments.push_back(std::string(kOmplSource) + ", tests/resources");
  out = std::move(scene);
  return true;
}

bool import_ppm_maze(const std::string& path, bool compute_optimum, SceneDesc& out,
                     SceneError& err) {
  std::string data;
  if (!read_text(path, data, err)) return false;
  // Header: P6, width, height, maxval, separated by whitespace and '#' comments, then one byte.
  std::size_t at = 0;
  int line = 1;
  std::string tokens[4];
  for (int t = 0; t < 4; ++t) {
    for (;;) {
      while (at < data.size() && std::isspace(static_cast<unsigned char>(data[at]))) {
        if (data[at] == '\n') ++line;
        ++at;
      }
      if (at < data.size() && data[at] == '#') {
        while (at < data.size() && data[at] != '\n') ++at;
        continue;
      }
      break;
    }
    const std::size_t start = at;
    while (at < data.size() && !std::isspace(static_cast<unsigned char>(data[at]))) ++at;
    tokens[t] = data.substr(start, at - start);
  }
  int w = 0, h = 0, maxval = 0;
  if (tokens[0] != "P6") {
    err = SceneError{
        path, 1, "not a binary PPM: the magic number is " + in_quotes(tokens[0]) + ", not 'P6'"};
    return false;
  }
  if (!to_int(tokens[1], w) || !to_int(tokens[2], h) || w <= 0 || h <= 0 || w > kMaxGridSide ||
      h > kMaxGridSide) {
    err = SceneError{path, line,
                     "bad PPM size " + in_quotes(tokens[1]) + " x " + in_quotes(tokens[2])};
    return false;
  }
  if (!to_int(tokens[3], maxval) || maxval != 255) {
    err = SceneError{path, line,
                     "PPM maxval " + in_quotes(tokens[3]) + " is not supported (only 255)"};
    return false;
  }
  ++at;  // the single whitespace byte before the pixels
  const std::size_t need = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3;
  if (data.size() < at + need) {
    err = SceneError{path, line,
                     "truncated PPM: " + std::to_string(data.size() - std::min(data.size(), at)) +
                         " pixel bytes, " + std::to_string(need) + " expected"};
    return false;
  }
  GridMap map;
  map.width = w;
  map.height = h;
  map.blocked.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
  int red = 0, green = 0;
  double start[2] = {0, 0}, goal[2] = {0, 0};
  for (std::size_t i = 0; i < map.blocked.size(); ++i) {
    const auto r = static_cast<unsigned char>(data[at + 3 * i]);
    const auto g = static_cast<unsigned char>(data[at + 3 * i + 1]);
    const auto b = static_cast<unsigned char>(data[at + 3 * i + 2]);
    const std::size_t column = i % static_cast<std::size_t>(w),
                      row = i / static_cast<std::size_t>(w);
    const double x = static_cast<double>(column) + 0.5;  // the pixel's centre
    const double y = static_cast<double>(row) + 0.5;
    if (r == 0 && g == 0 && b == 0) map.blocked[i] = 1;
    if (r == 255 && g == 0 && b == 0) {
      ++red;
      start[0] = x;
      start[1] = y;
    }
    if (r == 0 && g == 255 && b == 0) {
      ++green;
      goal[0] = x;
      goal[1] = y;
    }
  }
  if (red != 1 || green != 1) {
    err = SceneError{
        path, line,
        "expected one red (255, 0, 0) start pixel and one green (0, 255, 0) goal pixel, found " +
            std::to_string(red) + " and " + std::to_string(green)};
    return false;
  }
  const std::vector<GridRect> rects = merge_blocked_cells(map);
  SceneDesc scene = grid_scene(map, rects, start, goal);
  scene.name = file_name(path);
  scene.comments.push_back("OMPL maze " + file_name(path) + ": " + std::to_string(w) + "x" +
                           std::to_string(h) +
                           " pixels, pixel (x, y) = [x, x+1] x [y, y+1], y the "
                           "row from the top; black pixels merged into " +
                           std::to_string(rects.size()) + " boxes");
  scene.comments.push_back(
      "start and goal: centres of the red and green pixels; the border is a "
      "wall (OMPL's demo wraps the maze onto a torus instead)");
  scene.comments.push_back(std::string(kOmplSource) + ", demos/constraint/mazes");
  if (compute_optimum) {
    set_exact_optimum(scene);
  }
  out = std::move(scene);
  return true;
}

}  // namespace ibrrt::host
