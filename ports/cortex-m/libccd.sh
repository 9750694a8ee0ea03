#!/usr/bin/env bash
# Builds libccd from Debian's source package as a static, single-precision (CCD_SINGLE) library.
#
#   ports/cortex-m/libccd.sh target OUT   # for the Cortex-M4F (cmake/arm-none-eabi.cmake)
#   ports/cortex-m/libccd.sh host OUT     # the same sources and precision for the host twin
#
# Result: OUT/install/{include,lib/libccd.a}. Nothing is installed on the system and nothing is
# committed: the source is fetched with apt-get source into OUT/src, using a private apt state
# (OUT/apt) whose deb-src entries are derived from the machine's own deb entries, so no archive
# address is written here. Set IBRRT_CCD_SOURCE=DIR to use an unpacked libccd tree instead.
set -euo pipefail

kind=${1:?usage: libccd.sh target|host OUT}
out=${2:?usage: libccd.sh target|host OUT}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
mkdir -p "$out"
out=$(cd "$out" && pwd)

if [[ -f $out/install/lib/libccd.a && -f $out/install/include/ccd/ccd.h ]]; then
  echo "libccd ($kind): $out/install/lib/libccd.a (already built)"
  exit 0
fi

fetch_source() {
  local apt=$out/apt
  rm -rf "$apt"
  mkdir -p "$apt/sources.list.d" "$apt/lists/partial" "$apt/cache/archives/partial"
  : > "$apt/sources.list"
  # deb822 stanzas: the same stanza with Types: deb-src. One-line entries: deb -> deb-src.
  local f found=0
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
    echo "libccd.sh: no apt sources under /etc/apt to derive a deb-src entry from" >&2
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
  (cd "$out/src" && apt-get "${opts[@]}" -qq source libccd)
}

src=${IBRRT_CCD_SOURCE:-}
if [[ -z $src ]]; then
  src=$(ls -d "$out"/src/libccd-*/ 2>/dev/null | head -n1 || true)
  if [[ -z $src ]]; then
    echo "libccd ($kind): fetching Debian's source package (apt-get source libccd)"
    fetch_source
    src=$(ls -d "$out"/src/libccd-*/ | head -n1)
  fi
fi
src=${src%/}
[[ -f $src/src/ccd.c ]] || { echo "libccd.sh: $src is not a libccd source tree" >&2; exit 1; }

# -ffp-contract=off on both sides: the host twin and the firmware round every operation alike.
# (Release flags, so the toolchain's CPU flags in CMAKE_C_FLAGS stay as they are.)
flags="${IBRRT_CM_OPT:--O2} -DNDEBUG -ffunction-sections -fdata-sections -ffp-contract=off"
args=(-DBUILD_SHARED_LIBS=OFF -DCCD_SINGLE=ON -DBUILD_TESTING=OFF -DBUILD_DOCUMENTATION=OFF
      -DCMAKE_BUILD_TYPE=Release "-DCMAKE_C_FLAGS_RELEASE=$flags" "-DCMAKE_INSTALL_PREFIX=$out/install"
      -DCMAKE_INSTALL_LIBDIR=lib -Wno-dev)
case $kind in
  target)
    # libm is part of picolibc and comes with the specs; find_library cannot see it.
    args+=("-DCMAKE_TOOLCHAIN_FILE=$here/cmake/arm-none-eabi.cmake" -DLIBM_LIBRARY=m) ;;
  host)
    args+=(-DCMAKE_POSITION_INDEPENDENT_CODE=ON) ;;
  *) echo "libccd.sh: kind must be target or host" >&2; exit 2 ;;
esac

rm -rf "$out/build"
gen=()
command -v ninja >/dev/null && gen=(-G Ninja)
cmake -S "$src" -B "$out/build" "${gen[@]}" "${args[@]}" >"$out/configure.log" 2>&1 ||
  { cat "$out/configure.log" >&2; exit 1; }
cmake --build "$out/build" --target install >"$out/build.log" 2>&1 ||
  { cat "$out/build.log" >&2; exit 1; }
grep -q '#define CCD_SINGLE' "$out/install/include/ccd/config.h" ||
  { echo "libccd.sh: the build is not single precision" >&2; exit 1; }
echo "libccd ($kind): $out/install/lib/libccd.a (from $(basename "$src"), CCD_SINGLE, static)"
