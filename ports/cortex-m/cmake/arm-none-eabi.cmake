# Toolchain: Debian's gcc-arm-none-eabi with picolibc (picolibc-arm-none-eabi and
# libstdc++-arm-none-eabi-picolibc), for one of the port's boards (IBRRT_CM_BOARD):
#
#   mps2-an386  Cortex-M4F, FPv4-SP-D16 (single-precision FPU)   the default
#   mps2-an500  Cortex-M7,  FPv5-D16 (single and double precision)
#
#   cmake -S ports/cortex-m -B build/cortex-m/fw [-DIBRRT_CM_BOARD=mps2-an500] \
#         -DCMAKE_TOOLCHAIN_FILE=$PWD/ports/cortex-m/cmake/arm-none-eabi.cmake   (an absolute path)
#
# The same file serves the top-level project (`cmake -S . -DCMAKE_TOOLCHAIN_FILE=...`), a
# firmware project that uses the port, and libccd's build (ports/cortex-m/libccd.sh). The CPU
# flags live here so that everything built with it shares one ABI: the hard-float calling
# convention and the board's FPU.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(IBRRT_CM_BOARD mps2-an386 CACHE STRING "The board (QEMU machine): mps2-an386 or mps2-an500")
set_property(CACHE IBRRT_CM_BOARD PROPERTY STRINGS mps2-an386 mps2-an500)
# Tells the top-level CMakeLists.txt and ports/cortex-m that this is the port's toolchain.
set(IBRRT_CM_TOOLCHAIN ${CMAKE_CURRENT_LIST_FILE})
# try_compile projects read this file again; they need the board to pick the same flags.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES IBRRT_CM_BOARD)

if(IBRRT_CM_BOARD STREQUAL "mps2-an386")
  set(IBRRT_CM_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
elseif(IBRRT_CM_BOARD STREQUAL "mps2-an500")
  set(IBRRT_CM_CPU_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
else()
  message(FATAL_ERROR "IBRRT_CM_BOARD='${IBRRT_CM_BOARD}': the port knows mps2-an386 and mps2-an500")
endif()

set(IBRRT_CM_PREFIX arm-none-eabi- CACHE STRING "Prefix of the cross tools")
find_program(CMAKE_C_COMPILER ${IBRRT_CM_PREFIX}gcc REQUIRED)
find_program(CMAKE_CXX_COMPILER ${IBRRT_CM_PREFIX}g++ REQUIRED)
find_program(CMAKE_ASM_COMPILER ${IBRRT_CM_PREFIX}gcc REQUIRED)
find_program(CMAKE_AR ${IBRRT_CM_PREFIX}ar REQUIRED)
find_program(CMAKE_RANLIB ${IBRRT_CM_PREFIX}ranlib REQUIRED)
find_program(CMAKE_OBJCOPY ${IBRRT_CM_PREFIX}objcopy REQUIRED)
find_program(CMAKE_SIZE ${IBRRT_CM_PREFIX}size REQUIRED)
find_program(CMAKE_NM ${IBRRT_CM_PREFIX}nm REQUIRED)

# Compiler checks link a test program; a bare-metal one needs a linker script and startup that do
# not exist yet, so check with a static library instead.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# picolibc's specs put its headers and libraries on the paths; `picolibcpp.specs` adds libstdc++.
# -ffp-contract=off: the FPU has VFMA, and a contracted a*b+c rounds once where the host rounds
# twice; without it the firmware's tree would drift from the host's for the same seed.
set(CMAKE_C_FLAGS_INIT "${IBRRT_CM_CPU_FLAGS} --specs=picolibc.specs -ffp-contract=off")
set(CMAKE_CXX_FLAGS_INIT "${IBRRT_CM_CPU_FLAGS} --specs=picolibcpp.specs -ffp-contract=off")
set(CMAKE_ASM_FLAGS_INIT "${IBRRT_CM_CPU_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "--oslib=semihost --crt0=semihost")

# Never pick up host libraries or headers.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
