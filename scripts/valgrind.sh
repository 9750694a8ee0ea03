#!/usr/bin/env bash
# Valgrind memcheck over a representative part of the suite; exits non-zero on any error.
#
#   scripts/valgrind.sh [BUILD_DIR]     # default build/valgrind (RelWithDebInfo, g++)
#
# Runs, each under memcheck with --error-exitcode (invalid reads and writes, uses of
# uninitialised values, bad frees, definite and indirect leaks all count):
#   - the conformance suite's per-iteration invariant cases for every planner, the infeasible
#     scene, the node budget, and the 3D conformance runs (tests/test_planners.cpp);
#   - the World tests, the libccd bridge included (tests/test_world.cpp, without the timing case);
#   - the spatial hash against its linear scan (tests/test_spatial_hash.cpp);
#   - the fuzz corpora replayed (fuzz/corpus/*: scene parser, planners, spatial hash, motion).
# The library and the system's libccd are as in a normal build (no sanitizer), which is what
# memcheck is for: it sees the uninstrumented code, libccd.so included.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${1:-build/valgrind}
bash scripts/setup.sh

cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DIBRRT_WERROR=ON \
  -DIBRRT_BUILD_OMPL=OFF >/dev/null
targets=(test_planners test_world test_spatial_hash fuzz_replay_scene fuzz_replay_planner
         fuzz_replay_spatial_hash fuzz_replay_motion)
cmake --build "$build" --target "${targets[@]}"

vg=(valgrind --tool=memcheck --error-exitcode=99 --leak-check=full
    --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect
    --track-origins=yes --quiet)
failed=()
run() {
  local name=$1
  shift
  echo "== valgrind: $name" >&2
  local log=$build/valgrind-$name.log
  if "${vg[@]}" --log-file="$log" "$@" >"$build/valgrind-$name.out" 2>&1; then
    echo "   ok: 0 errors ($(tail -n 1 "$build/valgrind-$name.out"))" >&2
  else
    echo "   FAILED (exit $?): $log" >&2
    sed -n 1,60p "$log" >&2
    failed+=("$name")
  fi
}
t=$build/tests
run planners "$t/test_planners" \
  '--test-case=invariants after every iteration*,an infeasible scene*,the node budget*,conformance: * 3D'
run world "$t/test_world" '--test-case-exclude=timing*'
run spatial_hash "$t/test_spatial_hash"
# The replay driver runs each input in a forked child, which memcheck follows (a child's error
# fails the input). Known findings (fuzz/known-findings: logic bugs reported, not memory errors)
# are tolerated here as in a campaign, so that a failure means a memcheck error.
IBRRT_FUZZ_KNOWN=$(grep -v '^#' fuzz/known-findings | grep . | paste -sd, - || true)
export IBRRT_FUZZ_KNOWN
for target in scene planner spatial_hash motion; do
  run "replay_$target" "$t/fuzz_replay_$target" "$root/fuzz/corpus/$target"
done

if ((${#failed[@]})); then
  echo "valgrind: errors in: ${failed[*]}" >&2
  exit 1
fi
echo "valgrind: no memcheck error in any run" >&2
