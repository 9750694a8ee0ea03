// ibrrt — the host command-line tool. Each subcommand is one row of kSubcommands.
#include <cstdio>
#include <exception>
#include <new>
#include <string_view>

#include "cli/commands.hpp"

namespace {

struct Subcommand {
  const char* name;
  int (*run)(int argc, char** argv);  // argv[0] is the subcommand's name
  const char* summary;
};

constexpr Subcommand kSubcommands[] = {
    {"plan", ibrrt::host::cmd_plan, "plan a path in a scene (ibrrt plan --help)"},
    {"import", ibrrt::host::cmd_import,
     "convert a benchmark map into a scene (ibrrt import --help)"},
    {"wcet", ibrrt::host::cmd_wcet, "time every iteration of a run (ibrrt wcet --help)"},
    {"bench", ibrrt::host::cmd_bench, "planners x scenes x seeds statistics (ibrrt bench --help)"},
    {"snapshot", ibrrt::host::cmd_snapshot, "trees and path as SVG (ibrrt snapshot --help)"},
    {"optimum", ibrrt::host::cmd_optimum, "the exact optimum of a scene (ibrrt optimum --help)"},
    {"generate", ibrrt::host::cmd_generate,
     "a scene from a generated family (ibrrt generate --help)"},
    {"robustness", ibrrt::host::cmd_robustness,
     "every planner on many generated scenes (ibrrt robustness --help)"},
};

void print_usage(std::FILE* to) {
  std::fputs("usage: ibrrt COMMAND [ARGS]\ncommands:\n", to);
  for (const Subcommand& c : kSubcommands) std::fprintf(to, "  %-8s %s\n", c.name, c.summary);
  std::fputs("Exit status: 0 success, 1 no path within the limits, 2 bad input or arguments.\n",
             to);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs("ibrrt: missing command (see 'ibrrt --help')\n", stderr);
    return 2;
  }
  const std::string_view command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") {
    print_usage(stdout);
    return 0;
  }
  for (const Subcommand& c : kSubcommands) {
    if (command != c.name) continue;
    try {
      return c.run(argc - 1, argv + 1);
    } catch (const std::bad_alloc&) {
      std::fputs("ibrrt: out of memory\n", stderr);
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ibrrt: %s\n", e.what());
      return 2;
    }
  }
  std::fprintf(stderr, "ibrrt: unknown command '%s' (see 'ibrrt --help')\n", argv[1]);
  return 2;
}
