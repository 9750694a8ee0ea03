// MotionBenchMaker scenes: the YAML subset (parse_yaml_subset) and the MoveIt collision objects
// in it (parse_mbm). See mbm.hpp for what is read and how each shape maps to a v1 scene line.
#include "import/mbm.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string_view>

#include "scene/world_builder.hpp"

namespace ibrrt::host {

const YamlNode* YamlNode::find(const std::string& key) const {
  for (const auto& [k, v] : keys) {
    if (k == key) return &v;
  }
  return nullptr;
}

namespace {

// ---------------------------------------------------------------------------------------------
// The YAML subset

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

struct Line {
  int indent = 0;
  std::string text;  // without indentation, comment and trailing blanks
  int number = 0;
};

class YamlParser {
 public:
  YamlParser(const std::string& name, SceneError& err) : name_(name), err_(err) {}

  bool run(const std::string& text, YamlNode& out) {
    if (!split(text)) return false;
    if (lines_.empty()) {
      line_ = 1;
      return fail("the file has no YAML content");
    }
    if (!block(lines_[0].indent, out)) return false;
    if (pos_ < lines_.size()) {
      line_ = lines_[pos_].number;
      return fail("unexpected indentation (this line is outside the document's top level)");
    }
    return true;
  }

 private:
  bool fail(std::string message) {
    err_ = SceneError{name_, line_, std::move(message)};
    return false;
  }

  // A '#' starts a comment at the line's start or after a blank, outside quotes.
  static std::string_view strip_comment(std::string_view s) {
    char quote = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const char c = s[i];
      if (quote != 0) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        if (i == 0 || s[i - 1] == ' ' || s[i - 1] == '[' || s[i - 1] == ',') quote = c;
      } else if (c == '#' && (i == 0 || s[i - 1] == ' ' || s[i - 1] == '\t')) {
        return s.substr(0, i);
      }
    }
    return s;
  }

  bool split(const std::string& text) {
    std::size_t pos = 0;
    int number = 0;
    bool first = true;
    while (pos <= text.size()) {
      std::size_t end = text.find('\n', pos);
      if (end == std::string::npos) end = text.size();
      std::string_view raw = std::string_view(text).substr(pos, end - pos);
      pos = end + 1;
      line_ = ++number;
      if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
      std::size_t indent = 0;
      while (indent < raw.size() && (raw[indent] == ' ' || raw[indent] == '\t')) {
        if (raw[indent] == '\t') {
          if (!trim(strip_comment(raw)).empty()) return fail("a tab in the indentation");
        }
        ++indent;
      }
      const std::string_view content = trim(strip_comment(raw.substr(indent)));
      if (content.empty()) {
        if (end == text.size()) break;
        continue;
      }
      if (first && content == "---") {
        first = false;
        continue;
      }
      first = false;
      if (content == "---" || content == "...") {
        return fail("a second YAML document ('" + std::string(content) + "') is not supported");
      }
      if (content.front() == '%') return fail("YAML directives ('%...') are not supported");
      lines_.push_back(Line{static_cast<int>(indent), std::string(content), number});
      if (end == text.size()) break;
    }
    return true;
  }

  static bool is_item(const std::string& t) { return t == "-" || t.rfind("- ", 0) == 0; }

