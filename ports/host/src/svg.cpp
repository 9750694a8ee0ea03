#include "svg.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace ibrrt::host {
namespace {

constexpr double kPanelPixels = 800;  // the longest side of the scene
constexpr double kMargin = 10;
constexpr double kLabelHeight = 18;  // 3D only: the view names above the panels
constexpr double kGap = 20;          // 3D only: between the two views
constexpr const char* kTreeColour[2] = {"#1f77b4", "#ff7f0e"};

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
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i) s += ' ';
    put(s, pts[i][0]);
    s += ',';
    put(s, pts[i][1]);
  }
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

void draw_view(std::string& s, const SvgDrawing& d, const View& view) {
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
  for (int t = 0; t < 2; ++t) {
    const std::vector<double>& e = d.edges[t];
    if (e.empty()) continue;
    s += "<path fill=\"none\" stroke=\"";
    s += kTreeColour[t];
    s += "\" stroke-width=\"0.5\" d=\"";
    for (std::size_t i = 0; i + 6 <= e.size(); i += 6) {
      const P2 a = view.map(&e[i]), b = view.map(&e[i + 3]);
      s += 'M';
      put(s, a[0]);
      s += ' ';
      put(s, a[1]);
      s += 'L';
      put(s, b[0]);
      s += ' ';
      put(s, b[1]);
    }
    s += "\"/>\n";
  }
  if (d.path.size() >= 6) {
    s += "<polyline fill=\"none\" stroke=\"#d62728\" stroke-width=\"3\" "
         "stroke-linejoin=\"round\" points=\"";
    for (std::size_t i = 0; i + 3 <= d.path.size(); i += 3) {
      const P2 p = view.map(&d.path[i]);
      if (i) s += ' ';
      put(s, p[0]);
      s += ',';
      put(s, p[1]);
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

  std::string s;
  std::size_t edge_values = d.edges[0].size() + d.edges[1].size();
  s.reserve(4096 + edge_values * 6 * views.size());
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width) + "\" height=\"" +
       num(height) + "\" viewBox=\"0 0 " + num(width) + " " + num(height) + "\">\n";
  s += "<title>" + xml_escape(scene.name) + "</title>\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (const View& v : views) draw_view(s, d, v);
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
