#!/usr/bin/env bash
# ibrrt side by side with OMPL: writes docs/ompl.md and docs/img/ompl-*.svg (ports/ompl).
#
#   bash scripts/vs-ompl.sh            # the full run: about 40 minutes (2,208 s of runs on 2026-12-12)
#   bash scripts/vs-ompl.sh --quick    # 1 seed, short budgets, into build/vs-ompl/quick/ (a check)
#   bash scripts/vs-ompl.sh --resume   # after an interruption: reuse the runs already done
#   IBRRT_VS_OMPL_WRAP="gdb -batch -ex run -ex bt --args" bash scripts/vs-ompl.sh   # under a debugger
#
# Installs OMPL (Debian's libompl-dev) and the build tools if missing, builds ibrrt-vs-ompl in
# build/vs-ompl, imports the MovingAI sample, and runs every planner on every scene, one run at a
# time. Scenes: the five Table 1 scenes of ports/host/scenes/ that exist (builtin:cluttered-a
# stands in for cluttered-a until its file does), then four MovingAI queries. Seeds: 5 when at
# most two Table 1 scenes exist, else 3 (to stay near 40 minutes); SEEDS=N overrides.
# Planners: ibrrt's IB-RRT*, B-RRT*, RRT* (uniform, and IB-RRT* and RRT* also informed, tuned
# -- ibrrt::tuned_params, ibrrt plan's defaults -- and tuned with a 4,096-node budget) and
# BiRRT; OMPL's RRT* (k-nearest and r-disc), Informed RRT*, BIT*, RRTConnect and BiTRRT.
set -euo pipefail
cd "$(dirname "$0")/.."

quick=0
resume=()
for a in "$@"; do
  case "$a" in
    --quick) quick=1 ;;
    --resume) resume=(--resume) ;;
    *) echo "usage: bash scripts/vs-ompl.sh [--quick] [--resume]" >&2; exit 2 ;;
  esac
done

IBRRT_EXTRA_PACKAGES="libompl-dev" bash scripts/setup.sh
B=build/vs-ompl
cmake -S . -B "$B" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" \
  -DIBRRT_BUILD_TESTS=OFF >/dev/null
cmake --build "$B" --target ibrrt_cli ibrrt_vs_ompl >/dev/null
TOOL="$B/ports/ompl/ibrrt-vs-ompl"
[ -x "$TOOL" ] || { echo "vs-ompl: OMPL was not found by CMake; see ports/ompl/README.md" >&2; exit 1; }

# Budgets per run (seconds): ibrrt's optimisers : OMPL's optimisers.
T1_BUDGET="8:16"
MAI_BUDGET="1:2"
FIRST_BUDGET=10
if [ $quick = 1 ]; then T1_BUDGET="0.4:0.8"; MAI_BUDGET="0.1:0.2"; FIRST_BUDGET=2; fi
PLANNERS=ib-rrt-star,b-rrt-star,rrt-star,ib-rrt-star-informed,rrt-star-informed,birrt
PLANNERS=$PLANNERS,ib-rrt-star-tuned,rrt-star-tuned,ib-rrt-star-4096,rrt-star-4096
PLANNERS=$PLANNERS,RRTstar,RRTstar-rdisc,InformedRRTstar,BITstar,RRTConnect,BiTRRT

# Table 1 (each under either name the scene files have had).
scenes=()
for names in cluttered-a cluttered-b multiple-barriers-3d:3d-barriers \
             narrow-passages-3d:3d-narrow-passages maze-3d:3d-maze; do
  found=""
  for s in ${names//:/ }; do
    if [ -z "$found" ] && [ -f "ports/host/scenes/$s.scene" ]; then found="ports/host/scenes/$s.scene"; fi
  done
  if [ -z "$found" ] && [ "$names" = cluttered-a ]; then found=builtin:cluttered-a; fi
  if [ -n "$found" ]; then scenes+=("$found@$T1_BUDGET"); fi
done
table1=${#scenes[@]}

# The MovingAI sample (docs/benchmarks.md): one query of medium difficulty from four maps.
M=../shared/benchmarks/movingai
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
mkdir -p "$img"

list=$(IFS=,; echo "${scenes[*]}")
${IBRRT_VS_OMPL_WRAP:-} "$TOOL" --scenes "$list" --planners "$PLANNERS" --seeds "$seeds" \
  --first-time-s "$FIRST_BUDGET" --budgets 0.01,0.1,1,2,8,16 \
  --markdown "$docs/ompl.md" --template ports/ompl/ompl.md.in --img-dir "$img" \
  --json "$out/runs.jsonl" "${resume[@]}" --benchmark-log "$out/cluttered-a.log" \
  --benchmark-time-s 0.5 --benchmark-runs 3
