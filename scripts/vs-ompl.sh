#!/usr/bin/env bash
# ibrrt side by side with OMPL: writes docs/ompl.md and docs/img/ompl-*.svg (ports/ompl).
#
#   bash scripts/vs-ompl.sh            # the full run: about 85 minutes on 2 cores (JOBS=2; 5,060 s on 2026-12-18)
#   bash scripts/vs-ompl.sh --quick    # 1 seed, short budgets, into build/vs-ompl/quick/ (a check)
#   bash scripts/vs-ompl.sh --resume   # after an interruption: reuse the runs already done
#   bash scripts/vs-ompl.sh --aps      # docs/ompl-pipelines.md: the tuned planners against
#                                      # OMPL's shortcutting pipelines (APS, RRTConnect +
#                                      # simplifyMax) and RRTConnect on the Table 1 and the ten
#                                      # Figure 9 scenes, 10 seeds, 3 s : 10 s, runs in
#                                      # build/vs-ompl/pipelines/ (--quick and --resume apply)
#   JOBS=1 bash scripts/vs-ompl.sh     # one process, every run in turn (about 2 h 40 min: the 2026-12-18 runs sum to 9,417 s)
#   IBRRT_VS_OMPL_WRAP="gdb -batch -ex run -ex bt --args" bash scripts/vs-ompl.sh   # under a debugger
#
# Installs OMPL (Debian's libompl-dev) and the build tools if missing, builds ibrrt-vs-ompl in
# build/vs-ompl, imports the MovingAI sample, and runs every planner on every scene. Scenes: the
# five Table 1 scenes of ports/host/scenes/ that exist (builtin:cluttered-a stands in for
# cluttered-a until its file does), then four MovingAI queries. Seeds: 5 when at most two Table 1
# scenes exist, else 3; SEEDS=N overrides.
# Planners: ibrrt's IB-RRT*, B-RRT*, RRT* (uniform, and IB-RRT* and RRT* also informed, tuned
# -- ibrrt::tuned_params, ibrrt plan's defaults -- and tuned with a 4,096-node budget) and
# BiRRT; OMPL's RRT* (k-nearest and r-disc), Informed RRT*, BIT*, RRTConnect and BiTRRT.
# Budgets: ibrrt's optimisers 8 s, OMPL's 16 s; on 3D-Narrow Passages and 3D-Maze, where ibrrt
# needs seconds to reach 1.01 c*, OMPL's get 320 s = 40 x ibrrt's budget, so that the cost OMPL
# reaches in 40 x ibrrt's time is measured whatever ibrrt's time is.
# JOBS=N (default: 2, or 1 on a one-core machine) runs the scenes in N processes at once, dealt
# round-robin, each pinned to its own core and writing its own runs file; the page is then
# written from all of them by one more invocation (--resume), which also writes the Benchmark log.
set -euo pipefail
cd "$(dirname "$0")/.."

quick=0
aps=0
resume=()
for a in "$@"; do
  case "$a" in
    --quick) quick=1 ;;
    --resume) resume=(--resume) ;;
    --aps) aps=1 ;;
    *) echo "usage: bash scripts/vs-ompl.sh [--quick] [--resume] [--aps]" >&2; exit 2 ;;
  esac
done

IBRRT_EXTRA_PACKAGES="libompl-dev" bash scripts/setup.sh
B=build/vs-ompl
cmake -S . -B "$B" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" \
  -DIBRRT_BUILD_TESTS=OFF >/dev/null
cmake --build "$B" --target ibrrt_cli ibrrt_vs_ompl >/dev/null
TOOL="$B/ports/ompl/ibrrt-vs-ompl"
[ -x "$TOOL" ] || { echo "vs-ompl: OMPL was not found by CMake; see ports/ompl/README.md" >&2; exit 1; }

