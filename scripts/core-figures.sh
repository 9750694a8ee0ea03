#!/usr/bin/env bash
# The core issue's figures on 2D-Cluttered (A): for each planner over SEEDS seeds (default 20),
# the median iterations and time to the first solution and to a cost <= 93.39 (1% above the
# exact optimum 92.4647), the iteration rate with 100,000 nodes in the trees (mean over
# iterations 100,001-110,000, from `ibrrt wcet --csv`), and bytes per node.
# Usage: scripts/core-figures.sh [SEEDS] [MAX_ITERATIONS]   (prints a Markdown table)
set -euo pipefail
cd "$(dirname "$0")/.."
seeds=${1:-20}
max_it=${2:-3000000}
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release --target ibrrt_cli >/dev/null
ibrrt=./build/release/ports/host/ibrrt
out=$(mktemp -d)
for planner in rrt-star b-rrt-star ib-rrt-star; do
  for seed in $(seq 1 "$seeds"); do
    "$ibrrt" plan builtin:cluttered-a --planner "$planner" --seed "$seed" --until-cost 93.39 \
      --iterations "$max_it" --nodes "$((max_it + 2))" --json > "$out/$planner-$seed.json" || true
  done
  "$ibrrt" wcet builtin:cluttered-a --planner "$planner" --iterations 110000 --nodes 200000 \
    --csv "$out/$planner-wcet.csv" > /dev/null
done
python3 - "$out" "$seeds" <<'PY'
import json, statistics, sys, csv
out, seeds = sys.argv[1], int(sys.argv[2])
print(f"2D-Cluttered (A), {seeds} seeds; 'reached' = cost <= 93.39; medians over the seeds that got there.\n")
print("| planner | first solution: iterations | time s | reached (of %d) | iterations to 93.39 | time s | it/s at 100k nodes | bytes/node |" % seeds)
print("|---|---|---|---|---|---|---|---|")
for p in ["rrt-star", "b-rrt-star", "ib-rrt-star"]:
    runs = [json.load(open(f"{out}/{p}-{s}.json")) for s in range(1, seeds + 1)]
    first = [r for r in runs if r["first_solution_iteration"] is not None]
    reached = [r for r in runs if r["cost"] is not None and r["cost"] <= 93.39]
    med = lambda xs: statistics.median(xs) if xs else float("nan")
    with open(f"{out}/{p}-wcet.csv") as f:
        ns = [int(row["ns"]) for row in csv.DictReader(f)][100000:110000]
    rate = len(ns) / (sum(ns) * 1e-9) if ns else float("nan")
    print(f"| {p} | {med([r['first_solution_iteration'] for r in first]):.0f} | "
          f"{med([r['first_solution_s'] for r in first]):.3f} | {len(reached)} | "
          f"{med([r['iterations'] for r in reached]):.0f} | {med([r['elapsed_s'] for r in reached]):.2f} | "
          f"{rate:.0f} | {runs[0]['bytes_per_node']:.2f} |")
PY
rm -rf "$out"
