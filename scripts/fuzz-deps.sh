#!/usr/bin/env bash
# Builds the fuzz build's libccd: Debian's libccd source (apt-get source libccd), compiled with
# clang and the fuzz build's instrumentation (-fsanitize=fuzzer-no-link,address,undefined), static,
# double precision as Debian builds it (debian/rules: -DCCD_DOUBLE=True), so the fuzzers see into
# libccd (coverage feedback, ASan and UBSan inside it) and run the same arithmetic as the normal
# build against the system libccd.
#
#   scripts/fuzz-deps.sh [OUT]     # default OUT: build/fuzz-deps
#
# Result: OUT/install/{include/ccd,lib/libccd.a,lib/ccd/ccd-config.cmake}; the "fuzz" preset
# points CMAKE_PREFIX_PATH there, so find_package(ccd) picks it before the system's. Nothing is
# installed on the system and nothing is committed (build/ is git-ignored). The fetching and
# building are scripts/libccd.sh's (shared with ports/cortex-m/libccd.sh); this script gives it
# the fuzz build's compiler, flags and precision. IBRRT_CCD_SOURCE=DIR uses an unpacked libccd
# tree instead of fetching one.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${1:-$root/build/fuzz-deps}
mkdir -p "$out"
out=$(cd "$out" && pwd)

# Same instrumentation as the fuzz preset's CMAKE_C_FLAGS (CMakePresets.json, "fuzz").
flags="-O1 -g -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
# apt-get source unpacks with dpkg-source (dpkg-dev); the fuzz set-up installs it if missing.
if [[ -z ${IBRRT_CCD_SOURCE:-} ]] && ! ls -d "$out"/src/libccd-*/ >/dev/null 2>&1 &&
   ! command -v dpkg-source >/dev/null; then
  apt-get -qq update && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq dpkg-dev
fi
exec "$root/scripts/libccd.sh" --out "$out" --precision double --cc clang \
  --build-type RelWithDebInfo --flags "$flags" --pic --label "fuzz-deps (instrumented)"
