#!/usr/bin/env bash
# The main job: plan a path on the built-in 2D-Cluttered (A) scene with IB-RRT*, print the
# result and write an SVG of the scene, both trees and the path (default out/cluttered-a.svg).
# Extra arguments go to `ibrrt plan` (e.g. --planner rrt-star --seed 7 --iterations 200000).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release --target ibrrt_cli >/dev/null
mkdir -p out
exec ./build/release/ports/host/ibrrt plan builtin:cluttered-a --iterations 200000 --svg out/cluttered-a.svg "$@"
