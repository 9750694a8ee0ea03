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
# installed on the system and nothing is committed (build/ is git-ignored). The source comes from
# a private apt state (OUT/apt) whose deb-src entries are derived from the machine's own deb
# entries (the approach of ports/cortex-m/libccd.sh), so no archive address is written anywhere.
# IBRRT_CCD_SOURCE=DIR uses an unpacked libccd tree instead of fetching one.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${1:-$root/build/fuzz-deps}
mkdir -p "$out"
out=$(cd "$out" && pwd)

# Same instrumentation as the fuzz preset's CMAKE_C_FLAGS (CMakePresets.json, "fuzz").
flags="-O1 -g -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
stamp="clang $(clang --version | head -n1) | $flags"
if [[ -f $out/install/lib/libccd.a && -f $out/install/lib/ccd/ccd-config.cmake &&
      $(cat "$out/stamp" 2>/dev/null) == "$stamp" ]]; then
  echo "fuzz-deps: $out/install/lib/libccd.a (up to date)"
  exit 0
fi

fetch_source() {
  local apt=$out/apt f found=0
  rm -rf "$apt"
  mkdir -p "$apt/sources.list.d" "$apt/lists/partial" "$apt/cache/archives/partial"
  : > "$apt/sources.list"
  # deb822 stanzas: the same stanza with Types: deb-src. One-line entries: deb -> deb-src.
  for f in /etc/apt/sources.list.d/*.sources; do
    [[ -f $f ]] || continue
    sed -E 's/^Types:.*/Types: deb-src/' "$f" > "$apt/sources.list.d/$(basename "$f")"
    found=1
  done
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [[ -f $f ]] || continue
    sed -nE 's/^[[:space:]]*deb([[:space:]])/deb-src\1/p' "$f" >> "$apt/sources.list"
    [[ -s $apt/sources.list ]] && found=1
  done
  if [[ $found == 0 ]]; then
    echo "fuzz-deps: no apt sources under /etc/apt to derive a deb-src entry from" >&2
    exit 1
  fi
  local opts=(-o "Dir::Etc::SourceList=$apt/sources.list"
              -o "Dir::Etc::SourceParts=$apt/sources.list.d"
              -o "Dir::State::Lists=$apt/lists"
              -o "Dir::Cache=$apt/cache"
              -o "Debug::NoLocking=1")
  # apt downloads as _apt unless told otherwise; that user cannot write into a work tree.
  [[ $(id -u) == 0 ]] && opts+=(-o "APT::Sandbox::User=root")
  apt-get "${opts[@]}" -qq update
  rm -rf "$out/src"
  mkdir -p "$out/src"
  # --download-only would skip unpacking; dpkg-source (dpkg-dev) unpacks, so it must be there.
  command -v dpkg-source >/dev/null ||
    { apt-get -qq update && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq dpkg-dev; }
  (cd "$out/src" && apt-get "${opts[@]}" -qq source libccd)
}

src=${IBRRT_CCD_SOURCE:-}
if [[ -z $src ]]; then
  src=$(ls -d "$out"/src/libccd-*/ 2>/dev/null | head -n1 || true)
  if [[ -z $src ]]; then
    echo "fuzz-deps: fetching Debian's source package (apt-get source libccd)"
    fetch_source
    src=$(ls -d "$out"/src/libccd-*/ | head -n1)
  fi
fi
src=${src%/}
[[ -f $src/src/ccd.c ]] || { echo "fuzz-deps: $src is not a libccd source tree" >&2; exit 1; }

rm -rf "$out/build" "$out/install"
gen=()
command -v ninja >/dev/null && gen=(-G Ninja)
CC=clang cmake -S "$src" -B "$out/build" "${gen[@]}" \
  -DBUILD_SHARED_LIBS=OFF -DCCD_DOUBLE=ON -DBUILD_TESTING=OFF -DBUILD_DOCUMENTATION=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_C_FLAGS_RELWITHDEBINFO=$flags" \
  -DCMAKE_POSITION_INDEPENDENT_CODE=ON "-DCMAKE_INSTALL_PREFIX=$out/install" \
  -DCMAKE_INSTALL_LIBDIR=lib -Wno-dev >"$out/configure.log" 2>&1 ||
  { cat "$out/configure.log" >&2; exit 1; }
cmake --build "$out/build" --target install >"$out/build.log" 2>&1 ||
  { cat "$out/build.log" >&2; exit 1; }
grep -q '#define CCD_DOUBLE' "$out/install/include/ccd/config.h" ||
  { echo "fuzz-deps: the build is not double precision (Debian's libccd is)" >&2; exit 1; }
echo "$stamp" > "$out/stamp"
echo "fuzz-deps: $out/install/lib/libccd.a (from $(basename "$src"), CCD_DOUBLE, static, instrumented)"
