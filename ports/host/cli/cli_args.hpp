// ibrrt host port — argument helpers shared by the subcommands (generate, robustness).
#pragma once

#include <charconv>
#include <string>
#include <string_view>
#include <vector>

namespace ibrrt::host {

// The comma-separated items of s; empty items are skipped.
inline std::vector<std::string> split_list(std::string_view s) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (at <= s.size()) {
    const std::size_t comma = s.find(',', at);
    const std::size_t end = comma == std::string_view::npos ? s.size() : comma;
    if (end > at) out.emplace_back(s.substr(at, end - at));
    at = end + 1;
  }
  return out;
}

// True when s is exactly one number of type T (no trailing characters).
template <typename T>
bool parse_exact(std::string_view s, T& out) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, out);
  return r.ec == std::errc() && r.ptr == end;
}

}  // namespace ibrrt::host
