#!/usr/bin/env bash
# The main job: plan a path on the built-in 2D-Cluttered (A) scene with IB-RRT*, print the
# result and write an SVG of the scene, both trees and the path (default out/cluttered-a.svg).
# Extra arguments go to `ibrrt plan` (e.g. --planner rrt-star --seed 7 --iterations 200000).
#
# It installs only what the library and the CLI need (scripts/setup.sh build). A build tree
# not configured yet is configured without the tests (IBRRT_BUILD_TESTS=OFF), so doctest is not
# needed; ports/ompl skips itself where OMPL is missing. The CLI is the release preset's: the
# same compiler and flags. scripts/test.sh turns the tests on in the same tree; an existing
# build/release keeps its options.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh build
light=()
[[ -f build/release/CMakeCache.txt ]] || light=(-DIBRRT_BUILD_TESTS=OFF)
cmake --preset release "${light[@]}" >/dev/null
cmake --build --preset release --target ibrrt_cli >/dev/null
mkdir -p out
exec ./build/release/ports/host/ibrrt plan builtin:cluttered-a --iterations 200000 --svg out/cluttered-a.svg "$@"