  // Where a `key: value` line's colon is (outside quotes and brackets), or npos.
  static std::size_t key_colon(std::string_view t) {
    char quote = 0;
    int depth = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const char c = t[i];
      if (quote != 0) {
        if (c == quote) quote = 0;
        continue;
      }
      if ((c == '"' || c == '\'') && i == 0) {
        quote = c;
      } else if (c == '[' || c == '{') {
        ++depth;
      } else if (c == ']' || c == '}') {
        --depth;
      } else if (c == ':' && depth == 0 && (i + 1 == t.size() || t[i + 1] == ' ')) {
        return i;
      }
    }
    return std::string_view::npos;
  }

  bool block(int indent, YamlNode& out) {
    return is_item(lines_[pos_].text) ? sequence(indent, out) : mapping(indent, out);
  }

  bool deeper_after(int indent) {
    if (pos_ < lines_.size() && lines_[pos_].indent > indent) {
      line_ = lines_[pos_].number;
      return fail("unexpected indentation");
    }
    return true;
  }

  bool sequence(int indent, YamlNode& out) {
    out = YamlNode{};
    out.kind = YamlNode::Kind::sequence;
    out.line = lines_[pos_].number;
    while (pos_ < lines_.size() && lines_[pos_].indent == indent && is_item(lines_[pos_].text)) {
      Line& l = lines_[pos_];
      line_ = l.number;
      std::size_t offset = 1;
      while (offset < l.text.size() && l.text[offset] == ' ') ++offset;
      const std::string rest = l.text.substr(offset);
      YamlNode item;
      if (rest.empty()) {
        ++pos_;
        item.line = l.number;
        if (pos_ < lines_.size() && lines_[pos_].indent > indent) {
          if (!block(lines_[pos_].indent, item)) return false;
        }
      } else if (is_item(rest) || key_colon(rest) != std::string_view::npos) {
        // `- key: value` or `- - x`: the rest of the line opens a block at its own column.
        l.indent = indent + static_cast<int>(offset);
        l.text = rest;
        if (!block(l.indent, item)) return false;
      } else {
        if (!inline_value(rest, l.number, item)) return false;
        ++pos_;
      }
      out.items.push_back(std::move(item));
    }
    return deeper_after(indent);
  }

  bool mapping(int indent, YamlNode& out) {
    out = YamlNode{};
    out.kind = YamlNode::Kind::mapping;
    out.line = lines_[pos_].number;
    while (pos_ < lines_.size() && lines_[pos_].indent == indent) {
      const Line& l = lines_[pos_];
      line_ = l.number;
      if (is_item(l.text)) return fail("a sequence item ('- ') where a 'key: value' was expected");
      const std::size_t colon = key_colon(l.text);
      if (colon == std::string_view::npos) {
        return fail("expected 'key: value' or 'key:', not '" + l.text + "'");
      }
      YamlNode key_node;
      if (!inline_value(trim(std::string_view(l.text).substr(0, colon)), l.number, key_node)) {
        return false;
      }
      if (key_node.kind != YamlNode::Kind::scalar || key_node.value.empty()) {
        return fail("a mapping key must be a non-empty scalar");
      }
      const std::string& key = key_node.value;
      for (const auto& [k, v] : out.keys) {
        if (k == key) {
          return fail("duplicate key '" + key + "' (first on line " + std::to_string(v.line) + ")");
        }
      }
      const std::string value(trim(std::string_view(l.text).substr(colon + 1)));
      const int number = l.number;
      ++pos_;
      YamlNode v;
      v.line = number;
      if (!value.empty()) {
        if (!inline_value(value, number, v)) return false;
      } else if (pos_ < lines_.size() && lines_[pos_].indent > indent) {
        if (!block(lines_[pos_].indent, v)) return false;
      } else if (pos_ < lines_.size() && lines_[pos_].indent == indent &&
                 is_item(lines_[pos_].text)) {
        if (!sequence(indent, v)) return false;
      }
      out.keys.emplace_back(key, std::move(v));
    }
    return deeper_after(indent);
  }

  bool scalar(std::string_view t, int number, YamlNode& out) {
    out = YamlNode{};
    out.kind = YamlNode::Kind::scalar;
    out.line = number;
    if (t.empty()) return true;
    const char c = t.front();
    if (c == '"' || c == '\'') {
      if (t.size() < 2 || t.back() != c) return fail("an unterminated quoted scalar");
      const std::string_view inner = t.substr(1, t.size() - 2);
      if (inner.find(c) != std::string_view::npos || inner.find('\\') != std::string_view::npos) {
        return fail("escapes in quoted scalars are not supported");
      }
      out.value = std::string(inner);
      return true;
    }
    if (c == '{') return fail("flow mappings ('{...}') are not supported");
    if (c == '|' || c == '>') return fail("block scalars ('|' and '>') are not supported");
    if (c == '&' || c == '*' || c == '!') {
      return fail("anchors, aliases and tags ('&', '*', '!') are not supported");
    }
    if (c == '[' || c == ']' || c == ',') return fail("unexpected '" + std::string(1, c) + "'");
    if (t.find(": ") != std::string_view::npos || t.back() == ':') {
      return fail("a mapping cannot start after a key on the same line");
    }
    out.value = std::string(t);
    return true;
  }

  bool inline_value(std::string_view t, int number, YamlNode& out) {
    line_ = number;
    if (t.empty() || t.front() != '[') return scalar(t, number, out);
    if (t.back() != ']') return fail("an unterminated flow sequence (a ']' must end the line)");
    out = YamlNode{};
    out.kind = YamlNode::Kind::sequence;
    out.flow = true;
    out.line = number;
    const std::string_view inner = t.substr(1, t.size() - 2);
    if (inner.find_first_of("[]{}") != std::string_view::npos) {
      return fail("nested flow collections are not supported");
    }
    if (trim(inner).empty()) return true;
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = inner.find(',', start);
      const std::string_view element = trim(inner.substr(
          start, comma == std::string_view::npos ? inner.size() - start : comma - start));
      if (element.empty()) return fail("an empty element in a flow sequence");
      YamlNode item;
      if (!scalar(element, number, item)) return false;
      out.items.push_back(std::move(item));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    return true;
  }

  const std::string& name_;
  SceneError& err_;
  std::vector<Line> lines_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

