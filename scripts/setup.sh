#!/usr/bin/env bash
# Installs what the build and the tests need, from Debian's packages, where it is missing.
# Sourced or run by scripts/demo.sh and scripts/test.sh; safe to run again.
set -euo pipefail

IBRRT_PACKAGES=(
  cmake ninja-build g++ make pkg-config          # build
  libeigen3-dev libccd-dev doctest-dev           # the three dependencies
  clang llvm libclang-rt-14-dev                  # fuzzers and sanitizers (clang)
  valgrind                                       # memcheck runs
  gcc-arm-none-eabi binutils-arm-none-eabi       # ports/cortex-m: the cross toolchain,
  picolibc-arm-none-eabi libstdc++-arm-none-eabi-picolibc   # its C and C++ libraries,
  qemu-system-arm dpkg-dev                       # the emulated board; apt-get source for libccd
  libompl-dev                                    # ports/ompl: OMPL 1.5 (side-by-side runs)
)

missing=()
for p in "${IBRRT_PACKAGES[@]}" ${IBRRT_EXTRA_PACKAGES:-}; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi
