#!/usr/bin/env bash
# Builds libccd from Debian's source package (apt-get source libccd), static, into OUT/install.
# One script for every build that needs its own libccd: ports/cortex-m/libccd.sh (the firmware's
# single-precision library, for the target and for the host twin) and scripts/fuzz-deps.sh (the
# fuzz build's instrumented one) call it with their compiler, flags and precision.
#
#   scripts/libccd.sh --out OUT --precision single|double [--build-type TYPE] [--flags FLAGS]
#                     [--cc CC] [--toolchain FILE] [--pic] [--label NAME] [-- CMAKE_ARGS...]
#
#   --out OUT          result: OUT/install/{include/ccd,lib/libccd.a,lib/ccd/ccd-config.cmake}
#   --precision P      single (CCD_SINGLE) or double (CCD_DOUBLE, as Debian builds it)
#   --build-type TYPE  CMAKE_BUILD_TYPE (default Release); --flags FLAGS become its
#                      CMAKE_C_FLAGS_<TYPE> (so a toolchain file's CPU flags stay as they are)
#   --cc CC            the C compiler (default: CMake's choice, or the toolchain file's)
#   --toolchain FILE   a CMake toolchain file (cross builds)
#   --pic              position-independent code (for linking into shared objects and PIEs)
#   --label NAME       the name in the messages (default libccd)
#   CMAKE_ARGS         more arguments for libccd's configure step
#
# Nothing is installed on the system and nothing is committed (OUT is under build/, git-ignored).
# The source is fetched into OUT/src with a private apt state (OUT/apt) whose deb-src entries are
# derived from the machine's own deb entries, so no archive address is written anywhere; it needs
# dpkg-source (dpkg-dev). IBRRT_CCD_SOURCE=DIR uses an unpacked libccd tree instead. A build whose
# arguments and compiler are those of the previous one in OUT is not repeated (OUT/stamp).
set -euo pipefail

out=""
precision=""
build_type=Release
flags=""
cc=""
toolchain=""
pic=0
label=libccd
extra=()
while (($#)); do
  case $1 in
    --out) out=${2:?--out needs a directory}; shift 2 ;;
    --precision) precision=${2:?--precision needs single or double}; shift 2 ;;
    --build-type) build_type=${2:?--build-type needs a type}; shift 2 ;;
    --flags) flags=${2?--flags needs flags}; shift 2 ;;
    --cc) cc=${2:?--cc needs a compiler}; shift 2 ;;
    --toolchain) toolchain=${2:?--toolchain needs a file}; shift 2 ;;
    --pic) pic=1; shift ;;
    --label) label=${2:?--label needs a name}; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    -h|--help) sed -n '2,25p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "libccd.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ -n $out ]] || { echo "libccd.sh: --out is required" >&2; exit 2; }
case $precision in
  single) define=CCD_SINGLE ;;
  double) define=CCD_DOUBLE ;;
  *) echo "libccd.sh: --precision must be single or double" >&2; exit 2 ;;
esac
mkdir -p "$out"
out=$(cd "$out" && pwd)

upper=$(tr '[:lower:]' '[:upper:]' <<<"$build_type")
args=(-DBUILD_SHARED_LIBS=OFF "-D$define=ON" -DBUILD_TESTING=OFF -DBUILD_DOCUMENTATION=OFF
      "-DCMAKE_BUILD_TYPE=$build_type" "-DCMAKE_C_FLAGS_$upper=$flags"
      "-DCMAKE_INSTALL_PREFIX=$out/install" -DCMAKE_INSTALL_LIBDIR=lib -Wno-dev)
[[ -n $toolchain ]] && args+=("-DCMAKE_TOOLCHAIN_FILE=$toolchain")
[[ -n $cc ]] && args+=("-DCMAKE_C_COMPILER=$cc")
((pic)) && args+=(-DCMAKE_POSITION_INDEPENDENT_CODE=ON)
args+=("${extra[@]}")

# What the previous build was made with: its arguments, the compiler's version, the toolchain
# file's contents.
compiler_version=""
if [[ -n $cc ]]; then
  compiler_version=$("$cc" --version 2>/dev/null | head -n1 || true)
fi
toolchain_sum=""
[[ -n $toolchain && -f $toolchain ]] && toolchain_sum=$(cksum <"$toolchain")
stamp="${args[*]} | $compiler_version | $toolchain_sum"
if [[ -f $out/install/lib/libccd.a && -f $out/install/lib/ccd/ccd-config.cmake &&
      $(cat "$out/stamp" 2>/dev/null) == "$stamp" ]]; then
  echo "$label: $out/install/lib/libccd.a (up to date)"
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
    echo "libccd.sh: no apt sources under /etc/apt to derive a deb-src entry from" >&2
    exit 1
  fi
  # apt-get source unpacks with dpkg-source; without it, it would only download.
  command -v dpkg-source >/dev/null ||
    { echo "libccd.sh: dpkg-source is missing (apt-get install dpkg-dev)" >&2; exit 1; }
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
    echo "$label: fetching Debian's source package (apt-get source libccd)"
    fetch_source
    src=$(ls -d "$out"/src/libccd-*/ | head -n1)
  fi
fi
src=${src%/}
[[ -f $src/src/ccd.c ]] || { echo "libccd.sh: $src is not a libccd source tree" >&2; exit 1; }

rm -rf "$out/build" "$out/install" "$out/stamp"
gen=()
command -v ninja >/dev/null && gen=(-G Ninja)
cmake -S "$src" -B "$out/build" "${gen[@]}" "${args[@]}" >"$out/configure.log" 2>&1 ||
  { cat "$out/configure.log" >&2; exit 1; }
cmake --build "$out/build" --target install >"$out/build.log" 2>&1 ||
  { cat "$out/build.log" >&2; exit 1; }
grep -q "#define $define" "$out/install/include/ccd/config.h" ||
  { echo "libccd.sh: the build is not $precision precision ($define)" >&2; exit 1; }
echo "$stamp" > "$out/stamp"
echo "$label: $out/install/lib/libccd.a (from $(basename "$src"), $define, static)"