// ---------------------------------------------------------------------------------------------
// MoveIt collision objects

struct Pose {
  double p[3] = {0, 0, 0};
  double r[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major
  bool identity_rotation = true;
};

class MbmReader {
 public:
  MbmReader(const std::string& name, SceneError& err) : name_(name), err_(err) {}

  bool fail(int line, std::string message) {
    err_ = SceneError{name_, line, std::move(message)};
    return false;
  }

  const YamlNode* need(const YamlNode& map, const std::string& key, const std::string& what) {
    if (map.kind != YamlNode::Kind::mapping) {
      fail(map.line, what + " must be a mapping");
      return nullptr;
    }
    const YamlNode* v = map.find(key);
    if (v == nullptr) fail(map.line, what + ": missing '" + key + "'");
    return v;
  }

  bool number(const YamlNode& n, const std::string& what, double& out) {
    if (n.kind != YamlNode::Kind::scalar) return fail(n.line, what + " must be a number");
    std::string_view t = n.value;
    if (!t.empty() && t.front() == '+') t.remove_prefix(1);
    const auto r = std::from_chars(t.data(), t.data() + t.size(), out);
    if (t.empty() || r.ptr != t.data() + t.size() ||
        (r.ec != std::errc() && r.ec != std::errc::result_out_of_range)) {
      return fail(n.line, what + ": '" + n.value + "' is not a number");
    }
    if (r.ec == std::errc::result_out_of_range || !std::isfinite(out)) {
      return fail(n.line, what + ": '" + n.value + "' is not a finite number");
    }
    return true;
  }

