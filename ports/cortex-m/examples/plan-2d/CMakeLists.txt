# plan-2d: a minimal firmware project that uses the ibrrt Cortex-M port (main.cpp). Configure it
# with the port's toolchain file, from ibrrt's source tree (the default) or from an installed
# package (PLAN_2D_USE_PACKAGE):
#
#   cmake -S ports/cortex-m/examples/plan-2d -B build/plan-2d -G Ninja \
#         -DCMAKE_TOOLCHAIN_FILE=$PWD/ports/cortex-m/cmake/arm-none-eabi.cmake \
#         [-DIBRRT_CM_BOARD=mps2-an500]
#   cmake --build build/plan-2d
#   qemu-system-arm -M mps2-an386 -nographic -semihosting-config enable=on,target=native \
#                   -icount shift=0 -kernel build/plan-2d/plan_2d.elf; echo "status $?"
#
# With an installed package (the top-level project configured with the same toolchain file and
# installed into PREFIX; libccd for the target in CCD):
#   cmake -S ports/cortex-m/examples/plan-2d -B build/plan-2d-pkg -G Ninja \
#         -DCMAKE_TOOLCHAIN_FILE=... -DPLAN_2D_USE_PACKAGE=ON "-DCMAKE_PREFIX_PATH=PREFIX;CCD"
cmake_minimum_required(VERSION 3.25)
project(plan_2d LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(PLAN_2D_USE_PACKAGE "Use an installed ibrrt_cortex_m (find_package), not the source tree" OFF)
if(PLAN_2D_USE_PACKAGE)
  find_package(ibrrt_cortex_m REQUIRED)
else()
  set(IBRRT_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../../.. CACHE PATH "ibrrt's source tree")
  add_subdirectory(${IBRRT_SOURCE_DIR}/ports/cortex-m ibrrt-cortex-m)
endif()

add_executable(plan_2d main.cpp)
target_compile_options(plan_2d PRIVATE -Wall -Wextra -Wconversion -Werror)
# Links ibrrt::cortex_m_board (startup, clock, console, assert sink, linker script, flags, lib),
# names the image plan_2d.elf and links it against 64 KiB of flash and 96 KiB of RAM.
ibrrt_cm_firmware(plan_2d FLASH 64K RAM 96K INTEGER_PRINTF)
