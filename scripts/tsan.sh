#!/usr/bin/env bash
# ThreadSanitizer on the code that runs in more than one thread: the OMPL port, whose planners
# OMPL's Benchmark polls from a thread of its own while they solve (docs/robustness.md). lib/
# itself is single-threaded. Not part of scripts/test.sh: it needs OMPL and adds a third build.
#
#   bash scripts/tsan.sh        # builds build/tsan and runs test_ompl_port under TSan (~2 min)
#
# Exit status: 0 when every test passes and TSan reports nothing, 1 otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."

IBRRT_EXTRA_PACKAGES="libompl-dev" bash scripts/setup.sh >/dev/null
B=build/tsan
cmake -S . -B "$B" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="-fsanitize=thread -O1 -g" -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread >/dev/null
cmake --build "$B" --target test_ompl_port >/dev/null
[ -x "$B/tests/test_ompl_port" ] || { echo "tsan: OMPL was not found by CMake" >&2; exit 1; }
log=$B/test_ompl_port.tsan.log
# halt_on_error: the first race fails the run; exitcode 66 is TSan's own.
if TSAN_OPTIONS="halt_on_error=1" "$B/tests/test_ompl_port" >"$log" 2>&1; then
  echo "tsan: test_ompl_port passed with no ThreadSanitizer report ($log)" >&2
else
  grep -m1 -A20 "WARNING: ThreadSanitizer" "$log" >&2 || tail -20 "$log" >&2
  echo "tsan: test_ompl_port failed under ThreadSanitizer; see $log" >&2
  exit 1
fi
