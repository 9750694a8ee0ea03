#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds the release, debug and
# AddressSanitizer+UBSan presets (warnings are errors) and runs every test in each.
# Exits non-zero if anything fails.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
for preset in release dev asan-ubsan; do
  echo "== preset $preset" >&2
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
  ctest --preset "$preset"
done
