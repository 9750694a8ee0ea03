// ibrrt host port — a tiny JSON writer (for `--json` output) and a small reader (for tests and
// tools that consume that output). Not a general-purpose JSON library: no streaming, no
// \u escapes beyond what the writer itself emits.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ibrrt::host {

// Builds one JSON document. Commas and nesting are tracked; the caller keeps keys and values
// alternating inside objects.
//
//   JsonWriter w;
//   w.begin_object().key("cost").value(92.5).key("path").begin_array() ... .end_array();
//   w.end_object();  std::puts(w.str().c_str());
class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view name);
  // Non-finite doubles become null (JSON has no infinity). Doubles are written in the shortest
  // form that reads back to the same value.
  JsonWriter& value(double v);
  JsonWriter& value(std::int64_t v);
  JsonWriter& value(std::uint64_t v);
  JsonWriter& value(int v) { return value(static_cast<std::int64_t>(v)); }
  JsonWriter& value(bool v);
  JsonWriter& value(std::string_view v);
  JsonWriter& value(const char* v) { return value(std::string_view(v)); }
  JsonWriter& null();

  const std::string& str() const { return out_; }

 private:
  void separate();

  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

// A parsed JSON value. Objects keep their keys in order.
struct JsonValue {
  enum class Type { null, boolean, number, string, array, object } type = Type::null;
  bool boolean = false;
  double number = 0;
  std::string string;
  std::vector<JsonValue> items;   // array elements, or object values
  std::vector<std::string> keys;  // object keys (parallel to items)

  // The member named key of an object, or nullptr.
  const JsonValue* find(std::string_view key) const;
  bool is_number() const { return type == Type::number; }
};

// Parses one JSON document (surrounding white space allowed). false and a message on error.
bool parse_json(std::string_view text, JsonValue& out, std::string& err);

}  // namespace ibrrt::host
