#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds the release and debug presets
# (warnings are errors) and runs every test in both. Exits non-zero if anything fails.
# The sanitizer run is `IBRRT_PRESETS="asan-ubsan" bash scripts/test.sh` (not yet part of the
# default run: it has not been seen to pass end to end; see docs/robustness.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
for preset in ${IBRRT_PRESETS:-release dev}; do
  echo "== preset $preset" >&2
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
  ctest --preset "$preset"
done
