// Test support: running the built `ibrrt` tool (IBRRT_CLI, set by tests/CMakeLists.txt when the
// tool is built) and reading what it writes: its exit code, stdout and stderr, files in a
// per-process temporary folder, and its JSON reports.
#pragma once

#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "report/json.hpp"

namespace ibrrt::test {

namespace fs = std::filesystem;

// A folder of this test process's own (the process id in its name, so parallel tests never
// share one).
inline const fs::path& temp_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("ibrrt_test_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes text to temp_dir()/name; returns the file's path.
inline std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path p = temp_dir() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

// The exit status of a shell command line (-1 if it did not exit normally).
inline int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

#ifdef IBRRT_CLI
struct CliRun {
  int code = -1;
  std::string out, err;
};

// Runs `ibrrt ARGS` (ARGS go through the shell as written: quote paths with ').
inline CliRun run_cli(const std::string& args) {
  const fs::path out = temp_dir() / "stdout.txt", err = temp_dir() / "stderr.txt";
  CliRun r;
  r.code = shell(std::string("'") + IBRRT_CLI + "' " + args + " >'" + out.string() + "' 2>'" +
                 err.string() + "'");
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}
#endif

// text as one JSON object (REQUIREd).
inline host::Json parse_object(const std::string& text) {
  host::Json v;
  std::string err;
  REQUIRE_MESSAGE(host::parse_json(text, v, err), err, "\n", text);
  REQUIRE(v.is_object());
  return v;
}

// The member `name` of an object (REQUIREd to exist).
inline const host::Json& field(const host::Json& v, const char* name) {
  REQUIRE_MESSAGE(v.contains(name), "missing field ", name);
  return v[name];
}

}  // namespace ibrrt::test
