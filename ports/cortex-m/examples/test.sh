#!/usr/bin/env bash
# The test of the port as a package (ctest: cortex_m_example, from ports/cortex-m/tests.cmake).
#
#   ports/cortex-m/examples/test.sh [--build DIR] [--board B]
#
# Builds the example firmware project examples/plan-2d both documented ways and runs it under
# QEMU (-M B, -icount shift=0), failing on the first check that does not hold:
#   1. from the source tree: plan-2d's CMakeLists.txt does add_subdirectory(ports/cortex-m);
#   2. from an installed package: the top-level CMakeLists.txt configured with the port's
#      toolchain file (lib/ with the port's flags: no -fPIC, IBRRT_CM_OPT, sections,
#      IBRRT_VALIDATE), built, installed into a prefix, and plan-2d configured with
#      find_package(ibrrt_cortex_m) against it;
#   and each image exits 0, prints the statuses main.cpp expects, a solved plan and a checked
#   path; the two images have the same section sizes and print the same lines.
# Exit 77 (ctest: skipped) only when the cross tools or QEMU are not installed.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
port=$(cd "$here/.." && pwd)
root=$(cd "$port/../.." && pwd)
build=$root/build/cortex-m
board=mps2-an386
while (($#)); do
  case $1 in
    --build) build=$2; shift 2 ;;
    --board) board=$2; shift 2 ;;
    *) echo "examples/test.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
for tool in arm-none-eabi-g++ arm-none-eabi-size qemu-system-arm; do
  command -v "$tool" >/dev/null ||
    { echo "SKIPPED: $tool is missing (see ports/cortex-m/README.md, set-up)"; exit 77; }
done

fail() { echo "FAIL: $*"; exit 1; }
pass() { echo "ok: $*"; }

suffix=""
[[ $board == mps2-an386 ]] || suffix=-$board
mkdir -p "$build"
build=$(cd "$build" && pwd)
out=$build/example$suffix
rm -rf "$out"
mkdir -p "$out"
toolchain=$port/cmake/arm-none-eabi.cmake
ccd=$build/libccd-target$suffix
"$port/libccd.sh" target "$ccd" "$board" >"$out/libccd.log" 2>&1 ||
  { cat "$out/libccd.log"; fail "libccd for $board did not build"; }
gen=()
command -v ninja >/dev/null && gen=(-G Ninja)

step() {  # step NAME COMMAND...: run, log to $out/NAME.log, fail with the log
  local name=$1; shift
  "$@" >"$out/$name.log" 2>&1 || { tail -n 40 "$out/$name.log"; fail "$name"; }
}
run() {  # run ELF: its output in ELF.out, its status echoed
  local status=0
  timeout 120 qemu-system-arm -M "$board" -display none -monitor none -serial none \
    -chardev stdio,id=semihost,mux=off -semihosting-config enable=on,target=native,chardev=semihost \
    -icount shift=0 -kernel "$1" </dev/null >"$1.out" 2>"$1.err" || status=$?
  echo "$status"
}
check_output() {  # check_output FILE: what main.cpp prints on success
  local f=$1 line
  for line in "plan-2d on $board " "world finalize: ok" "init, goal in the pillar: invalid_goal" \
              "init: ok" "best_path: ok" "path checked: "; do
    grep -q "^$line" "$f" || { cat "$f"; fail "$(basename "$f"): no line '$line'"; }
  done
  grep -qE '^solve [0-9]+ iterations: solved, [0-9]+ nodes, [0-9]+ instructions' "$f" ||
    { cat "$f"; fail "$(basename "$f"): not solved"; }
  local count points
  count=$(awk '$1 == "cost" { print $3; exit }' "$f")
  points=$(grep -c '^point ' "$f")
  [[ -n $count && $count == "$points" && $count -ge 2 ]] ||
    fail "$(basename "$f"): $points point lines for a path of '$count' points"
}

# --- 1. add_subdirectory(ports/cortex-m) -------------------------------------------------------
step configure-subdir cmake -S "$here/plan-2d" -B "$out/subdir" "${gen[@]}" \
  "-DCMAKE_TOOLCHAIN_FILE=$toolchain" "-DIBRRT_CM_BOARD=$board" "-DIBRRT_CM_CCD_ROOT=$ccd/install"
