// ibrrt host port — reading a command line: the words one at a time (`--flag VALUE` or
// `--flag=VALUE`), values as numbers in a range or as lists, and one error type for a bad
// command line. Shared by the `ibrrt` commands (cli/) and the other ports' tools
// (ports/ompl/tools/vs_ompl.cpp), so they read their options the same way; suite.hpp reads the
// options `ibrrt bench` and `ibrrt-vs-ompl` have in common.
#pragma once

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ibrrt::host {

// What is wrong with the command line, as one line without the program's name (`ibrrt` prints
// it as `ibrrt: WHAT` and exits 2).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The items of s separated by sep; empty items are skipped.
inline std::vector<std::string> split_list(std::string_view s, char sep = ',') {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (at <= s.size()) {
    const std::size_t end = std::min(s.find(sep, at), s.size());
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

// The finite number v, the value of option flag.
inline double parse_double(const std::string& flag, const std::string& v) {
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(d)) {
    throw UsageError(flag + ": not a number: '" + v + "'");
  }
  return d;
}

// The integer v in [lo, hi], the value of option flag.
inline std::int64_t parse_int(const std::string& flag, const std::string& v,
                              std::int64_t lo = std::numeric_limits<std::int64_t>::min(),
                              std::int64_t hi = std::numeric_limits<std::int64_t>::max()) {
  char* end = nullptr;
  const long long i = std::strtoll(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0') throw UsageError(flag + ": not an integer: '" + v + "'");
  if (i < lo || i > hi) {
    throw UsageError(flag + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                     "], not " + v);
  }
  return i;
}

// argv[1..] one word at a time (argv[0] is the program's or the command's name):
//
//   for (ArgWalker w(argc, argv); w.next();) {
//     if (w.word() == "--seeds") seeds = parse_int(w.word(), w.value(), 1, 1000);
//     ...
//   }
//
// A word `--flag=VALUE` is read as the word `--flag` with the value VALUE.
class ArgWalker {
 public:
  ArgWalker(int argc, char** argv) : argc_(argc), argv_(argv) {}

  // Moves to the next word; false after the last.
  bool next() {
    if (++at_ >= argc_) return false;
    word_ = argv_[at_];
    has_inline_ = false;
    if (word_.rfind("--", 0) == 0) {
      const std::size_t eq = word_.find('=');
      if (eq != std::string::npos) {
        inline_ = word_.substr(eq + 1);
        word_.resize(eq);
        has_inline_ = true;
      }
    }
    return true;
  }

  const std::string& word() const { return word_; }

  // The option's value: given inline, else the next word.
  std::string value() {
    if (has_inline_) {
      has_inline_ = false;
      return inline_;
    }
    return following();
  }

  // The next word, whatever it is (an option's second value, say).
  std::string following() {
    if (at_ + 1 >= argc_) throw UsageError(word_ + ": missing value");
    return argv_[++at_];
  }

 private:
  int argc_;
  char** argv_;
  int at_ = 0;
  std::string word_, inline_;
  bool has_inline_ = false;
};

// An option whose value is kept as given (a file name, a prefix, a note).
struct TextOption {
  std::string_view flag;
  std::string* value;
};

// Reads the word w is at when it is one of options' flags, into that option's string: true
// then, false for any other word.
//
//   if (parse_text_option(w, {{"--csv", &o.csv}, {"--plots", &o.plots}})) continue;
inline bool parse_text_option(ArgWalker& w, std::initializer_list<TextOption> options) {
  for (const TextOption& t : options) {
    if (w.word() == t.flag) {
      *t.value = w.value();
      return true;
    }
  }
  return false;
}

}  // namespace ibrrt::host
