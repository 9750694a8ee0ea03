#!/usr/bin/env bash
# Instructions per iteration on the Cortex-M4F under QEMU -icount: builds the firmware
# (run.sh --build-only) and runs ibrrt_cm_wcet's --wcet jobs (src/wcet.hpp), one QEMU run per
# planner and scene, then prints a Markdown table (docs/wcet.md, "Instructions per iteration on
# Cortex-M4 under QEMU -icount"). On 2D-Cluttered (A), whose optimum the firmware knows, the
# table also gives the iteration at which the best cost first came within 1.01 c* and 1.001 c*,
# and the instructions of all steps up to it.
#
#   ports/cortex-m/wcet.sh [--build DIR] [--iterations N] [--planners "P..."] [--scenes "2d 3d"]
#                          [--seed S] [--tuned] [--empty] [--check] [--timeout SECONDS]
#
#   --iterations N  per run (default 1000000)
#   --planners      any of rrt-star b-rrt-star ib-rrt-star birrt (default: all four)
#   --scenes        2d (2D-Cluttered (A)) and/or 3d (barriers-3d) (default: both)
#   --tuned         tuned_params() under the caps (informed, pruning, path bias, path optimisation: 4 checks a step) instead of
#                   uniform sampling without pruning
#   --empty         also the empty loop: the two tick reads around nothing (the timer's floor)
#   --check         fail unless every run's bins add up to its iterations and
#                   min <= median <= p99 <= p99.9 <= max (the ctest test cortex_m_wcet)
#   --timeout S     per QEMU run (default 7200)
#   --out DIR       where each run's raw output goes (default DIR/wcet, --build's DIR)
#   --reuse         run nothing: the table from the outputs the last runs left in DIR/wcet (runs
#                   of different lengths can be combined this way; the iterations column says)
#
# Run it at low priority on one core if the machine is shared (taskset -c 1 nice -n 19 ...):
# -icount makes the counts independent of the host's load, only the run time depends on it.
# The raw output of each run is left in DIR/wcet/ (or --out). Exit 77 where the cross tools are missing.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$root/build/cortex-m
iterations=1000000
planners="rrt-star b-rrt-star ib-rrt-star birrt"
scenes="2d 3d"
seed=1
tuned=0
empty=0
check=0
reuse=0
timeout_s=7200
out=""
while (($#)); do
  case $1 in
    --build) build=${2:?}; shift 2 ;;
    --iterations) iterations=${2:?}; shift 2 ;;
    --planners) planners=${2?}; shift 2 ;;
    --scenes) scenes=${2:?}; shift 2 ;;
    --seed) seed=${2:?}; shift 2 ;;
    --tuned) tuned=1; shift ;;
    --empty) empty=1; shift ;;
    --check) check=1; shift ;;
    --reuse) reuse=1; shift ;;
    --out) out=${2:?}; shift 2 ;;
    --timeout) timeout_s=${2:?}; shift 2 ;;
    -h|--help) sed -n '2,25p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "wcet.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

for tool in arm-none-eabi-g++ qemu-system-arm cmake; do
  command -v "$tool" >/dev/null || { echo "SKIPPED: $tool is missing (see run.sh)"; exit 77; }
done

mkdir -p "$build"
build=$(cd "$build" && pwd)
if ((!reuse)); then
  "$here/run.sh" --build "$build" --build-only >/dev/null 2>"$build/wcet-build.log" ||
    { cat "$build/wcet-build.log" >&2; echo "wcet.sh: the firmware did not build" >&2; exit 1; }
fi
elf=$build/fw/ibrrt_cm_wcet.elf
out=${out:-$build/wcet}
mkdir -p "$out"

fail() { echo "FAIL: $*" >&2; exit 1; }

# One QEMU run of the firmware with the given arguments; its output in $out/NAME.txt.
qemu_run() {
  local name=$1
  shift
  if ((reuse)); then
    [[ -f $out/$name.txt ]] || fail "--reuse: no output $out/$name.txt"
    return 0
  fi
  local semi="enable=on,target=native,chardev=semihost,arg=ibrrt_cm_wcet" a
  for a in "$@"; do semi+=",arg=$a"; done
  local status=0 TIMEFORMAT="%R %U %S"
  # Wall and CPU seconds of the run: on a shared core the wall time is mostly waiting.
  { time { timeout "$timeout_s" qemu-system-arm -M mps2-an386 -display none -monitor none \
    -serial none -chardev stdio,id=semihost,mux=off -semihosting-config "$semi" -icount shift=0 \
    -kernel "$elf" </dev/null >"$out/$name.txt" 2>&1 || status=$?; }; } 2>"$out/$name.time"
  awk '{ printf "qemu_seconds %.1f cpu %.1f\n", $1, $2 + $3 }' "$out/$name.time" >>"$out/$name.txt"
  ((status == 0)) || { cat "$out/$name.txt" >&2; fail "$name: firmware exit status $status"; }
}

