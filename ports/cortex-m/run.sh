#!/usr/bin/env bash
# Builds the firmware for a board (and libccd for its core, if needed) and runs it under QEMU
# with semihosting and -icount shift=0; exits with the firmware's status.
#
#   ports/cortex-m/run.sh [--board B] [--build DIR] [--image NAME] [--build-only] [-- ARGS...]
#
#   --board B      mps2-an386 (Cortex-M4F, the default) or mps2-an500 (Cortex-M7): the QEMU
#                  machine and the toolchain file's IBRRT_CM_BOARD
#   --build DIR    build tree (default: build/cortex-m at the repository root); the images go to
#                  DIR/fw (mps2-an386) or DIR/fw-BOARD, libccd to DIR/libccd-target[-BOARD]
#   --image NAME   ibrrt_cm (2D and 3D, the default), ibrrt_cm_2d (the 64 KiB / 160 KiB image),
#                  ibrrt_cm_2d_16k (16,384 nodes)
#   --build-only   build everything, run nothing
#   FIRMWARE_ARGS  passed to the firmware: --seed N, --iterations N, --job 2d|3d (src/firmware.cpp)
#
# Needs: gcc-arm-none-eabi binutils-arm-none-eabi picolibc-arm-none-eabi
#        libstdc++-arm-none-eabi-picolibc qemu-system-arm, and dpkg-dev for `apt-get source`.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$root/build/cortex-m
image=ibrrt_cm
build_only=0
board=mps2-an386
fw_args=()
while (($#)); do
  case $1 in
    --board) board=${2:?--board needs a name}; shift 2 ;;
    --build) build=${2:?--build needs a directory}; shift 2 ;;
    --image) image=${2:?--image needs a name}; shift 2 ;;
    --build-only) build_only=1; shift ;;
    --) shift; fw_args=("$@"); break ;;
    -h|--help) sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "run.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
mkdir -p "$build"
build=$(cd "$build" && pwd)

for tool in arm-none-eabi-g++ arm-none-eabi-size qemu-system-arm cmake; do
  command -v "$tool" >/dev/null || {
    echo "run.sh: $tool is missing: apt-get install gcc-arm-none-eabi binutils-arm-none-eabi" \
         "picolibc-arm-none-eabi libstdc++-arm-none-eabi-picolibc qemu-system-arm dpkg-dev" >&2
    exit 127
  }
done

suffix=""
[[ $board == mps2-an386 ]] || suffix=-$board
fw=$build/fw$suffix
"$here/libccd.sh" target "$build/libccd-target$suffix" "$board" >&2

gen=()
command -v ninja >/dev/null && gen=(-G Ninja)
if [[ ! -f $fw/CMakeCache.txt ]]; then
  cmake -S "$here" -B "$fw" "${gen[@]}" \
    "-DCMAKE_TOOLCHAIN_FILE=$here/cmake/arm-none-eabi.cmake" "-DIBRRT_CM_BOARD=$board" \
    "-DIBRRT_CM_CCD_ROOT=$build/libccd-target$suffix/install" >"$fw-configure.log" 2>&1 ||
    { cat "$fw-configure.log" >&2; exit 1; }
fi
cmake --build "$fw" >"$fw-build.log" 2>&1 || { cat "$fw-build.log" >&2; exit 1; }

elf=$fw/$image.elf
[[ -f $elf ]] || { echo "run.sh: no image $image (see --help)" >&2; exit 2; }
echo "== $image: $(arm-none-eabi-size -B "$elf" | awk 'NR == 2 {
  printf ".text %d B, .data %d B, .bss %d B", $1, $2, $3 }'); RAM in all (stack, data, bss)" \
  "$(( $(arm-none-eabi-nm "$elf" | awk '$3 == "__ram_used" { print "0x" $1 }') )) B" >&2
if ((build_only)); then
  echo "elf: $elf"
  exit 0
fi

# Semihosting's command line: the program's name, then the firmware's arguments.
semi="enable=on,target=native,chardev=semihost,arg=$image"
for a in "${fw_args[@]}"; do semi+=",arg=${a//,/,,}"; done
status=0
timeout 600 qemu-system-arm -M "$board" -display none -monitor none -serial none \
  -chardev stdio,id=semihost,mux=off -semihosting-config "$semi" -icount shift=0 \
  -kernel "$elf" </dev/null || status=$?
echo "elf: $elf"
exit "$status"