  // count numbers: a sequence [a, b, ...], or (names given) a mapping {x: .., y: .., ...}.
  bool numbers(const YamlNode& n, std::size_t count, const std::string& what, const char* names,
               double* out) {
    if (n.kind == YamlNode::Kind::mapping && names != nullptr) {
      for (std::size_t i = 0; i < count; ++i) {
        const YamlNode* v = need(n, std::string(1, names[i]), what);
        if (v == nullptr || !number(*v, what + " " + names[i], out[i])) return false;
      }
      return true;
    }
    if (n.kind != YamlNode::Kind::sequence) {
      return fail(n.line, what + " must be a list of " + std::to_string(count) + " numbers");
    }
    if (n.items.size() != count) {
      return fail(n.line, what + " needs " + std::to_string(count) + " numbers, not " +
                              std::to_string(n.items.size()));
    }
    for (std::size_t i = 0; i < count; ++i) {
      if (!number(n.items[i], what, out[i])) return false;
    }
    return true;
  }

  bool pose(const YamlNode& n, const std::string& what, Pose& out) {
    const YamlNode* position = need(n, "position", what);
    if (position == nullptr || !numbers(*position, 3, what + " position", "xyz", out.p)) {
      return false;
    }
    const YamlNode* orientation = need(n, "orientation", what);
    double q[4];
    if (orientation == nullptr || !numbers(*orientation, 4, what + " orientation", "xyzw", q)) {
      return false;
    }
    const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(std::fabs(len - 1) <= kMbmUnitTolerance)) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.6g", len);
      return fail(orientation->line, what +
                                         " orientation: the quaternion [x, y, z, w] has length " +
                                         buf + ", not 1 (to 1e-3)");
    }
    const double x = q[0] / len, y = q[1] / len, z = q[2] / len, w = q[3] / len;
    const double m[9] = {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),
                         2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
                         2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y)};
    std::copy(m, m + 9, out.r);
    out.identity_rotation = x == 0 && y == 0 && z == 0;
    return true;
  }

  // outer then inner: the inner pose given in the outer pose's frame.
  static Pose compose(const Pose& outer, const Pose& inner) {
    Pose c;
    for (int i = 0; i < 3; ++i) {
      c.p[i] = outer.p[i];
      for (int j = 0; j < 3; ++j) c.p[i] += outer.r[i * 3 + j] * inner.p[j];
      for (int j = 0; j < 3; ++j) {
        double s = 0;
        for (int k = 0; k < 3; ++k) s += outer.r[i * 3 + k] * inner.r[k * 3 + j];
        c.r[i * 3 + j] = s;
      }
    }
    c.identity_rotation = outer.identity_rotation && inner.identity_rotation;
    return c;
  }

  bool positive(const YamlNode& n, const double* v, std::size_t count, const std::string& what) {
    for (std::size_t i = 0; i < count; ++i) {
      if (!(v[i] > 0)) return fail(n.line, what + " must be positive");
    }
    return true;
  }

  bool primitive(const YamlNode& prim, const Pose& pose, const std::string& what,
                 SceneDesc& scene) {
    const YamlNode* type = need(prim, "type", what);
    if (type == nullptr) return false;
    if (type->kind != YamlNode::Kind::scalar)
      return fail(type->line, what + ": type must be a name");
    const YamlNode* dims = need(prim, "dimensions", what);
    if (dims == nullptr) return false;
    ShapeDesc s;
    s.line = type->line;
    const std::string& t = type->value;
    if (t == "box" || t == "BOX") {
      if (!numbers(*dims, 3, what + " box dimensions [x, y, z]", nullptr, s.size) ||
          !positive(*dims, s.size, 3, what + " box dimensions")) {
        return false;
      }
      std::copy(pose.p, pose.p + 3, s.center);
      if (pose.identity_rotation) {
        s.kind = ShapeDesc::Kind::box;
      } else {
        s.kind = ShapeDesc::Kind::oriented_box;
        std::copy(pose.r, pose.r + 9, s.rotation);
      }
    } else if (t == "cylinder" || t == "CYLINDER") {
      double hr[2];
      if (!numbers(*dims, 2, what + " cylinder dimensions [height, radius]", nullptr, hr) ||
          !positive(*dims, hr, 2, what + " cylinder dimensions")) {
        return false;
      }
      // MoveIt's cylinder is centred on its pose, its axis the pose's z.
      s.kind = ShapeDesc::Kind::cylinder;
      s.radius = hr[1];
      for (int i = 0; i < 3; ++i) {
        const double u = pose.r[i * 3 + 2];
        s.center[i] = pose.p[i];
        s.a[i] = pose.p[i] - hr[0] / 2 * u;
        s.b[i] = pose.p[i] + hr[0] / 2 * u;
      }
    } else if (t == "sphere" || t == "SPHERE") {
      if (!numbers(*dims, 1, what + " sphere dimensions [radius]", nullptr, &s.radius) ||
          !positive(*dims, &s.radius, 1, what + " sphere dimensions")) {
        return false;
      }
      s.kind = ShapeDesc::Kind::sphere;
      std::copy(pose.p, pose.p + 3, s.center);
    } else {
      return fail(type->line, what + ": unknown shape type '" + t +
                                  "' (box, cylinder and sphere are read; a cone has no exact "
                                  "support function here)");
    }
    scene.obstacles.push_back(std::move(s));
    return true;
  }

  bool object(const YamlNode& obj, std::size_t index, SceneDesc& scene) {
    std::string what = "collision object " + std::to_string(index + 1);
    if (obj.kind != YamlNode::Kind::mapping) return fail(obj.line, what + " must be a mapping");
    if (const YamlNode* id = obj.find("id"); id != nullptr && id->kind == YamlNode::Kind::scalar) {
      what += " ('" + id->value + "')";
    }
    for (const char* unsupported : {"meshes", "mesh_poses", "planes", "plane_poses"}) {
      if (const YamlNode* v = obj.find(unsupported); v != nullptr) {
        return fail(v->line, what + ": '" + unsupported +
                                 "' are not supported (only box, cylinder and sphere primitives)");
      }
    }
    std::string frame;
    if (const YamlNode* header = obj.find("header"); header != nullptr) {
      if (header->kind == YamlNode::Kind::mapping) {
        if (const YamlNode* f = header->find("frame_id"); f != nullptr) frame = f->value;
      }
    }
    if (index == 0) {
      frame_ = frame;
      frame_line_ = obj.line;
    } else if (frame != frame_) {
      return fail(obj.line, what + ": frame_id '" + frame + "' differs from '" + frame_ +
                                "' (line " + std::to_string(frame_line_) +
                                "); the file gives no transform between frames");
    }
    Pose object_pose;
    if (const YamlNode* p = obj.find("pose"); p != nullptr) {
      if (!pose(*p, what + " pose", object_pose)) return false;
    }
    const YamlNode* prims = need(obj, "primitives", what);
    if (prims == nullptr) return false;
    const YamlNode* poses = need(obj, "primitive_poses", what);
    if (poses == nullptr) return false;
    if (prims->kind != YamlNode::Kind::sequence || prims->flow) {
      return fail(prims->line, what + ": primitives must be a list ('- type: ...')");
    }
    if (poses->kind != YamlNode::Kind::sequence || poses->flow) {
      return fail(poses->line, what + ": primitive_poses must be a list ('- position: ...')");
    }
    if (prims->items.size() != poses->items.size()) {
      return fail(poses->line, what + ": " + std::to_string(prims->items.size()) +
                                   " primitives but " + std::to_string(poses->items.size()) +
                                   " primitive_poses");
    }
    if (prims->items.empty()) return fail(prims->line, what + ": no primitives");
    for (std::size_t k = 0; k < prims->items.size(); ++k) {
      const std::string where = what + " primitive " + std::to_string(k + 1);
      Pose p;
      if (!pose(poses->items[k], where + " pose", p)) return false;
      if (!primitive(prims->items[k], compose(object_pose, p), where, scene)) return false;
    }
    return true;
  }

  bool run(const YamlNode& root, SceneDesc& scene) {
    const YamlNode* world = need(root, "world", "the file");
    if (world == nullptr) return false;
    const YamlNode* objects = need(*world, "collision_objects", "world");
    if (objects == nullptr) return false;
    if (objects->kind != YamlNode::Kind::sequence || objects->items.empty()) {
      return fail(objects->line, "world: collision_objects must be a non-empty list");
    }
    for (std::size_t i = 0; i < objects->items.size(); ++i) {
      if (!object(objects->items[i], i, scene)) return false;
    }
    objects_ = objects->items.size();
    return true;
  }

  std::size_t objects_ = 0;

 private:
  const std::string& name_;
  SceneError& err_;
  std::string frame_;
  int frame_line_ = 0;
};

// The obstacle's reach from its centre along each axis (its exact bounding box).
void shape_box(const ShapeDesc& s, double* lo, double* hi) {
  for (int i = 0; i < 3; ++i) {
    double reach = 0;
    switch (s.kind) {
      case ShapeDesc::Kind::box:
        reach = s.size[i] / 2;
        break;
      case ShapeDesc::Kind::oriented_box:
        for (int j = 0; j < 3; ++j) reach += std::fabs(s.rotation[i * 3 + j]) * s.size[j] / 2;
        break;
      case ShapeDesc::Kind::cylinder: {
        double d[3], len = 0;
        for (int k = 0; k < 3; ++k) {
          d[k] = s.b[k] - s.a[k];
          len += d[k] * d[k];
        }
        len = std::sqrt(len);
        const double u = d[i] / len;
        reach = len / 2 * std::fabs(u) + s.radius * std::sqrt(std::max(0.0, 1 - u * u));
        break;
      }
      default:
        reach = s.radius;
        break;
    }
    lo[i] = s.center[i] - reach;
    hi[i] = s.center[i] + reach;
  }
}

std::string base_name(const std::string& path) {
  std::string b =
      path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  if (b.size() > 5 && b.compare(b.size() - 5, 5, ".yaml") == 0) b.resize(b.size() - 5);
  return b;
}

}  // namespace

