#!/usr/bin/env bash
# The whole test suite: installs what is missing (scripts/setup.sh build test), builds the
# release preset and the asan-ubsan preset (AddressSanitizer + UBSan, no recovery, asserts on;
# warnings are errors) and runs every test in both. Exits non-zero if anything fails. Other
# presets: IBRRT_PRESETS="dev" bash scripts/test.sh (debug, -O0), or any list of presets.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh build test
for preset in ${IBRRT_PRESETS:-release asan-ubsan}; do
  echo "== preset $preset" >&2
  # ON explicitly: scripts/demo.sh may have configured this tree without the tests.
  cmake --preset "$preset" -DIBRRT_BUILD_TESTS=ON >/dev/null
  cmake --build --preset "$preset"
  ctest --preset "$preset"
done