if [ $aps = 1 ]; then
  # ibrrt's tuned planners (path optimisation on) against the pipelines users run to get a short
  # path fast, to 1 % and 0.1 % above c*, on the Table 1 and the Figure 9 scenes (docs/benchmarks.md).
  # Budgets: ibrrt 3 s, OMPL 10 s (each stops once within 0.1 %): 10 s is at least 40 x ibrrt's
  # median time to 1 % wherever that is under 250 ms.
  budget="3:10"
  BUDGETS=0.01,0.1,0.3,1,3,10
  FIRST_BUDGET=10
  if [ $quick = 1 ]; then budget="0.3:1"; BUDGETS=0.01,0.1,0.3,1; FIRST_BUDGET=2; fi
  PLANNERS=ib-rrt-star-tuned,rrt-star-tuned,APS,RRTConnect+simplify,RRTConnect
  scenes=()
  D=ports/host/scenes
  for s in cluttered-a cluttered-b multiple-barriers-3d narrow-passages-3d maze-3d fig9-01-maze-2d \
           fig9-02-forest-2d fig9-03-slits-2d fig9-04-bugtrap-2d fig9-05-discs-2d \
           fig9-06-warehouse-2d fig9-07-clutter-3d fig9-08-bugtrap-3d fig9-09-building-3d \
           fig9-10-spheres-3d; do
    scenes+=("$D/$s.scene@$budget")
  done
  table1=5
  out="$B/pipelines"
  [ $quick = 1 ] && out="$B/pipelines-quick"
  mkdir -p "$out"
  seeds=${SEEDS:-10}
  docs=docs
  [ $quick = 1 ] && { seeds=1; docs="$out"; }
  page="$docs/ompl-pipelines.md"
  template=ports/ompl/pipelines.md.in
  img="$docs/img/pipelines"
  page_extra=(--img-link img/pipelines/ompl-)