# The table row of one run's output.
row() {
  local scene=$1 file=$2
  awk -v scene="$scene" -v check="$check" -v name="$(basename "$file" .txt)" '
    function field(line, key,   n, a, i) {
      n = split(line, a, " ")
      for (i = 1; i < n; ++i) if (a[i] == key) return a[i + 1]
      return ""
    }
    function met(r, limit) { return r + 0 <= limit ? "yes" : sprintf("no (%.1fx the target)", r / limit) }
    / wcet / { planner = field($0, "planner"); its = field($0, "iterations") }
    /wcet_result/ { cost = field($0, "cost"); status = field($0, "status") }
    /wcet_instructions/ { min = field($0, "min"); med = field($0, "median"); p99 = field($0, "p99")
                          p999 = field($0, "p999"); max = field($0, "max"); over = field($0, "over") }
    /wcet_ratio/ { r1 = field($0, "p999/median"); r2 = field($0, "max/median") }
    /wcet_bins/ { sum = field($0, "sum"); overflow = field($0, "overflow") }
    /wcet_slowest / { slow = $0; sub(/.*wcet_slowest iteration /, "", slow) }
    /wcet_slowest_more/ { more = $0; sub(/.*wcet_slowest_more /, "", more) }
    /wcet_slowest_path/ { more_path = $0; sub(/.*wcet_slowest_path /, "", more_path) }
    /wcet_target/ { e = field($0, "eps"); it = field($0, "iteration")
                    tgt[e] = it == "" ? "not reached" : sprintf("%s it, %.0f M instr.", it, field($0, "instructions") / 1e6) }
    /^qemu_seconds/ { secs = $2; cpu = $4 }
    END {
      if (check) {
        if (sum != its || over != its) { print "FAIL: " name ": bins add up to " sum ", " over " samples, " its " iterations" > "/dev/stderr"; exit 1 }
        if (!(min + 0 <= med + 0 && med + 0 <= p99 + 0 && p99 + 0 <= p999 + 0 && p999 + 0 <= max + 0)) {
          print "FAIL: " name ": percentiles out of order: " min " " med " " p99 " " p999 " " max > "/dev/stderr"; exit 1 }
      }
      if (planner == "empty") { t1 = "-"; t2 = "-" } else { t1 = met(r1, 5); t2 = met(r2, 10) }
      if (cpu == "") cpu = secs " (wall)"  # outputs of a wcet.sh that did not time the CPU
      # Only the counters that are not zero, to keep the row readable.
      n = split(slow " " more " " more_path, c, " "); s = "iteration " c[1]
      for (i = 2; i < n; i += 2) if (c[i + 1] != "0") s = s ", " c[i] " " c[i + 1]
      if (planner == "empty") s = "-"
      t01 = ("0.010" in tgt) ? tgt["0.010"] : "-"
      t001 = ("0.001" in tgt) ? tgt["0.001"] : "-"
      printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", \
        scene, planner, its, min, med, p99, p999, max, r1, t1, r2, t2, t01, t001, s, cpu
    }' "$file"
}

mode=()
((tuned)) && mode=(--tuned)
rows=()
if ((empty)); then
  qemu_run empty --wcet empty --iterations "$iterations"
  rows+=("$(row "-" "$out/empty.txt")")
fi
for scene in $scenes; do
  case $scene in
    2d) label="2D-Cluttered (A)" ;;
    3d) label="barriers-3d" ;;
    *) fail "unknown scene '$scene'" ;;
  esac
  for p in $planners; do
    name=$scene-$p$( ((tuned)) && echo -tuned || true)
    qemu_run "$name" --wcet "$p" --job "$scene" --iterations "$iterations" --seed "$seed" \
      "${mode[@]}"
    rows+=("$(row "$label" "$out/$name.txt")") || exit 1
  done
done

config="bounded_params() + BudgetPolicy::recycle, uniform sampling, no pruning"
((tuned)) && config="bounded_params(tuned_params()) + BudgetPolicy::recycle (informed, pruning, path bias, path optimisation: 4 checks and 4 vertices a step, 256 points)"
if ((reuse)); then
  how="the outputs of the last ports/cortex-m/wcet.sh runs, seed $seed"
else
  how="ports/cortex-m/wcet.sh --iterations $iterations --seed $seed$( ((tuned)) && echo " --tuned" || true)"
fi
echo "_${how}:" \
  "ibrrt_cm_wcet, 4,096 nodes, $config; instructions = SysTick ticks x 40 under qemu -icount" \
  "shift=0 (resolution 40); $(qemu-system-arm --version | head -n1)._"
echo
echo "| scene | planner | iterations | min | median | p99 | p99.9 | max | p99.9/median | ≤ 5 | max/median | ≤ 10 | to 1.01 c* | to 1.001 c* | slowest iteration's counters (non-zero) | QEMU CPU s |"
echo "|---|---|--:|--:|--:|--:|--:|--:|--:|---|--:|---|--:|--:|---|--:|"
printf '%s\n' "${rows[@]}"
((check)) && echo "ok: every run's histogram adds up to its iterations and its percentiles are ordered"
exit 0
