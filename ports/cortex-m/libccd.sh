#!/usr/bin/env bash
# libccd for the firmware: Debian's source package, static, single precision (CCD_SINGLE), built
# by scripts/libccd.sh (which fetches the source with a private apt state; see there).
#
#   ports/cortex-m/libccd.sh target OUT [BOARD]   # for a board's core (cmake/arm-none-eabi.cmake;
#                                                 # BOARD: mps2-an386, the default, or mps2-an500)
#   ports/cortex-m/libccd.sh host OUT             # the same sources and precision for the host twin
#
# Result: OUT/install/{include,lib/libccd.a,lib/ccd/ccd-config.cmake}. Set IBRRT_CCD_SOURCE=DIR
# to use an unpacked libccd tree instead of fetching one.
set -euo pipefail

kind=${1:?usage: libccd.sh target|host OUT [BOARD]}
out=${2:?usage: libccd.sh target|host OUT [BOARD]}
board=${3:-mps2-an386}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

# -ffp-contract=off on both sides: the host twin and the firmware round every operation alike.
flags="${IBRRT_CM_OPT:--O2} -DNDEBUG -ffunction-sections -fdata-sections -ffp-contract=off"
case $kind in
  target)
    # libm is part of picolibc and comes with the specs; find_library cannot see it. (Typed
    # STRING, or CMake makes it a path relative to the working directory.)
    exec "$here/../../scripts/libccd.sh" --out "$out" --precision single --flags "$flags" \
      --toolchain "$here/cmake/arm-none-eabi.cmake" --label "libccd (target, $board)" \
      -- -DLIBM_LIBRARY:STRING=m "-DIBRRT_CM_BOARD=$board" ;;
  host)
    exec "$here/../../scripts/libccd.sh" --out "$out" --precision single --flags "$flags" --pic \
      --label "libccd (host)" ;;
  *) echo "libccd.sh: kind must be target or host" >&2; exit 2 ;;
esac