else
  # Budgets per run (seconds): ibrrt's optimisers : OMPL's optimisers.
  T1_BUDGET="8:16"
  LONG_BUDGET="8:320"
  MAI_BUDGET="1:2"
  FIRST_BUDGET=10
  BUDGETS=0.01,0.1,1,2,8,16,320
  if [ $quick = 1 ]; then
    T1_BUDGET="0.4:0.8"; LONG_BUDGET="0.4:1.6"; MAI_BUDGET="0.1:0.2"; FIRST_BUDGET=2
    BUDGETS=0.01,0.1,0.4,0.8,1.6
  fi
  PLANNERS=ib-rrt-star,b-rrt-star,rrt-star,ib-rrt-star-informed,rrt-star-informed,birrt
  PLANNERS=$PLANNERS,ib-rrt-star-tuned,rrt-star-tuned,ib-rrt-star-4096,rrt-star-4096
  PLANNERS=$PLANNERS,RRTstar,RRTstar-rdisc,InformedRRTstar,BITstar,RRTConnect,BiTRRT
  PLANNERS=$PLANNERS,RRTConnect+simplify,APS

  # Table 1 (each under either name the scene files have had).
  scenes=()
  for names in cluttered-a cluttered-b multiple-barriers-3d:3d-barriers \
               narrow-passages-3d:3d-narrow-passages maze-3d:3d-maze; do
    found=""
    for s in ${names//:/ }; do
      if [ -z "$found" ] && [ -f "ports/host/scenes/$s.scene" ]; then found="ports/host/scenes/$s.scene"; fi
    done
    if [ -z "$found" ] && [ "$names" = cluttered-a ]; then found=builtin:cluttered-a; fi
    budget=$T1_BUDGET
    case "$names" in narrow-passages-3d* | maze-3d*) budget=$LONG_BUDGET ;; esac
    if [ -n "$found" ]; then scenes+=("$found@$budget"); fi
  done
  table1=${#scenes[@]}

  # The MovingAI sample (docs/benchmarks.md): one query of medium difficulty from four maps.
  M=data/benchmarks/movingai
  out="$B/vs-ompl"
  [ $quick = 1 ] && out="$B/quick"
  mkdir -p "$out/scenes"
  while read -r name map scen query; do
    f="$out/scenes/$name.scene"
    "$B/ports/host/ibrrt" import movingai "$M/maps/$map" "$M/scen/$scen" --query "$query" >"$f"
    scenes+=("$f@$MAI_BUDGET")
  done <<'QUERIES'
  movingai-berlin-q600 Berlin_0_256.map Berlin_0_256.map.scen 600
  movingai-denver-q401 Denver_1_256.map Denver_1_256.map.scen 401
  movingai-ar0500sr-q26 AR0500SR.map AR0500SR.map.scen200 26
  movingai-maze32-q301 maze512-32-9.map maze512-32-9.map.scen 301
QUERIES

  seeds=${SEEDS:-$([ "$table1" -le 2 ] && echo 5 || echo 3)}
  docs=docs
  img=docs/img
  if [ $quick = 1 ]; then seeds=1; docs="$out"; img="$out/img"; fi
  page="$docs/ompl.md"
  template=ports/ompl/ompl.md.in
  page_extra=(--benchmark-log "$out/cluttered-a.log" --benchmark-time-s 0.5 --benchmark-runs 3)
fi
mkdir -p "$img"

jobs=${JOBS:-$([ "$(nproc)" -ge 2 ] && echo 2 || echo 1)}
[ "$jobs" -ge 1 ] 2>/dev/null || { echo "vs-ompl: JOBS must be a positive number" >&2; exit 2; }
[ "$jobs" -gt "${#scenes[@]}" ] && jobs=${#scenes[@]}
common=(--planners "$PLANNERS" --seeds "$seeds" --first-time-s "$FIRST_BUDGET" --budgets "$BUDGETS")
[ $aps = 1 ] && common+=(--eps 0.01,0.001)
list=$(IFS=,; echo "${scenes[*]}")
t0=$(date +%s)
note=""
if [ "$jobs" -gt 1 ]; then
  # The shards: scene i goes to process i mod JOBS, pinned to core i mod nproc. With --resume,
  # every shard may reuse any run that an earlier invocation (sharded or not) saved.
  load0=$(cut -d' ' -f1-3 /proc/loadavg)
  if [ ${#resume[@]} -gt 0 ]; then
    cat "$out"/runs.jsonl "$out"/shard-*.jsonl 2>/dev/null >"$out/earlier.jsonl" || true
  fi
  rm -f "$out"/shard-*.jsonl "$out"/shard-*.log
  pids=()
  shard_names=()
  for ((j = 0; j < jobs; j++)); do
    part=()
    names=()
    for ((i = j; i < ${#scenes[@]}; i += jobs)); do
      part+=("${scenes[$i]}")
      n=${scenes[$i]%@*}; n=${n##*/}; names+=("${n%.scene}")
    done
    shard_names+=("$(IFS=,; echo "${names[*]}" | sed 's/,/, /g')")
    if [ ${#resume[@]} -gt 0 ]; then cp "$out/earlier.jsonl" "$out/shard-$j.jsonl"; fi
    core=$((j % $(nproc)))
    taskset -c $core ${IBRRT_VS_OMPL_WRAP:-} "$TOOL" --scenes "$(IFS=,; echo "${part[*]}")" \
      "${common[@]}" --json "$out/shard-$j.jsonl" "${resume[@]}" >"$out/shard-$j.log" 2>&1 &
    pids+=($!)
    echo "vs-ompl: shard $((j + 1)) of $jobs (core $core): ${shard_names[$j]}; log $out/shard-$j.log" >&2
  done
  failed=0
  for ((j = 0; j < jobs; j++)); do
    if ! wait "${pids[$j]}"; then
      echo "vs-ompl: shard $((j + 1)) failed; see $out/shard-$j.log (rerun with --resume)" >&2
      failed=1
    fi
  done
  [ $failed = 0 ] || exit 1
  for ((j = 0; j < jobs; j++)); do cat "$out/shard-$j.jsonl"; done >"$out/runs.jsonl"
  wall=$(($(date +%s) - t0))
  note="The runs were made by $jobs processes at once (\`JOBS=$jobs\`), each pinned to its own core"
  note="$note and each with OMPL's RNG seeded once with 1"
  for ((j = 0; j < jobs; j++)); do note="$note; process $((j + 1)): ${shard_names[$j]}"; done
  if [ ${#resume[@]} -gt 0 ]; then
    note="$note. With --resume they reused the runs that earlier invocations had saved; this one's took $wall s, on $(date -u +%Y-%m-%d)."
  else
    note="$note. They took $wall s of wall-clock time together, on $(date -u +%Y-%m-%d)."
  fi
  note="$note The load average was $load0 when they started (the Machine table's is that of the"
  written="This page and the Benchmark log were then written"
  [ $aps = 1 ] && written="This page was then written"
  note="$note invocation that wrote this page). $written"
  note="$note from their runs by the command above"
  resume=(--resume)
fi
${IBRRT_VS_OMPL_WRAP:-} "$TOOL" --scenes "$list" "${common[@]}" \
  --markdown "$page" --template "$template" --img-dir "$img" \
  --json "$out/runs.jsonl" "${resume[@]}" "${page_extra[@]}" ${note:+--note "$note"}
echo "vs-ompl: wrote $page ($(($(date +%s) - t0)) s)" >&2
