#!/usr/bin/env bash
# A fuzzing campaign on one target:
#
#   fuzz/run.sh TARGET SECONDS [LIBFUZZER_ARGS...]   # TARGET: scene planner spatial_hash motion mbm
#
# Needs /usr/bin/time (Debian package "time") for the CPU seconds it reports.
#
# Builds what is missing (scripts/fuzz-deps.sh for the instrumented libccd, then the fuzz preset's
# fuzz_TARGET), then runs libFuzzer for SECONDS (-max_total_time) in fork mode with one worker, so
# a crash is saved and the campaign goes on. The working corpus, the crash inputs and the log are
# kept under build/fuzz-work/TARGET/ (git-ignored); fuzz/corpus/TARGET/ seeds it and is not
# written to. Findings already reported (fuzz/known-findings) are passed in IBRRT_FUZZ_KNOWN so
# the campaign looks for new ones. Prints the executions, the coverage (cov: edges, ft: features)
# and every crash with the check or sanitizer report it stopped on. Exit status 1 if it crashed.
# Nice it when sharing a machine: nice -n 10 fuzz/run.sh planner 1800
set -euo pipefail

target=${1:?usage: fuzz/run.sh TARGET SECONDS [LIBFUZZER_ARGS...]}
seconds=${2:?usage: fuzz/run.sh TARGET SECONDS [LIBFUZZER_ARGS...]}
shift 2
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
case $target in
  scene|planner|spatial_hash|motion|mbm) ;;
  *) echo "fuzz/run.sh: unknown target '$target' (scene planner spatial_hash motion mbm)" >&2; exit 2 ;;
esac

cd "$root"
bash scripts/fuzz-deps.sh >&2
[[ -f build/fuzz/CMakeCache.txt ]] || cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --target "fuzz_$target" >&2

work=$root/build/fuzz-work/$target
mkdir -p "$work/corpus" "$work/crashes"
# The campaign runs a copy: fork mode starts the executable again for every job, and a rebuild
# in the middle of a campaign must not change it.
exe=$work/fuzz_$target
cp "$root/build/fuzz/tests/fuzz_$target" "$exe"
log=$work/log-$(date +%Y%m%d-%H%M%S).txt

if [[ -z ${IBRRT_FUZZ_KNOWN+x} ]]; then
  IBRRT_FUZZ_KNOWN=$(grep -v '^#' fuzz/known-findings 2>/dev/null | grep . | paste -sd, - || true)
fi
export IBRRT_FUZZ_KNOWN

args=(-max_total_time="$seconds" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1
      -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$work/crashes/")
case $target in
  scene) args+=(-max_len=8192 -dict="$root/fuzz/scene.dict") ;;
  mbm) args+=(-max_len=16384 -dict="$root/fuzz/mbm.dict") ;;
  *) args+=(-max_len=1024) ;;
esac

echo "fuzz/run.sh: $target for ${seconds}s; corpus $work/corpus, log $log" >&2
echo "fuzz/run.sh: known findings: ${IBRRT_FUZZ_KNOWN:-none}" >&2
before=$(ls "$work/crashes" | wc -l)
marker=$work/.started
touch "$marker"
start=$(date +%s)
# The fork mode's workers read both corpora and add what they find to the first one.
rm -f "$work/.time"
timer=()
[[ -x /usr/bin/time ]] && timer=(/usr/bin/time -f '%e %U %S' -o "$work/.time")
(cd "$work" && "${timer[@]}" "$exe" "${args[@]}" "$@" "$work/corpus" "$root/fuzz/corpus/$target") >"$log" 2>&1 || true
end=$(date +%s)
# CPU seconds of the fuzzer and its workers (user + system), the measure of a campaign's size.
cpu=$(awk '{ printf "%d", $2 + $3 }' "$work/.time" 2>/dev/null || echo "?")

last=$(grep -E '^#[0-9]+: +cov:' "$log" | tail -n1 || true)
execs=$(sed -nE 's/^#([0-9]+):.*/\1/p' <<<"$last")
cov=$(sed -nE 's/.* cov: ([0-9]+).*/\1/p' <<<"$last")
ft=$(sed -nE 's/.* ft: ([0-9]+).*/\1/p' <<<"$last")
corp=$(ls "$work/corpus" | wc -l)
crashes=$(ls "$work/crashes" | wc -l)
echo "== $target: $((end - start))s wall, ${cpu} CPU-s, executions ${execs:-?}, cov: ${cov:-?} ft: ${ft:-?}," \
     "working corpus $corp inputs, crashes: $((crashes - before)) new, $crashes kept"
status=0
for f in "$work/crashes"/*; do
  [[ -e $f ]] || continue
  [[ $f -nt $marker ]] || continue  # this run's
  status=1
  # Re-run the input alone for its report: the first failed check or sanitizer summary.
  why=$("$exe" "$f" 2>&1 | grep -m1 -E 'FUZZ_CHECK|runtime error|ERROR: AddressSanitizer|assertion failed|SUMMARY' || true)
  echo "   crash $(basename "$f"): ${why:-see $log}"
done
exit $status
