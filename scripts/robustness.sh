#!/usr/bin/env bash
# The robustness campaign: every planner on many generated scenes of every family, with OMPL's
# RRTConnect beside them on the same scenes; writes docs/robustness-bench.md.
#
#   bash scripts/robustness.sh                 # SCENES=20 per family, SEEDS=10 (the page's run)
#   SCENES=5 SEEDS=3 bash scripts/robustness.sh --out /tmp/r.md   # a smaller look
#
# Families (ibrrt generate --help): clutter, pocket, bugtrap, maze, slits, forest in 2D, the same
# but maze in 3D, and 2D clutter without the minimum gap (clutter-gap0-2d), where gaps of any
# width occur. ibrrt's planners run with `ibrrt plan`'s defaults (tuned_params()), 60,000
# iterations at most, each run's cost read at iteration 5,000 (ibrrt robustness --help). OMPL's
# RRTConnect gets 5 s per run to its first solution. JOBS (default 2) ibrrt runs at once.
set -euo pipefail
cd "$(dirname "$0")/.."

out=docs/robustness-bench.md
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    *) echo "usage: bash scripts/robustness.sh [--out FILE]" >&2; exit 2 ;;
  esac
done
SCENES=${SCENES:-20}
SEEDS=${SEEDS:-10}
JOBS=${JOBS:-2}
FAMILIES=${FAMILIES:-clutter-2d,pocket-2d,bugtrap-2d,maze-2d,slits-2d,forest-2d,clutter-gap0-2d,clutter-3d,pocket-3d,bugtrap-3d,slits-3d,forest-3d}

IBRRT_EXTRA_PACKAGES="libompl-dev" bash scripts/setup.sh
B=build/robustness
cmake -S . -B "$B" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" \
  -DIBRRT_BUILD_TESTS=OFF >/dev/null
cmake --build "$B" --target ibrrt_cli ibrrt_vs_ompl >/dev/null
IBRRT=$B/ports/host/ibrrt
TOOL=$B/ports/ompl/ibrrt-vs-ompl
W=out/robustness
rm -rf "$W"
mkdir -p "$W/scenes"
start=$(date +%s)

# The scenes, one folder per family, as `ibrrt robustness` makes them (same seeds 1 .. SCENES).
list=()
IFS=, read -r -a fams <<<"$FAMILIES"
for fam in "${fams[@]}"; do
  dim=${fam: -2:1}
  name=${fam%-*d}
  gap=()
  case "$name" in *-gap0) name=${name%-gap0}; gap=(--min-gap 0) ;; esac
  "$IBRRT" generate "$name" --dim "$dim" "${gap[@]}" --seed 1 --scenes "$SCENES" --out-dir "$W/scenes/$fam"
  for f in "$W/scenes/$fam"/*.scene; do list+=("$f"); done
done

# OMPL's RRTConnect on them, one process (its runs are short: until the first solution).
if [ -x "$TOOL" ]; then
  "$TOOL" --scenes "$(IFS=,; echo "${list[*]}")" --planners RRTConnect --seeds "$SEEDS" \
    --first-time-s 5 --json "$W/ompl.json" --markdown "$W/ompl.md" --img-dir "$W" --quiet >/dev/null
  ompl=(--ompl-json "$W/ompl.json")
else
  echo "robustness: OMPL was not found by CMake: no RRTConnect rows" >&2
  ompl=()
fi

status=0
"$IBRRT" robustness --families "$FAMILIES" --scenes "$SCENES" --seeds "$SEEDS" --jobs "$JOBS" \
  --markdown "$W/report.md" --csv "$W/runs.csv" "${ompl[@]}" --quiet || status=$?
end=$(date +%s)

{
  echo "# Robustness over generated scenes"
  echo
  echo "Every planner on many scenes of each family that \`ibrrt generate\` makes (see"
  echo "[ports/host/README.md](../ports/host/README.md#ibrrt-generate--scene-families-from-a-seed)),"
  echo "with OMPL's RRTConnect beside them on the same scene files through the OMPL port (the same"
  echo "exact collision tests). A fixed benchmark shows what its few scenes show; this page is about"
  echo "the scenes nobody chose. Written by one command:"
  echo
  echo '```sh'
  echo "SCENES=$SCENES SEEDS=$SEEDS JOBS=$JOBS bash scripts/robustness.sh"
  echo '```'
  echo
  echo "Run on $(date -u +%Y-%m-%d), commit $(git rev-parse --short HEAD), $(uname -sr), $(nproc) cores,"
  echo "load average at the end $(cut -d' ' -f1-3 /proc/loadavg); $((end - start)) s of wall-clock time."
  echo "Times are wall-clock on that machine; iterations are the reproducible measure."
  echo
  cat "$W/report.md"
} >"$out"
echo "robustness: wrote $out ($((end - start)) s)" >&2
exit $status
