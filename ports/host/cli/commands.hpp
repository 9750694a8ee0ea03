// ibrrt host port — the CLI's subcommands. Each returns the process exit code:
// 0 success (plan: a path was found), 1 no path within the limits, 2 bad input or arguments.
#pragma once

namespace ibrrt::host {

int cmd_plan(int argc, char** argv);    // ibrrt plan SCENE [...]
int cmd_import(int argc, char** argv);  // ibrrt import movingai MAP SCEN --query K | ...
int cmd_wcet(int argc, char** argv);    // ibrrt wcet SCENE [--planner P] [--iterations N] ...
int cmd_bench(int argc,
              char** argv);  // ibrrt bench [--scenes ...] [--planners ...] [--seeds N] ...
int cmd_snapshot(int argc, char** argv);    // ibrrt snapshot SCENE [--planner P] [--at I1,I2] ...
int cmd_optimum(int argc, char** argv);     // ibrrt optimum SCENE [--path] [--svg F] [--bracket]
int cmd_generate(int argc, char** argv);    // ibrrt generate FAMILY [--seed N] [--dim D] ...
int cmd_robustness(int argc, char** argv);  // ibrrt robustness [--families F,...] [--scenes N]

}  // namespace ibrrt::host