step build-subdir cmake --build "$out/subdir"
elf1=$out/subdir/plan_2d.elf
s=$(run "$elf1")
[[ $s == 0 ]] || { cat "$elf1.out" "$elf1.err"; fail "plan_2d (add_subdirectory) exited $s"; }
check_output "$elf1.out"
pass "plan-2d through add_subdirectory(ports/cortex-m): $(arm-none-eabi-size -B "$elf1" |
  awk 'NR == 2 { print "text " $1 ", data " $2 ", bss " $3 " B" }'), solved, path checked"

# --- 2. the top-level project with the toolchain file, installed; find_package -------------------
# Installed with DESTDIR under $out: the package must be relocatable, and nothing can land
# outside the build tree.
prefix=$out/stage/opt/ibrrt
step configure-top cmake -S "$root" -B "$out/top" "${gen[@]}" "-DCMAKE_TOOLCHAIN_FILE=$toolchain" \
  "-DIBRRT_CM_BOARD=$board" "-DIBRRT_CM_CCD_ROOT=$ccd/install" -DIBRRT_CM_IMAGES=OFF \
  -DCMAKE_INSTALL_PREFIX=/opt/ibrrt
# lib/'s compilation: the port's flags, not the host defaults.
cmd=$(grep -o '"command": "[^"]*lib/src/world.cpp[^"]*"' "$out/top/compile_commands.json" | head -n1)
[[ -n $cmd ]] || fail "the top-level build does not compile lib/src/world.cpp"
for want in -mfloat-abi=hard -O2 -ffunction-sections -fdata-sections -DIBRRT_VALIDATE \
            -DEIGEN_DONT_VECTORIZE; do
  [[ " $cmd " == *" $want "* ]] || { echo "$cmd"; fail "lib/ is compiled without $want"; }
done
[[ " $cmd " != *" -fPIC "* ]] || { echo "$cmd"; fail "lib/ is compiled with -fPIC"; }
pass "the top-level build with the toolchain file compiles lib/ with the port's flags, no -fPIC"
step build-top cmake --build "$out/top"
step install-top env "DESTDIR=$out/stage" cmake --install "$out/top"
for f in lib/cmake/ibrrt_cortex_m/ibrrt_cortex_mConfig.cmake lib/cmake/ibrrt_cortex_m/mps2.ld \
         include/ibrrt/cortex-m/board.hpp lib/libibrrt.a; do
  [[ -f $prefix/$f ]] || fail "the install has no $f"
done
step configure-package cmake -S "$here/plan-2d" -B "$out/package" "${gen[@]}" \
  "-DCMAKE_TOOLCHAIN_FILE=$toolchain" "-DIBRRT_CM_BOARD=$board" -DPLAN_2D_USE_PACKAGE=ON \
  "-DCMAKE_PREFIX_PATH=$prefix;$ccd/install"
# The package, not the source tree: no object of the port or of lib/ is compiled again.
step build-package cmake --build "$out/package"
if grep -qE 'board\.cpp|world\.cpp' "$out/build-package.log"; then
  fail "plan-2d through find_package compiled the port's or lib's sources"
fi
elf2=$out/package/plan_2d.elf
s=$(run "$elf2")
[[ $s == 0 ]] || { cat "$elf2.out" "$elf2.err"; fail "plan_2d (find_package) exited $s"; }
check_output "$elf2.out"
loaded() {  # the sections of the image proper (not debug information, which names paths)
  arm-none-eabi-size -A "$1" | awk 'NR > 2 && $1 ~ /^\./ && $1 !~ /^\.(debug|comment|ARM\.attributes)/ {
    print $1, $2 }'
}
[[ $(loaded "$elf1") == "$(loaded "$elf2")" ]] ||
  { arm-none-eabi-size -A "$elf1" "$elf2"; fail "the two plan-2d images differ in size"; }
diff "$elf1.out" "$elf2.out" >"$out/diff" || { cat "$out/diff"; fail "the two images print differently"; }
pass "plan-2d through find_package(ibrrt_cortex_m) from the installed top-level build: the same sections and output"
echo "cortex-m example ($board): all checks passed"
