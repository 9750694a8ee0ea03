#!/usr/bin/env bash
# Installs Debian packages that are missing, by group; safe to run again.
#   bash scripts/setup.sh build         building lib/ and the ibrrt CLI (scripts/demo.sh)
#   bash scripts/setup.sh build test    + what the test suite adds (scripts/test.sh)
#   bash scripts/setup.sh               every group: + tools that only other scripts use
# IBRRT_EXTRA_PACKAGES="a b" adds packages to any of these.
set -euo pipefail

# The library and the CLI: a C++20 compiler, CMake with Ninja, the two libraries lib/ links
# (Eigen 3, libccd) and the JSON library of the host tools (header-only; never in lib/).
# Nothing else: the demo configures without tests and without OMPL.
IBRRT_BUILD_PACKAGES=(
  cmake ninja-build g++
  libeigen3-dev libccd-dev
  nlohmann-json3-dev
)
# What ctest runs in the release and asan-ubsan presets needs on top of that.
IBRRT_TEST_PACKAGES=(
  doctest-dev make                               # the test framework; make for sub-builds
  gcc-arm-none-eabi binutils-arm-none-eabi       # cortex_m_qemu: the cross toolchain,
  picolibc-arm-none-eabi libstdc++-arm-none-eabi-picolibc   # its C and C++ libraries,
  qemu-system-arm dpkg-dev                       # the emulated board; apt-get source for libccd
  libompl-dev                                    # ports/ompl: OMPL 1.5 (test_ompl_port, test_ompl_tool)
  librsvg2-bin                                   # rsvg-convert: a large-tree SVG rendered to PNG
  pkg-config                                     # packaging_readme_c/_cxx: the README's commands
)
# Used by scripts other than demo.sh and test.sh, never by ctest in those presets.
IBRRT_TOOL_PACKAGES=(
  clang llvm libclang-rt-14-dev                  # fuzz preset, fuzz/run.sh, scripts/fuzz-deps.sh
  valgrind                                       # scripts/valgrind.sh
)

groups=("$@")
((${#groups[@]})) || groups=(build test tools)
wanted=()
for g in "${groups[@]}"; do
  case $g in
    build) wanted+=("${IBRRT_BUILD_PACKAGES[@]}") ;;
    test) wanted+=("${IBRRT_TEST_PACKAGES[@]}") ;;
    tools) wanted+=("${IBRRT_TOOL_PACKAGES[@]}") ;;
    *) echo "setup.sh: unknown group '$g' (build, test, tools)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${wanted[@]}" ${IBRRT_EXTRA_PACKAGES:-}; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi
