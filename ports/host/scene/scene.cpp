// The v1 scene text format: a header line, `dim`, then keyword lines in any order. Every check
// that needs only the text is made here; the ones that need a World (start or goal in collision,
// degenerate polytopes) are made by build_world (world_builder.cpp).
#include "scene/scene.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string_view>
#include <tuple>

#include "scene/builtin_scenes.hpp"
#include "scene/world_builder.hpp"

namespace ibrrt::host {
namespace {

constexpr std::string_view kHeader = "ibrrt-scene";
constexpr const char* kBuiltinPrefix = "builtin:";

// "X", "Y", "Z" after a prefix, for the first dim axes.
std::vector<std::string> axes(const char* prefix, int dim) {
  std::vector<std::string> names;
  for (int i = 0; i < dim; ++i) names.push_back(std::string(prefix) + "XYZ"[i]);
  return names;
}

std::vector<std::string> join(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::string format_number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

std::string point_text(const double* p, int dim) {
  std::string s = "(";
  for (int i = 0; i < dim; ++i) s += (i ? ", " : "") + format_number(p[i]);
  return s + ")";
}

std::string bounds_text(const SceneDesc& s) {
  std::string t;
  for (int i = 0; i < s.dim; ++i) {
    t += (i ? " x [" : "[") + format_number(s.lo[i]) + ", " + format_number(s.hi[i]) + "]";
  }
  return t;
}

class Parser {
 public:
  Parser(const std::string& name, SceneDesc& out, SceneLines& lines, SceneError& err)
      : name_(name), out_(out), lines_(lines), err_(err) {}

  bool run(const std::string& text) {
    out_ = SceneDesc{};
    out_.name = name_;
    lines_ = SceneLines{};
    std::size_t pos = 0;
    while (pos < text.size()) {
      std::size_t end = text.find('\n', pos);
      if (end == std::string::npos) end = text.size();
      ++line_;
      if (!line(std::string_view(text).substr(pos, end - pos))) return false;
      pos = end + 1;
    }
    return finish();
  }

 private:
  bool fail(std::string message) {
    err_ = SceneError{name_, line_, std::move(message)};
    return false;
  }

  // One line: strip the comment (kept), split into tokens, dispatch on the keyword.
  bool line(std::string_view text) {
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    const std::size_t hash = text.find('#');
    if (hash != std::string_view::npos) {
      keep_comment(text.substr(hash + 1));
      text = text.substr(0, hash);
    }
    tokens_.clear();
    at_ = 0;
    std::size_t i = 0;
    while (i < text.size()) {
      while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
      const std::size_t start = i;
      while (i < text.size() && text[i] != ' ' && text[i] != '\t') ++i;
      if (i > start) tokens_.push_back(text.substr(start, i - start));
    }
    if (tokens_.empty()) return true;
    keyword_ = std::string(tokens_[at_++]);

    if (lines_.header == 0) return header();
    if (keyword_ == kHeader)
      return fail("duplicate header (first on line " + std::to_string(lines_.header) + ")");
    if (keyword_ == "dim") return dim();
    if (!is_keyword(keyword_)) return fail("unknown keyword '" + keyword_ + "'");
    if (lines_.dim == 0) return fail("missing 'dim' line before '" + keyword_ + "'");
    if (keyword_ == "bounds") return bounds();
    if (keyword_ == "robot") return robot();
    if (keyword_ == "start") return point(out_.start, lines_.start);
    if (keyword_ == "goal") return point(out_.goal, lines_.goal);
    return shape();
  }

  static bool is_keyword(const std::string& k) {
    for (const char* known : {"bounds", "robot", "start", "goal", "box", "obox", "sphere",
                              "capsule", "cylinder", "polygon", "polyhedron"}) {
      if (k == known) return true;
    }
    return false;
  }

  // Blanks around a comment, CR included, are not kept: a CR kept at its end would become the
  // line's CRLF ending when write_scene puts it back, and vanish on the next read (found by
  // fuzz/fuzz_scene).
  static bool blank(char ch) { return ch == ' ' || ch == '\t' || ch == '\r'; }
  void keep_comment(std::string_view c) {
    while (!c.empty() && blank(c.front())) c.remove_prefix(1);
    while (!c.empty() && blank(c.back())) c.remove_suffix(1);
    out_.comments.emplace_back(c);
    constexpr std::string_view kOptimum = "optimum";
    if (c.substr(0, kOptimum.size()) == kOptimum) {
      std::string_view v = c.substr(kOptimum.size());
      while (!v.empty() && (v.front() == ' ' || v.front() == '\t')) v.remove_prefix(1);
      double value = 0;
      const auto r = std::from_chars(v.data(), v.data() + v.size(), value);
      if (r.ec == std::errc() && std::isfinite(value)) out_.optimum = value;
    }
  }

  bool header() {
    if (keyword_ != kHeader) {
      return fail("missing header: the first line must be 'ibrrt-scene 1', not '" + keyword_ + "'");
    }
    if (at_ >= tokens_.size())
      return fail("header: missing the version (expected 'ibrrt-scene 1')");
    if (tokens_[at_] != "1") {
      return fail("unsupported scene version '" + std::string(tokens_[at_]) +
                  "' (this reader knows version 1)");
    }
    ++at_;
    lines_.header = line_;
    return end("ibrrt-scene 1");
  }

  bool once(int& seen) {
    if (seen != 0) {
      return fail("duplicate '" + keyword_ + "' (first on line " + std::to_string(seen) + ")");
    }
    seen = line_;
    return true;
  }

  bool dim() {
    if (!once(lines_.dim)) return false;
    if (at_ >= tokens_.size())
      return fail("dim: missing the dimension (expected 'dim 2' or 'dim 3')");
    const std::string_view v = tokens_[at_++];
    if (v != "2" && v != "3") return fail("dim must be 2 or 3, not '" + std::string(v) + "'");
    out_.dim = v == "2" ? 2 : 3;
    return end("dim 2|3");
  }

  // Reads names.size() numbers into out; missing, non-numeric and non-finite fields fail.
  bool numbers(const std::vector<std::string>& names, double* out) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (at_ >= tokens_.size()) {
        return fail(keyword_ + ": missing " + names[i] + " (expected: " + usage(names) + ")");
      }
      if (!number(names[i], tokens_[at_++], out[i])) return false;
    }
    return true;
  }

  bool number(const std::string& field, std::string_view t, double& out) {
    std::string_view digits = t;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), out);
    if (r.ptr != digits.data() + digits.size() ||
        (r.ec != std::errc() && r.ec != std::errc::result_out_of_range) || digits.empty()) {
      return fail(keyword_ + ": " + field + " '" + std::string(t) + "' is not a number");
    }
    if (r.ec == std::errc::result_out_of_range || !std::isfinite(out)) {
      return fail(keyword_ + ": " + field + " '" + std::string(t) + "' is not a finite number");
    }
    return true;
  }

  bool positive(const std::vector<std::string>& names, const double* v) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (!(v[i] > 0)) {
        return fail(keyword_ + ": " + names[i] + " must be positive, not " + format_number(v[i]));
      }
    }
    return true;
  }

  std::string usage(const std::vector<std::string>& names) const {
    std::string u = keyword_;
    for (const std::string& n : names) u += " " + n;
    return u;
  }

  bool end(const std::string& expected) {
    if (at_ < tokens_.size()) {
      return fail(keyword_ + ": extra field '" + std::string(tokens_[at_]) +
                  "' (expected: " + expected + ")");
    }
    return true;
  }
  bool end(const std::vector<std::string>& names) { return end(usage(names)); }

  bool bounds() {
    if (!once(lines_.bounds)) return false;
    const auto names = join(axes("LO", out_.dim), axes("HI", out_.dim));
    double v[6];
    if (!numbers(names, v)) return false;
    for (int i = 0; i < out_.dim; ++i) {
      out_.lo[i] = v[i];
      out_.hi[i] = v[out_.dim + i];
      if (!(out_.lo[i] < out_.hi[i])) {
        return fail("bounds: LO" + std::string(1, "XYZ"[i]) + " must be less than HI" +
                    std::string(1, "XYZ"[i]));
      }
    }
    return end(names);
  }

  bool robot() {
    if (!once(lines_.robot)) return false;
    const std::string expected = out_.dim == 2
                                     ? "robot point | robot sphere R | robot box SX SY"
                                     : "robot point | robot sphere R | robot box SX SY SZ";
    if (at_ >= tokens_.size()) return fail("robot: missing the kind (expected: " + expected + ")");
    const std::string kind(tokens_[at_++]);
    std::vector<std::string> names;
    if (kind == "point") {
      out_.robot = SceneDesc::RobotKind::point;
      return end(expected);
    }
    if (kind == "sphere") {
      out_.robot = SceneDesc::RobotKind::sphere;
      names = {"R"};
      if (!numbers(names, &out_.robot_radius) || !positive(names, &out_.robot_radius)) return false;
      return end(expected);
    }
    if (kind == "box") {
      out_.robot = SceneDesc::RobotKind::box;
      names = axes("S", out_.dim);
      if (!numbers(names, out_.robot_size) || !positive(names, out_.robot_size)) return false;
      return end(expected);
    }
    return fail("robot: unknown kind '" + kind + "' (expected: " + expected + ")");
  }

  bool point(double* p, int& seen) {
    if (!once(seen)) return false;
    const auto names = axes("", out_.dim);
    return numbers(names, p) && end(names);
  }

  bool shape() {
    if (out_.obstacles.size() >= static_cast<std::size_t>(kMaxSceneObstacles)) {
      return fail("too many obstacles (the host capacity is " + std::to_string(kMaxSceneObstacles) +
                  ")");
    }
    const int d = out_.dim;
    ShapeDesc s;
    s.line = line_;
    std::vector<std::string> names;
    if (keyword_ == "box") {
      s.kind = ShapeDesc::Kind::box;
      const auto sizes = axes("S", d);
      names = join(axes("C", d), sizes);
      double v[6];
      if (!numbers(names, v)) return false;
      for (int i = 0; i < d; ++i) {
        s.center[i] = v[i];
        s.size[i] = v[d + i];
      }
      if (!positive(sizes, s.size)) return false;
    } else if (keyword_ == "sphere") {
      s.kind = ShapeDesc::Kind::sphere;
      names = join(axes("C", d), {"R"});
      double v[4];
      if (!numbers(names, v)) return false;
      for (int i = 0; i < d; ++i) s.center[i] = v[i];
      s.radius = v[d];
      if (!positive({"R"}, &s.radius)) return false;
    } else if (keyword_ == "obox") {
      s.kind = ShapeDesc::Kind::oriented_box;
      const auto sizes = axes("S", d);
      names = join(axes("C", d), sizes);
      names = d == 2 ? join(names, {"ANGLE_DEG"}) : join(names, {"QX", "QY", "QZ", "QW"});
      double v[10];
      if (!numbers(names, v)) return false;
      for (int i = 0; i < d; ++i) {
        s.center[i] = v[i];
        s.size[i] = v[d + i];
      }
      if (!positive(sizes, s.size)) return false;
      if (d == 2) {
        // Reduced first (fmod is exact): ANGLE_DEG * pi overflowed to inf for |ANGLE_DEG| near
        // the double range, and cos(inf) made a NaN rotation (fuzz_scene,
        // regress-scene-obox-huge-angle).
        const double a = std::fmod(v[4], 360.0) * (std::numbers::pi / 180.0);
        const double c = std::cos(a), sn = std::sin(a);
        const double r[9] = {c, -sn, 0, sn, c, 0, 0, 0, 1};
        std::copy(r, r + 9, s.rotation);
      } else if (!quaternion(v + 6, s.rotation)) {
        return false;
      }
    } else if (keyword_ == "capsule") {
      s.kind = ShapeDesc::Kind::capsule;
      names = join(join(axes("A", d), axes("B", d)), {"R"});
      double v[7];
      if (!numbers(names, v)) return false;
      for (int i = 0; i < d; ++i) {
        s.a[i] = v[i];
        s.b[i] = v[d + i];
        s.center[i] = (s.a[i] + s.b[i]) / 2;
      }
      s.radius = v[2 * d];
      if (!positive({"R"}, &s.radius)) return false;
    } else if (keyword_ == "cylinder") {
      // The solid cylinder between two cap centres (3D only: seen from the side in 2D it is a
      // box or an obox).
      if (d != 3)
        return fail(
            "cylinder is 3D only (in 2D a cylinder seen from the side is a box: use box or obox)");
      s.kind = ShapeDesc::Kind::cylinder;
      names = join(join(axes("A", d), axes("B", d)), {"R"});
      double v[7];
      if (!numbers(names, v)) return false;
      for (int i = 0; i < d; ++i) {
        s.a[i] = v[i];
        s.b[i] = v[d + i];
        s.center[i] = (s.a[i] + s.b[i]) / 2;
      }
      s.radius = v[2 * d];
      if (!positive({"R"}, &s.radius)) return false;
      const double dx = s.b[0] - s.a[0], dy = s.b[1] - s.a[1], dz = s.b[2] - s.a[2];
      if (!(dx * dx + dy * dy + dz * dz > 0)) {
        return fail("cylinder: the cap centres A and B coincide (the height must be positive)");
      }
    } else {  // polygon, polyhedron
      const bool polygon = keyword_ == "polygon";
      if (polygon && d != 2) return fail("polygon is 2D only (use polyhedron in 3D)");
      if (!polygon && d != 3) return fail("polyhedron is 3D only (use polygon in 2D)");
      s.kind = ShapeDesc::Kind::polytope;
      if (!polytope(s, polygon)) return false;
      out_.obstacles.push_back(std::move(s));
      return true;
    }
    if (!end(names)) return false;
    out_.obstacles.push_back(std::move(s));
    return true;
  }

  // A unit quaternion (x, y, z, w) as a row-major rotation matrix; any non-zero length is
  // normalised, so rounded values in a file still give an orthonormal matrix.
  bool quaternion(const double* q, double* r) {
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(n > 1e-12)) return fail("obox: the quaternion QX QY QZ QW has zero length");
    const double x = q[0] / n, y = q[1] / n, z = q[2] / n, w = q[3] / n;
    const double m[9] = {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),
                         2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
                         2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y)};
    std::copy(m, m + 9, r);
    return true;
  }

  bool polytope(ShapeDesc& s, bool polygon) {
    const int d = out_.dim;
    const std::string point_names = polygon ? "X1 Y1 ... XN YN" : "X1 Y1 Z1 ... XN YN ZN";
    const std::string expected = keyword_ + " N " + point_names;
    if (at_ >= tokens_.size()) return fail(keyword_ + ": missing N (expected: " + expected + ")");
    const std::string_view t = tokens_[at_++];
    int n = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), n);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size()) {
      return fail(keyword_ + ": N '" + std::string(t) + "' is not a whole number");
    }
    if (n < d + 1 || n > kMaxPolytopeVertices) {
      return fail(keyword_ + ": N must be in [" + std::to_string(d + 1) + ", " +
                  std::to_string(kMaxPolytopeVertices) + "], not " + std::to_string(n));
    }
    if (vertex_total_ + n > kMaxSceneVertices) {
      return fail("too many polytope vertices (the host capacity is " +
                  std::to_string(kMaxSceneVertices) + ")");
    }
    s.vertices.resize(static_cast<std::size_t>(n * d));
    for (int i = 0; i < n; ++i) {
      std::vector<std::string> names;
      for (int k = 0; k < d; ++k) names.push_back(std::string(1, "XYZ"[k]) + std::to_string(i + 1));
      for (int k = 0; k < d; ++k) {
        if (at_ >= tokens_.size()) {
          return fail(keyword_ + ": missing " + names[static_cast<std::size_t>(k)] +
                      " (expected: " + expected + ")");
        }
        if (!number(names[static_cast<std::size_t>(k)], tokens_[at_++],
                    s.vertices[static_cast<std::size_t>(i * d + k)])) {
          return false;
        }
      }
    }
    vertex_total_ += n;
    return end(expected);
  }

  bool finish() {
    line_ = line_ > 1 ? line_ : 1;  // errors about what is missing point at the last line
    if (lines_.header == 0) return fail("missing header 'ibrrt-scene 1' (empty scene)");
    if (lines_.dim == 0) return fail("missing 'dim' line");
    if (lines_.bounds == 0) return fail("missing 'bounds' line");
    if (lines_.start == 0) return fail("missing 'start' line");
    if (lines_.goal == 0) return fail("missing 'goal' line");
    for (const auto& [p, at, what] : {std::tuple{out_.start, lines_.start, "start"},
                                      std::tuple{out_.goal, lines_.goal, "goal"}}) {
      for (int i = 0; i < out_.dim; ++i) {
        if (p[i] < out_.lo[i] || p[i] > out_.hi[i]) {
          line_ = at;
          return fail(std::string(what) + " " + point_text(p, out_.dim) +
                      " is outside the bounds " + bounds_text(out_));
        }
      }
    }
    return true;
  }

  const std::string& name_;
  SceneDesc& out_;
  SceneLines& lines_;
  SceneError& err_;
  int line_ = 0;
  std::vector<std::string_view> tokens_;
  std::size_t at_ = 0;
  std::string keyword_;
  int vertex_total_ = 0;
};

}  // namespace

bool parse_scene(const std::string& text, const std::string& name, SceneDesc& out,
                 SceneLines& lines, SceneError& err) {
  return Parser(name, out, lines, err).run(text);
}

bool parse_scene(const std::string& text, const std::string& name, SceneDesc& out,
                 SceneError& err) {
  SceneLines lines;
  return parse_scene(text, name, out, lines, err);
}

bool load_scene(const std::string& path_or_builtin, SceneDesc& out, SceneLines& lines,
                SceneError& err) {
  const std::string_view prefix = kBuiltinPrefix;
  if (path_or_builtin.compare(0, prefix.size(), prefix) == 0) {
    const BuiltinScene* b =
        find_builtin_scene(std::string_view(path_or_builtin).substr(prefix.size()));
    if (b == nullptr) {
      std::string known;
      for (const BuiltinScene& s : builtin_scenes()) {
        known += (known.empty() ? "" : ", ") + std::string(kBuiltinPrefix) + s.name;
      }
      err = SceneError{path_or_builtin, 0, "unknown builtin scene (known: " + known + ")"};
      return false;
    }
    return parse_scene(b->text, path_or_builtin, out, lines, err);
  }
  std::ifstream in(path_or_builtin, std::ios::binary);
  if (!in) {
    err = SceneError{path_or_builtin, 0, "cannot open the scene file"};
    return false;
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    err = SceneError{path_or_builtin, 0, "cannot read the scene file"};
    return false;
  }
  return parse_scene(text.str(), path_or_builtin, out, lines, err);
}

bool load_scene(const std::string& path_or_builtin, SceneDesc& out, SceneError& err) {
  SceneLines lines;
  return load_scene(path_or_builtin, out, lines, err);
}

namespace {

void append_numbers(std::string& s, const double* v, int n) {
  for (int i = 0; i < n; ++i) s += " " + format_number(v[i]);
}

// Inverse of the quaternion conversion above (Shepperd's method: the largest pivot).
void rotation_to_quaternion(const double* r, double* q) {
  const double trace = r[0] + r[4] + r[8];
  double x, y, z, w;
  if (trace > 0) {
    const double s = std::sqrt(trace + 1) * 2;
    w = s / 4;
    x = (r[7] - r[5]) / s;
    y = (r[2] - r[6]) / s;
    z = (r[3] - r[1]) / s;
  } else if (r[0] > r[4] && r[0] > r[8]) {
    const double s = std::sqrt(1 + r[0] - r[4] - r[8]) * 2;
    w = (r[7] - r[5]) / s;
    x = s / 4;
    y = (r[1] + r[3]) / s;
    z = (r[2] + r[6]) / s;
  } else if (r[4] > r[8]) {
    const double s = std::sqrt(1 + r[4] - r[0] - r[8]) * 2;
    w = (r[2] - r[6]) / s;
    x = (r[1] + r[3]) / s;
    y = s / 4;
    z = (r[5] + r[7]) / s;
  } else {
    const double s = std::sqrt(1 + r[8] - r[0] - r[4]) * 2;
    w = (r[3] - r[1]) / s;
    x = (r[2] + r[6]) / s;
    y = (r[5] + r[7]) / s;
    z = s / 4;
  }
  q[0] = x;
  q[1] = y;
  q[2] = z;
  q[3] = w;
}

}  // namespace

std::string write_scene(const SceneDesc& scene) {
  const int d = scene.dim;
  std::string s = "ibrrt-scene 1\n";
  bool optimum_written = false;
  for (const std::string& c : scene.comments) {
    s += "# " + c + "\n";
    if (c.rfind("optimum", 0) == 0) optimum_written = true;
  }
  if (scene.optimum >= 0 && !optimum_written)
    s += "# optimum " + format_number(scene.optimum) + "\n";
  s += "dim " + std::to_string(d) + "\n";
  s += "bounds";
  append_numbers(s, scene.lo, d);
  append_numbers(s, scene.hi, d);
  s += "\nrobot ";
  switch (scene.robot) {
    case SceneDesc::RobotKind::point:
      s += "point";
      break;
    case SceneDesc::RobotKind::sphere:
      s += "sphere " + format_number(scene.robot_radius);
      break;
    case SceneDesc::RobotKind::box:
      s += "box";
      append_numbers(s, scene.robot_size, d);
      break;
  }
  s += "\nstart";
  append_numbers(s, scene.start, d);
  s += "\ngoal";
  append_numbers(s, scene.goal, d);
  s += "\n";
  for (const ShapeDesc& o : scene.obstacles) {
    switch (o.kind) {
      case ShapeDesc::Kind::box:
        s += "box";
        append_numbers(s, o.center, d);
        append_numbers(s, o.size, d);
        break;
      case ShapeDesc::Kind::oriented_box:
        s += "obox";
        append_numbers(s, o.center, d);
        append_numbers(s, o.size, d);
        if (d == 2) {
          s += " " +
               format_number(std::atan2(o.rotation[3], o.rotation[0]) * 180.0 / std::numbers::pi);
        } else {
          double q[4];
          rotation_to_quaternion(o.rotation, q);
          append_numbers(s, q, 4);
        }
        break;
      case ShapeDesc::Kind::sphere:
        s += "sphere";
        append_numbers(s, o.center, d);
        s += " " + format_number(o.radius);
        break;
      case ShapeDesc::Kind::capsule:
        s += "capsule";
        append_numbers(s, o.a, d);
        append_numbers(s, o.b, d);
        s += " " + format_number(o.radius);
        break;
      case ShapeDesc::Kind::cylinder:
        s += "cylinder";
        append_numbers(s, o.a, d);
        append_numbers(s, o.b, d);
        s += " " + format_number(o.radius);
        break;
      case ShapeDesc::Kind::polytope:
        s += d == 2 ? "polygon " : "polyhedron ";
        s += std::to_string(o.vertices.size() / static_cast<std::size_t>(d));
        append_numbers(s, o.vertices.data(), static_cast<int>(o.vertices.size()));
        break;
    }
    s += "\n";
  }
  return s;
}

}  // namespace ibrrt::host
