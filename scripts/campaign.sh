#!/usr/bin/env bash
# The measurement campaign behind docs/results.md: the paper's Table 1 (50 seeds), Figure 9
# (20 seeds), Figure 10, the tree snapshots (Figures 2-8), the MovingAI runs and the radius
# experiment, written to docs/results/ (tables and SVG charts) and out/campaign/ (raw CSV/JSON),
# and spliced into docs/results.md between its <!-- campaign:NAME --> markers.
#
#   bash scripts/campaign.sh            # the full campaign (sized for < 90 min on 2 idle cores:
#                                       # node cap 2,000,000 in 2D and 150,000 in 3D, see
#                                       # docs/results.md "Budget")
#   bash scripts/campaign.sh --reduced  # a quick run (few seeds, small cap), labelled as such
#   bash scripts/campaign.sh --splice   # only splice docs/results/*.md into docs/results.md
#
# Settings (environment): ONLY (sections to run, default all: "table1 figure9 figure10 radius
# movingai snapshots mbm"), NODES (node cap of the 2D scenes, both trees), NODES_3D (of the 3D
# scenes), SEEDS_TABLE1, SEEDS_FIG9, JOBS,
# TABLE1 / FIG9 (scene arguments for `ibrrt bench`: files, a folder, or @LIST), BUILD (dir).
# Scenes: ports/host/scenes/table1.list and figure9.list when they exist, else the *.scene files
# of that folder by name (Figure 9: fig9-*.scene; MotionBenchMaker: mbm-*.scene, a section of
# their own with MBM_SEEDS seeds of MBM_ITERATIONS iterations; Table 1: the others).
set -euo pipefail
cd "$(dirname "$0")/.."