bool parse_yaml_subset(const std::string& text, const std::string& name, YamlNode& out,
                       SceneError& err) {
  return YamlParser(name, err).run(text, out);
}

bool mbm_default_query(const std::string& scene_name, double* start, double* goal,
                       std::string& description) {
  // The robot's base is at the origin and the scenes lie in front of it along +x: every start
  // is in the open in front of (or above) the obstacles, every goal reaches in among them.
  struct Query {
    const char* name;
    double start[3], goal[3];
    const char* description;
  };
  static const Query kQueries[] = {
      {"scene_bookshelf_small",
       {0.2, 0, 0.9},
       {1.05, 0, 1.1},
       "from in front of and below the shelf into its slot, behind the three cans"},
      {"scene_bookshelf_tall",
       {0.2, 0, 0.85},
       {1.1, 0, 1.45},
       "from in front of the lowest slot into the top slot, behind its three cans"},
      {"scene_box",
       {0.2, 0, 0.8},
       {0.8, 0, 0.72},
       "from in front of the box into it, over the can, past the front wall and the tilted lid"},
      {"scene_cage",
       {0.35, 0, 0.9},
       {0.8, 0, 0.9},
       "from just in front of the cage's upper front bar to behind it, inside the cage: over "
       "or under the bar"},
      {"scene_table",
       {0.3, 0, 1.0},
       {1.05, 0, 0.4},
       "from in front of and above the table to under its top, past its front edge"},
  };
  for (const Query& q : kQueries) {
    if (scene_name == q.name) {
      std::copy(q.start, q.start + 3, start);
      std::copy(q.goal, q.goal + 3, goal);
      description = q.description;
      return true;
    }
  }
  return false;
}

