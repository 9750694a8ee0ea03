// ibrrt host port — JSON documents through nlohmann/json (Debian's nlohmann-json3-dev, header
// only; never in lib/): the document type the tools write, and what their readers share.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace ibrrt::host {

// Keys stay in the order they were set, so every document reads as it was written.
using Json = nlohmann::ordered_json;

// One line, no spaces. NaN and infinities become null (JSON has neither); doubles are the
// shortest text that reads back to the same value, integral ones with a ".0". Bytes that are not
// UTF-8 (a scene path, say) become U+FFFD instead of an exception.
inline std::string json_line(const Json& j) {
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

// Parses one document (white space around it allowed); false and nlohmann's message on error.
inline bool parse_json(std::string_view text, Json& out, std::string& err) {
  try {
    out = Json::parse(text);
    return true;
  } catch (const Json::parse_error& e) {
    err = e.what();
    return false;
  }
}

// The number member `key` of an object, or fallback where it is absent, null or not a number.
template <typename J>
double json_number(const J& object, const char* key, double fallback) {
  if (!object.is_object()) return fallback;
  const auto it = object.find(key);
  return it != object.end() && it->is_number() ? it->template get<double>() : fallback;
}

// The string member `key` of an object, or "" where it is absent or not a string.
template <typename J>
std::string json_string(const J& object, const char* key) {
  if (!object.is_object()) return {};
  const auto it = object.find(key);
  return it != object.end() && it->is_string() ? it->template get<std::string>() : std::string();
}

}  // namespace ibrrt::host