# Splices every docs/results/NAME.md between <!-- campaign:NAME --> and <!-- /campaign:NAME -->
# of docs/results.md.
splice() {
  local frag name
  for frag in docs/results/*.md; do
    name=$(basename "$frag" .md)
    grep -qx "<!-- campaign:$name -->" docs/results.md || continue
    awk -v begin_mark="<!-- campaign:$name -->" -v end_mark="<!-- /campaign:$name -->" -v frag="$frag" '
      $0 == begin_mark { print; while ((getline line < frag) > 0) print line; skip = 1; next }
      $0 == end_mark { skip = 0 }
      !skip { print }' docs/results.md >docs/results.md.tmp
    mv docs/results.md.tmp docs/results.md
  done
}

reduced=0
case "${1:-}" in
  --reduced) reduced=1 ;;
  --splice) splice; exit 0 ;;  # only re-splice docs/results/*.md into docs/results.md
esac

NODES=${NODES:-2000000}
NODES_3D=${NODES_3D:-150000}
SEEDS_TABLE1=${SEEDS_TABLE1:-50}
SEEDS_FIG9=${SEEDS_FIG9:-20}
JOBS=${JOBS:-2}
FIG10_ITERATIONS=${FIG10_ITERATIONS:-200000}
FIG10_SEEDS=${FIG10_SEEDS:-10}
MOVINGAI_SEEDS=${MOVINGAI_SEEDS:-3}
if ((reduced)); then
  NODES=${REDUCED_NODES:-200000}
  NODES_3D=${REDUCED_NODES_3D:-100000}
  SEEDS_TABLE1=${REDUCED_SEEDS_TABLE1:-10}
  SEEDS_FIG9=${REDUCED_SEEDS_FIG9:-5}
  FIG10_ITERATIONS=50000
  FIG10_SEEDS=3
  MOVINGAI_SEEDS=1
fi
BUILD=${BUILD:-build/campaign}
SCENES_DIR=ports/host/scenes
SHARED=${SHARED:-data/benchmarks}
RESULTS=docs/results
RAW=out/campaign
mkdir -p "$RESULTS" "$RAW"

# --- build (the same flags as the project's release build)
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" \
  -DIBRRT_BUILD_OMPL=OFF >/dev/null
cmake --build "$BUILD" --target ibrrt_cli >/dev/null
IBRRT=$BUILD/ports/host/ibrrt

# --- scene lists
scene_args() {  # $1: table1 | figure9
  if [[ -f "$SCENES_DIR/$1.list" ]]; then
    echo "@$SCENES_DIR/$1.list"
    return
  fi
  local f base out=()
  for f in "$SCENES_DIR"/*.scene; do
    [[ -e "$f" ]] || continue
    base=$(basename "$f")
    case "$base" in
      fig9-*) [[ "$1" == figure9 ]] && out+=("$f") ;;
      mbm-*) [[ "$1" == mbm ]] && out+=("$f") ;;
      *) [[ "$1" == table1 ]] && out+=("$f") ;;
    esac
  done
  if ((${#out[@]} == 0)); then
    [[ "$1" == table1 ]] && echo "builtin:cluttered-a"
    return
  fi
  local IFS=,
  echo "${out[*]}"
}
TABLE1=${TABLE1:-$(scene_args table1)}
FIG9=${FIG9:-$(scene_args figure9)}
MBM=${MBM:-$(scene_args mbm)}
MBM_SEEDS=${MBM_SEEDS:-10}
MBM_ITERATIONS=${MBM_ITERATIONS:-20000}
# The Table 1 scene for Figure 10 and the snapshots: the first of the list.
first_scene() {
  local s=${1%%,*}
  if [[ "$s" == @* ]]; then
    s=$(grep -v '^[[:space:]]*#' "${s#@}" | grep -v '^[[:space:]]*$' | head -1 | sed 's/[[:space:]]*#.*//')
    [[ "$s" == builtin:* || "$s" == /* ]] || s="$SCENES_DIR/$s"
  fi
  echo "$s"
}
FIG10_SCENE=${FIG10_SCENE:-$(first_scene "$TABLE1")}

machine="$(uname -sr), $(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
label="full campaign"
((reduced)) && label="REDUCED campaign (fewer seeds, smaller node cap: not the published numbers)"
t_start=$(date +%s)

# Writes docs/results/NAME.md: a header with the exact command and its wall time, then the
# command's Markdown output.
section() {  # NAME TITLE COMMAND...
  local name=$1 title=$2
  shift 2
  local t0 t1
  echo "== $title" >&2
  t0=$(date +%s)
  "$@" --markdown "$RAW/$name.body.md" >/dev/null
  t1=$(date +%s)
  {
    echo "_${label}; $(date -u +%Y-%m-%d); ${machine}; wall time $((t1 - t0)) s._"
    echo
    echo '```'
    echo "${*/#$IBRRT/ibrrt}"
    echo '```'
    cat "$RAW/$name.body.md"
  } >"$RESULTS/$name.md"
}

common=(--nodes "$NODES" --nodes-3d "$NODES_3D" --jobs "$JOBS" --eps 0.01,0.05)
ONLY=${ONLY:-table1 figure9 figure10 radius movingai snapshots mbm}
want() { [[ " $ONLY " == *" $1 "* ]]; }

want table1 && section table1 "Table 1 ($TABLE1, $SEEDS_TABLE1 seeds)" \
  "$IBRRT" bench --scenes "$TABLE1" --seeds "$SEEDS_TABLE1" "${common[@]}" \
  --csv "$RAW/table1.csv" --json "$RAW/table1.json" --plots "$RESULTS/table1-"

if ! want figure9; then
  :
elif [[ -n "$FIG9" ]]; then
  section figure9 "Figure 9 ($FIG9, $SEEDS_FIG9 seeds)" \
    "$IBRRT" bench --scenes "$FIG9" --seeds "$SEEDS_FIG9" "${common[@]}" \
    --csv "$RAW/figure9.csv" --json "$RAW/figure9.json" --plots "$RESULTS/figure9-"
else
  echo "_No Figure 9 scenes in $SCENES_DIR yet._" >"$RESULTS/figure9.md"
fi

# One job: the ratios are of times, which a run on the other core would disturb.
# MotionBenchMaker scenes: no exact optimum is known (sphere robot, cylinders), so the runs go
# to a fixed iteration budget and the tables give the first solution and the cost reached.
if want mbm && [[ -n "$MBM" ]]; then
  section mbm "MotionBenchMaker scenes ($MBM, $MBM_SEEDS seeds)" \
    "$IBRRT" bench --scenes "$MBM" --seeds "$MBM_SEEDS" --iterations "$MBM_ITERATIONS" \
    --no-stop --jobs "$JOBS" --csv "$RAW/mbm.csv" --json "$RAW/mbm.json"
fi

want figure10 && section figure10 "Figure 10 ($FIG10_SCENE)" \
  "$IBRRT" bench --scenes "$FIG10_SCENE" --planners ib-rrt-star,rrt-star,birrt --no-stop \
  --iterations "$FIG10_ITERATIONS" --seeds "$FIG10_SEEDS" --nodes "$NODES" --jobs 1 \
  --csv "$RAW/figure10.csv" --json "$RAW/figure10.json" --plots "$RESULTS/figure10-"

# Does the near radius, rather than the tree selection, set the convergence per iteration?
# gamma 200 is the radius of the authors' code (gamma 1 on states divided by the 200-unit
# workspace), 0 this library's default (304 here), 600 a larger one. cluttered-a only.
if want radius && [[ "$FIG10_SCENE" == builtin:cluttered-a || "$FIG10_SCENE" == */cluttered-a.scene ]]; then
  for g in 0 200 600; do
    section "radius-g$g" "radius experiment, gamma $g" \
      "$IBRRT" bench --scenes "$FIG10_SCENE" --planners ib-rrt-star,rrt-star --no-stop \
      --iterations 1000000 --seeds $((reduced ? 2 : 5)) --nodes 1000000 \
      --jobs "$JOBS" --eps 0.01,0.02,0.05 --gamma "$g" \
      --csv "$RAW/radius-g$g.csv" --json "$RAW/radius-g$g.json" --plots "$RESULTS/radius-g$g-"
  done
fi

# Only the radius experiment's convergence charts are of interest (and Figure 10's ratios).
rm -f "$RESULTS"/radius-g*-*boxplot.svg "$RESULTS"/radius-g*-time-ratio.svg "$RESULTS"/figure10-*boxplot.svg

if want movingai && [[ -d "$SHARED/movingai" ]]; then
  mai=()
  for m in arena Berlin_0_256 maze512-32-9; do
    scen="$SHARED/movingai/scen/$m.map.scen"
    [[ -f "$scen" ]] || scen="$scen"200
    [[ -f "$SHARED/movingai/maps/$m.map" && -f "$scen" ]] && mai+=(--movingai "$SHARED/movingai/maps/$m.map" "$scen")
  done
  if ((${#mai[@]})); then
    section movingai "MovingAI" "$IBRRT" bench "${mai[@]}" --queries 10 --iterations 20000 \
      --seeds "$MOVINGAI_SEEDS" --nodes 100000 --jobs "$JOBS" --csv "$RAW/movingai.csv" \
      --json "$RAW/movingai.json"
  fi
fi

# Snapshots like Figures 2-8: IB-RRT* and RRT*, seed 1, on every Table 1 scene.
if want snapshots; then
  snap_list=()
  IFS=, read -r -a snap_list <<<"$TABLE1"
  if [[ "${snap_list[0]}" == @* ]]; then
    mapfile -t snap_list < <(grep -v '^[[:space:]]*#' "${snap_list[0]#@}" | sed 's/[[:space:]]*#.*//' | grep -v '^[[:space:]]*$' |
      while read -r s; do [[ "$s" == builtin:* || "$s" == /* ]] && echo "$s" || echo "$SCENES_DIR/$s"; done)
  fi
  # Two snapshots per run keep docs/results/ small (an SVG holds every edge: ~30 B per node and
  # view, so 100,000 nodes of a 3D scene make 5.6 MB); SNAP_AT=1000,10000,100000 for more.
  at=${SNAP_AT:-1000,10000}
  IFS=, read -r -a at_list <<<"$at"
  rm -f "$RESULTS"/snap-*.svg
  {
    echo "_${label}: \`ibrrt snapshot SCENE --planner P --seed 1 --at $at --out docs/results/snap-SCENE-P\`_"
    echo
    for s in "${snap_list[@]}"; do
      slug=$(basename "${s#builtin:}" .scene)
      for p in ib-rrt-star rrt-star; do
        "$IBRRT" snapshot "$s" --planner "$p" --seed 1 --at "$at" --out "$RESULTS/snap-$slug-$p" >/dev/null
      done
      row="| $slug |"
      sep="|---|"
      for i in "${at_list[@]}"; do
        row+=" i = $i |"
        sep+="---|"
      done
      echo "$row"
      echo "$sep"
      for p in ib-rrt-star rrt-star; do
        row="| $p |"
        for i in "${at_list[@]}"; do row+=" ![](results/snap-$slug-$p-$i.svg) |"; done
        echo "$row"
      done
      echo
    done
  } >"$RESULTS/snapshots.md"
fi

splice
echo "campaign: $label, $(($(date +%s) - t_start)) s in all; docs/results.md updated" >&2