bool parse_mbm(const std::string& text, const std::string& name, const MbmOptions& options,
               SceneDesc& out, SceneError& err) {
  YamlNode root;
  if (!parse_yaml_subset(text, name, root, err)) return false;
  SceneDesc scene;
  scene.dim = 3;
  scene.name = name;
  MbmReader reader(name, err);
  if (!reader.run(root, scene)) return false;

  const std::string scene_name = base_name(name);
  std::string description;
  double start[3], goal[3];
  const bool known = mbm_default_query(scene_name, start, goal, description);
  if (options.have_start) std::copy(options.start, options.start + 3, start);
  if (options.have_goal) std::copy(options.goal, options.goal + 3, goal);
  if (!known && !(options.have_start && options.have_goal)) {
    err = SceneError{name, 0,
                     "no documented start and goal for '" + scene_name +
                         "': give --start X Y Z and --goal X Y Z"};
    return false;
  }
  if (options.have_start || options.have_goal) description = "given on the command line";
  std::copy(start, start + 3, scene.start);
  std::copy(goal, goal + 3, scene.goal);

  for (int i = 0; i < 3; ++i) {
    scene.lo[i] = std::min(start[i], goal[i]);
    scene.hi[i] = std::max(start[i], goal[i]);
  }
  int counts[6] = {0, 0, 0, 0, 0, 0};
  for (const ShapeDesc& s : scene.obstacles) {
    double lo[3], hi[3];
    shape_box(s, lo, hi);
    for (int i = 0; i < 3; ++i) {
      scene.lo[i] = std::min(scene.lo[i], lo[i]);
      scene.hi[i] = std::max(scene.hi[i], hi[i]);
    }
    ++counts[static_cast<int>(s.kind)];
  }
  for (int i = 0; i < 3; ++i) {  // rounded outward to whole centimetres, for readable files
    scene.lo[i] = std::floor((scene.lo[i] - kMbmMargin) * 100) / 100;
    scene.hi[i] = std::ceil((scene.hi[i] + kMbmMargin) * 100) / 100;
  }
  scene.robot = SceneDesc::RobotKind::sphere;
  scene.robot_radius = kMbmRobotRadius;

  auto count = [&](ShapeDesc::Kind k) { return std::to_string(counts[static_cast<int>(k)]); };
  scene.comments = {
      "MotionBenchMaker scene " + scene_name +
          " (KavrakiLab/motion_bench_maker, configs/scenes; BSD-3-Clause, "
          "data/benchmarks/LICENSES/motion_bench_maker_BSD3.txt), in metres",
      "made by: " + (options.command.empty() ? "ibrrt import mbm " + name : options.command),
      std::to_string(scene.obstacles.size()) + " obstacles from " +
          std::to_string(reader.objects_) + " collision objects, all exact: " +
          count(ShapeDesc::Kind::box) + " box, " + count(ShapeDesc::Kind::oriented_box) +
          " obox (rotated boxes), " + count(ShapeDesc::Kind::cylinder) + " cylinder, " +
          count(ShapeDesc::Kind::sphere) + " sphere",
      "robot: a gripper-sized sphere of radius 0.04 m; bounds: the obstacles' bounding box "
      "with start and goal, grown by 0.1 m on every side and rounded outward to centimetres",
      "query: " + description,
      "no optimum recorded: 'ibrrt optimum' has no exact method for a sphere robot in 3D (nor "
      "for cylinders and oboxes)",
  };

  // The scene must be usable as written: start and goal free of the obstacles.
  SceneError world_err;
  if (!check_scene(scene, SceneLines{}, world_err)) {
    err = SceneError{name, 0, "the imported scene is unusable: " + world_err.message};
    return false;
  }
  out = std::move(scene);
  return true;
}

bool import_mbm(const std::string& path, const MbmOptions& options, SceneDesc& out,
                SceneError& err) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    err = SceneError{path, 0, "cannot open the file"};
    return false;
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    err = SceneError{path, 0, "cannot read the file"};
    return false;
  }
  return parse_mbm(text.str(), path, options, out, err);
}

}  // namespace ibrrt::host
