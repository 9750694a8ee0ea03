#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds the release preset and the
# asan-ubsan preset (AddressSanitizer + UBSan, no recovery, asserts on; warnings are errors)
# and runs every test in both. Exits non-zero if anything fails. Other presets:
# IBRRT_PRESETS="dev" bash scripts/test.sh (debug, -O0), or any list of presets.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
for preset in ${IBRRT_PRESETS:-release asan-ubsan}; do
  echo "== preset $preset" >&2
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
  ctest --preset "$preset"
done
