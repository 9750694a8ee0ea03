#include "report/svg.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <unordered_map>

namespace ibrrt::host {
namespace {

constexpr double kPanelPixels = 800;  // the longest side of the scene
constexpr double kMargin = 10;
constexpr double kLabelHeight = 18;  // 3D only: the view names above the panels
constexpr double kGap = 20;          // 3D only: between the two views
constexpr const char* kTreeColour[2] = {"#1f77b4", "#ff7f0e"};
constexpr double kCaptionLine = 16;  // a partial drawing's caption: two lines under the views
// Room kept at the end of a line for what closes its element ("\"/>" and the newline).
constexpr std::size_t kLineSlack = 8;

using P2 = std::array<double, 2>;

// Two decimals, without trailing zeros ("12.5", "-3", "0").
void put(std::string& s, double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", v);
  std::string_view t(buf);
  if (t.find('.') != std::string_view::npos) {
    while (t.back() == '0') t.remove_suffix(1);
    if (t.back() == '.') t.remove_suffix(1);
  }
  if (t == "-0") t = "0";
  s += t;
}

std::string num(double v) {
  std::string s;
  put(s, v);
  return s;
}

// Appends token to s (after a space unless first), or after a newline when the current line
// would pass kSvgMaxLine: for lists inside an attribute value, where a newline is whitespace.
void append_wrapped(std::string& s, const std::string& token, bool first) {
  const std::size_t newline = s.rfind('\n');
  const std::size_t line = newline == std::string::npos ? s.size() : s.size() - newline - 1;
  if (line + 1 + token.size() + kLineSlack > kSvgMaxLine) {
    s += '\n';
  } else if (!first) {
    s += ' ';
  }
  s += token;
}

std::string point_token(const std::array<double, 2>& p) {
  std::string t;
  put(t, p[0]);
  t += ',';
  put(t, p[1]);
  return t;
}

// 1234567 -> "1,234,567".
std::string grouped(std::size_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

std::string xml_escape(const std::string& t) {
  std::string out;
  for (const char c : t) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Andrew's monotone chain; returns the hull counter-clockwise without repeating the first point.
std::vector<P2> convex_hull(std::vector<P2> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  auto cross = [](const P2& o, const P2& a, const P2& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<P2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// One orthographic view: scene axes (u, v) to pixels, v pointing up.
struct View {
  int u = 0, v = 1;
  double lo_u = 0, hi_v = 0, scale = 1, ox = 0, oy = 0;
  double width = 0, height = 0;
  const char* label = nullptr;

  P2 map(const double* p) const { return {ox + (p[u] - lo_u) * scale, oy + (hi_v - p[v]) * scale}; }
};

void polygon(std::string& s, const std::vector<P2>& pts) {
  s += "<polygon points=\"";
  for (std::size_t i = 0; i < pts.size(); ++i) append_wrapped(s, point_token(pts[i]), i == 0);
  s += "\"/>\n";
}

void circle(std::string& s, const P2& c, double r, const char* attrs) {
  s += "<circle cx=\"" + num(c[0]) + "\" cy=\"" + num(c[1]) + "\" r=\"" + num(r) + "\" " + attrs +
       "/>\n";
}

// The corners of a (possibly rotated) box in scene coordinates.
std::vector<std::array<double, 3>> box_corners(const double* c, const double* size,
                                               const double* rot, int dim) {
  std::vector<std::array<double, 3>> out;
  const int n = 1 << dim;
  for (int k = 0; k < n; ++k) {
    double local[3] = {0, 0, 0};
    for (int i = 0; i < dim; ++i) local[i] = ((k >> i) & 1 ? 0.5 : -0.5) * size[i];
    std::array<double, 3> p = {c[0], c[1], c[2]};
    for (int i = 0; i < dim; ++i) {
      for (int j = 0; j < dim; ++j) p[static_cast<std::size_t>(i)] += rot[i * 3 + j] * local[j];
    }
    out.push_back(p);
  }
  return out;
}

void draw_obstacle(std::string& s, const ShapeDesc& o, int dim, const View& view) {
  switch (o.kind) {
    case ShapeDesc::Kind::box: {
      double lo[3], hi[3];
      for (int i = 0; i < 3; ++i) {
        lo[i] = o.center[i] - o.size[i] / 2;
        hi[i] = o.center[i] + o.size[i] / 2;
      }
      // Top-left pixel corner: low u, high v.
      double corner[3] = {lo[0], lo[1], lo[2]};
      corner[view.v] = hi[view.v];
      const P2 p = view.map(corner);
      s += "<rect x=\"" + num(p[0]) + "\" y=\"" + num(p[1]) + "\" width=\"" +
           num(o.size[view.u] * view.scale) + "\" height=\"" + num(o.size[view.v] * view.scale) +
           "\"/>\n";
      break;
    }
    case ShapeDesc::Kind::oriented_box: {
      std::vector<P2> pts;
      for (const auto& c : box_corners(o.center, o.size, o.rotation, dim))
        pts.push_back(view.map(c.data()));
      polygon(s, convex_hull(pts));
      break;
    }
    case ShapeDesc::Kind::sphere:
      circle(s, view.map(o.center), o.radius * view.scale, "");
      break;
    case ShapeDesc::Kind::capsule: {
      // A capsule's orthographic projection is the 2D capsule of the projected segment.
      const P2 a = view.map(o.a), b = view.map(o.b);
      s += "<line x1=\"" + num(a[0]) + "\" y1=\"" + num(a[1]) + "\" x2=\"" + num(b[0]) +
           "\" y2=\"" + num(b[1]) + "\" stroke=\"#666\" stroke-linecap=\"round\" stroke-width=\"" +
           num(2 * o.radius * view.scale) + "\"/>\n";
      break;
    }
    case ShapeDesc::Kind::cylinder: {
      // The hull of its two cap circles, 48 points each (a drawing, not a collision test).
      const double d[3] = {o.b[0] - o.a[0], o.b[1] - o.a[1], o.b[2] - o.a[2]};
      const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      const double u[3] = {d[0] / len, d[1] / len, d[2] / len};
      const int least = std::fabs(u[0]) <= std::fabs(u[1]) && std::fabs(u[0]) <= std::fabs(u[2])
                            ? 0
                            : (std::fabs(u[1]) <= std::fabs(u[2]) ? 1 : 2);
      double e[3] = {0, 0, 0};
      e[least] = 1;
      double v[3] = {u[1] * e[2] - u[2] * e[1], u[2] * e[0] - u[0] * e[2],
                     u[0] * e[1] - u[1] * e[0]};
      const double vn = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      for (double& x : v) x /= vn;
      const double w[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                           u[0] * v[1] - u[1] * v[0]};
      std::vector<P2> pts;
      for (const double* cap : {o.a, o.b}) {
        for (int k = 0; k < 48; ++k) {
          const double t = 2 * 3.14159265358979 * k / 48;
          double p[3];
          for (int i = 0; i < 3; ++i)
            p[i] = cap[i] + o.radius * (std::cos(t) * v[i] + std::sin(t) * w[i]);
          pts.push_back(view.map(p));
        }
      }
      polygon(s, convex_hull(pts));
      break;
    }
    case ShapeDesc::Kind::polytope: {
      std::vector<P2> pts;
      for (std::size_t i = 0; i + static_cast<std::size_t>(dim) <= o.vertices.size();
           i += static_cast<std::size_t>(dim)) {
        double p[3] = {0, 0, 0};
        for (int k = 0; k < dim; ++k) p[k] = o.vertices[i + static_cast<std::size_t>(k)];
        pts.push_back(view.map(p));
      }
      polygon(s, convex_hull(pts));
      break;
    }
  }
}

void draw_robot(std::string& s, const SceneDesc& scene, const double* at, const View& view,
                const char* colour) {
  const std::string outline =
      std::string("fill=\"none\" stroke=\"") + colour + "\" stroke-width=\"1\"";
  if (scene.robot == SceneDesc::RobotKind::sphere) {
    circle(s, view.map(at), scene.robot_radius * view.scale, outline.c_str());
  } else if (scene.robot == SceneDesc::RobotKind::box) {
    double corner[3] = {at[0], at[1], at[2]};
    corner[view.u] -= scene.robot_size[view.u] / 2;
    corner[view.v] += scene.robot_size[view.v] / 2;
    const P2 p = view.map(corner);
    s += "<rect x=\"" + num(p[0]) + "\" y=\"" + num(p[1]) + "\" width=\"" +
         num(scene.robot_size[view.u] * view.scale) + "\" height=\"" +
         num(scene.robot_size[view.v] * view.scale) + "\" " + outline + "/>\n";
  }
  const std::string marker = std::string("fill=\"") + colour + "\"";
  circle(s, view.map(at), 4, marker.c_str());
}

// Which tree edges are drawn (svg.hpp): all of them, or a documented subset.
struct EdgeRef {
  int tree;
  std::size_t index;  // the edge's first double in edges[tree] is at 6 * index
};

struct EdgeChoice {
  std::vector<std::size_t> drawn[2];  // per tree, ascending
  bool partial = false;
  std::size_t total = 0, near = 0, near_drawn = 0, far = 0, far_drawn = 0;
  double near_distance = 0;
};

// m of the refs at positions floor(i L / m), i = 0 .. m-1: evenly spread, in their order.
void even_sample(const std::vector<EdgeRef>& refs, std::size_t m, EdgeChoice& c) {
  const std::size_t l = refs.size();
  for (std::size_t i = 0; i < m; ++i) {
    const EdgeRef& r = refs[static_cast<std::size_t>(static_cast<unsigned long long>(i) * l / m)];
    c.drawn[r.tree].push_back(r.index);
  }
}

// Points every near / 2 along the path, bucketed in cells of side `near`, so "an end within
// `near` of one of them" looks at 3^Dim cells.
class PathNeighbourhood {
 public:
  PathNeighbourhood(const SceneDesc& scene, const std::vector<double>& path, double near)
      : dim_(scene.dim), near_(near) {
    for (int i = 0; i < 3; ++i) lo_[i] = i < dim_ ? scene.lo[i] : 0;
    for (std::size_t i = 0; i + 3 <= path.size(); i += 3) {
      const double* a = &path[i];
      const double* b = i + 6 <= path.size() ? &path[i + 3] : a;
      const double len = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
                                   (b[2] - a[2]) * (b[2] - a[2]));
      const auto steps = static_cast<long long>(std::ceil(len / (near / 2)));
      for (long long k = 0; k <= steps; ++k) {
        const double t = steps > 0 ? static_cast<double>(k) / static_cast<double>(steps) : 0;
        const std::array<double, 3> p = {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]),
                                         a[2] + t * (b[2] - a[2])};
        cells_[key(cell(p.data()))].push_back(p);
      }
    }
  }

  bool near(const double* p) const {
    const std::array<long long, 3> c = cell(p);
    const long long reach[3] = {1, 1, dim_ == 3 ? 1 : 0};
    for (long long dx = -reach[0]; dx <= reach[0]; ++dx) {
      for (long long dy = -reach[1]; dy <= reach[1]; ++dy) {
        for (long long dz = -reach[2]; dz <= reach[2]; ++dz) {
          const auto it = cells_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == cells_.end()) continue;
          for (const auto& q : it->second) {
            const double d2 = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                              (p[2] - q[2]) * (p[2] - q[2]);
            if (d2 <= near_ * near_) return true;
          }
        }
      }
    }
    return false;
  }

 private:
  std::array<long long, 3> cell(const double* p) const {
    std::array<long long, 3> c = {0, 0, 0};
    for (int i = 0; i < dim_; ++i) {
      c[static_cast<std::size_t>(i)] = static_cast<long long>(std::floor((p[i] - lo_[i]) / near_));
    }
    return c;
  }
  // Cells of points in the bounds are 0 .. 1 / kSvgNearShare per axis: 20 bits each suffice.
  static std::int64_t key(const std::array<long long, 3>& c) {
    return ((c[0] + 8) << 42) ^ ((c[1] + 8) << 21) ^ (c[2] + 8);
  }

  int dim_;
  double near_;
  double lo_[3] = {0, 0, 0};
  std::unordered_map<std::int64_t, std::vector<std::array<double, 3>>> cells_;
};

EdgeChoice choose_edges(const SvgDrawing& d, double longest) {
  EdgeChoice c;
  const std::size_t counts[2] = {d.edges[0].size() / 6, d.edges[1].size() / 6};
  c.total = counts[0] + counts[1];
  if (d.max_edges == 0 || c.total <= d.max_edges) {
    for (int t = 0; t < 2; ++t) {
      for (std::size_t i = 0; i < counts[t]; ++i) c.drawn[t].push_back(i);
    }
    return c;
  }
  c.partial = true;
  c.near_distance = kSvgNearShare * longest;
  const PathNeighbourhood around(*d.scene, d.path, c.near_distance);
  std::vector<EdgeRef> near, far;
  for (int t = 0; t < 2; ++t) {
    for (std::size_t i = 0; i < counts[t]; ++i) {
      const double* e = &d.edges[t][6 * i];
      const bool close = !d.path.empty() && (around.near(e) || around.near(e + 3));
      (close ? near : far).push_back({t, i});
    }
  }
  const std::size_t budget = d.max_edges;
  // Near edges get half the budget, or more when the others need less.
  c.near = near.size();
  c.far = far.size();
  c.near_drawn = std::min(c.near, std::max(budget / 2, budget - std::min(budget, c.far)));
  c.far_drawn = std::min(c.far, budget - c.near_drawn);
  even_sample(near, c.near_drawn, c);
  even_sample(far, c.far_drawn, c);
  for (int t = 0; t < 2; ++t) std::sort(c.drawn[t].begin(), c.drawn[t].end());
  return c;
}

// The two caption lines of a partial drawing (also the end of its title).
std::array<std::string, 2> caption(const EdgeChoice& c) {
  const std::size_t drawn = c.near_drawn + c.far_drawn;
  std::array<std::string, 2> lines;
  lines[0] = "Trees drawn in part: " + grouped(drawn) + " of " + grouped(c.total) +
             " edges (ibrrt draws at most this many; the best path is whole)";
  const std::string within = "within " + num(c.near_distance) + " of the best path";
  lines[1] = (c.near_drawn == c.near ? "all " + grouped(c.near) + " edges with an end " + within
                                     : "an even sample of " + grouped(c.near_drawn) + " of the " +
                                           grouped(c.near) + " edges with an end " + within) +
             ", " +
             (c.far_drawn == c.far ? "all " + grouped(c.far) + " others"
                                   : "an even sample of " + grouped(c.far_drawn) +
                                         " of the other " + grouped(c.far));
  return lines;
}

void draw_view(std::string& s, const SvgDrawing& d, const EdgeChoice& choice, const View& view) {
  const SceneDesc& scene = *d.scene;
  s += "<rect x=\"" + num(view.ox) + "\" y=\"" + num(view.oy) + "\" width=\"" + num(view.width) +
       "\" height=\"" + num(view.height) + "\" fill=\"#fcfcfc\" stroke=\"#888\"/>\n";
  if (view.label != nullptr) {
    s += "<text x=\"" + num(view.ox) + "\" y=\"" + num(view.oy - 5) +
         "\" font-family=\"sans-serif\" font-size=\"13\">" + view.label + "</text>\n";
  }
  s += "<g fill=\"#666\">\n";
  for (const ShapeDesc& o : scene.obstacles) draw_obstacle(s, o, scene.dim, view);
  s += "</g>\n";
  // Each tree as <path> elements of one line each, a new one before a line would pass the bound.
  for (int t = 0; t < 2; ++t) {
    const std::vector<double>& e = d.edges[t];
    const std::string open = std::string("<path fill=\"none\" stroke=\"") + kTreeColour[t] +
                             "\" stroke-width=\"0.5\" d=\"";
    std::string line, edge;
    for (const std::size_t i : choice.drawn[t]) {
      const P2 a = view.map(&e[6 * i]), b = view.map(&e[6 * i + 3]);
      edge = "M";
      put(edge, a[0]);
      edge += ' ';
      put(edge, a[1]);
      edge += 'L';
      put(edge, b[0]);
      edge += ' ';
      put(edge, b[1]);
      if (!line.empty() && line.size() + edge.size() + kLineSlack > kSvgMaxLine) {
        s += line + "\"/>\n";
        line.clear();
      }
      if (line.empty()) line = open;
      line += edge;
    }
    if (!line.empty()) s += line + "\"/>\n";
  }
  if (d.path.size() >= 6) {
    s += "<polyline fill=\"none\" stroke=\"#d62728\" stroke-width=\"3\" "
         "stroke-linejoin=\"round\" points=\"";
    for (std::size_t i = 0; i + 3 <= d.path.size(); i += 3) {
      append_wrapped(s, point_token(view.map(&d.path[i])), i == 0);
    }
    s += "\"/>\n";
  }
  draw_robot(s, scene, scene.start, view, "#2ca02c");
  draw_robot(s, scene, scene.goal, view, "#9467bd");
}

}  // namespace

std::string render_svg(const SvgDrawing& d) {
  const SceneDesc& scene = *d.scene;
  double longest = 0;
  for (int i = 0; i < scene.dim; ++i) longest = std::max(longest, scene.hi[i] - scene.lo[i]);
  const double scale = longest > 0 ? kPanelPixels / longest : 1;

  std::vector<View> views;
  auto make = [&](int u, int v, double ox, double oy, const char* label) {
    View w;
    w.u = u;
    w.v = v;
    w.lo_u = scene.lo[u];
    w.hi_v = scene.hi[v];
    w.scale = scale;
    w.ox = ox;
    w.oy = oy;
    w.width = (scene.hi[u] - scene.lo[u]) * scale;
    w.height = (scene.hi[v] - scene.lo[v]) * scale;
    w.label = label;
    return w;
  };
  if (scene.dim == 2) {
    views.push_back(make(0, 1, kMargin, kMargin, nullptr));
  } else {
    views.push_back(make(0, 1, kMargin, kMargin + kLabelHeight, "top view (x right, y up)"));
    views.push_back(make(0, 2, kMargin + views[0].width + kGap, kMargin + kLabelHeight,
                         "side view (x right, z up)"));
  }
  double width = 0, height = 0;
  for (const View& v : views) {
    width = std::max(width, v.ox + v.width + kMargin);
    height = std::max(height, v.oy + v.height + kMargin);
  }
  const EdgeChoice choice = choose_edges(d, longest);
  const double views_height = height;
  std::array<std::string, 2> lines;
  if (choice.partial) {
    lines = caption(choice);
    height += 2 * kCaptionLine;
  }

  std::string s;
  const std::size_t drawn = choice.drawn[0].size() + choice.drawn[1].size();
  s.reserve(4096 + drawn * 36 * views.size());
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width) + "\" height=\"" +
       num(height) + "\" viewBox=\"0 0 " + num(width) + " " + num(height) + "\">\n";
  s += "<title>" + xml_escape(scene.name);
  if (choice.partial) s += ". " + lines[0] + ": " + lines[1];
  s += "</title>\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (const View& v : views) draw_view(s, d, choice, v);
  for (std::size_t k = 0; choice.partial && k < lines.size(); ++k) {
    s += "<text x=\"" + num(kMargin) + "\" y=\"" +
         num(views_height + kCaptionLine * static_cast<double>(k + 1) - 4) +
         "\" font-family=\"sans-serif\" font-size=\"11\">" + xml_escape(lines[k]) + "</text>\n";
  }
  s += "</svg>\n";
  return s;
}

bool write_svg(const std::string& file, const SvgDrawing& drawing, std::string& err) {
  std::ofstream out(file, std::ios::binary);
  if (!out) {
    err = "cannot write '" + file + "'";
    return false;
  }
  out << render_svg(drawing);
  out.close();
  if (!out) {
    err = "cannot write '" + file + "'";
    return false;
  }
  return true;
}

}  // namespace ibrrt::host
