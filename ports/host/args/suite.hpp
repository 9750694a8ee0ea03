// ibrrt host port — the options of a benchmark suite (planners x scenes x seeds) that `ibrrt
// bench` (cli/cmd_bench.cpp) and `ibrrt-vs-ompl` (ports/ompl/tools/vs_ompl.cpp) share, read
// once here so they keep one spelling, one meaning and one range each:
//
//   --scenes S1,S2   scenes to run (appended, in order; each tool says what a scene may be)
//   --planners P1,P2 planners to run (each tool checks the names; none: the tool's default)
//   --seeds N        seeds per scene and planner, in [1, 1000000]
//   --first-seed K   the first seed (K .. K+N-1), in [0, 2^63-1]
//   --eps E1,E2      targets (1 + E) c*, each E > 0, at least one
//   --nodes N        node cap, in [kMinNodes, kMaxNodesLimit]
//   --no-stop        run past the smallest target
//   --markdown FILE  write the Markdown report to FILE
//   --json FILE      write the runs as JSON to FILE
//   --quiet          no progress lines on stderr
//
// and the way both report a bad command line: `TOOL: WHAT` on stderr, exit code 2.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <initializer_list>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "args/args.hpp"
#include "ibrrt/params.hpp"

namespace ibrrt::host {

// The shared options. Each tool sets its own defaults (seeds, eps, nodes) before parsing.
struct SuiteOptions {
  std::vector<std::string> scenes;  // as given, in order
  bool scenes_given = false;        // --scenes was given (perhaps with an empty list)
  std::vector<std::string> planners;
  int seeds = 1;
  std::uint64_t first_seed = 1;
  std::vector<double> eps{0.01};
  std::int32_t nodes = 1'000'000;
  bool stop_at_target = true;
  std::string markdown, json;
  bool quiet = false;
};

// Reads the word w is at when it is one of the shared options (and its value): true then,
// false for any other word. A bad value throws UsageError.
inline bool parse_suite_option(ArgWalker& w, SuiteOptions& o) {
  const std::string& a = w.word();
  if (a == "--scenes") {
    for (const auto& s : split_list(w.value())) o.scenes.push_back(s);
    o.scenes_given = true;
  } else if (a == "--planners") {
    o.planners = split_list(w.value());
  } else if (a == "--seeds") {
    o.seeds = static_cast<int>(parse_int(a, w.value(), 1, 1'000'000));
  } else if (a == "--first-seed") {
    o.first_seed = static_cast<std::uint64_t>(parse_int(a, w.value(), 0, INT64_MAX));
  } else if (a == "--eps") {
    o.eps.clear();
    for (const auto& e : split_list(w.value())) {
      const double v = parse_double(a, e);
      if (!(v > 0)) throw UsageError("--eps values must be > 0");
      o.eps.push_back(v);
    }
    if (o.eps.empty()) throw UsageError("--eps needs at least one value");
  } else if (a == "--nodes") {
    o.nodes = static_cast<std::int32_t>(parse_int(a, w.value(), kMinNodes, kMaxNodesLimit));
  } else if (a == "--no-stop") {
    o.stop_at_target = false;
  } else if (a == "--markdown") {
    o.markdown = w.value();
  } else if (a == "--json") {
    o.json = w.value();
  } else if (a == "--quiet") {
    o.quiet = true;
  } else {
    return false;
  }
  return true;
}

// Reads argv[1..] (argv[0] is the tool's or the command's name): `--help` or `-h` prints usage
// and exits 0; the shared options go into o, the text options into their strings, and every
// other word to own(w), which reads the tool's own options (and says what it does not know).
template <typename Own>
void read_suite_command_line(int argc, char** argv, std::string_view usage, SuiteOptions& o,
                             std::initializer_list<TextOption> text, Own&& own) {
  for (ArgWalker w(argc, argv); w.next();) {
    if (w.word() == "--help" || w.word() == "-h") {
      std::cout << usage;
      std::exit(0);
    }
    if (!parse_suite_option(w, o) && !parse_text_option(w, text)) own(w);
  }
}

// A bad command line: prints `TOOL: WHAT` on stderr and exits with code 2.
[[noreturn]] inline void exit_usage(std::string_view tool, std::string_view what) {
  std::cerr << tool << ": " << what << "\n";
  std::exit(2);
}

}  // namespace ibrrt::host
