# ports/cortex-m: the core built for an Arm Cortex-M4F and firmware images that plan on built-in
# scenes from static storage, for QEMU's mps2-an386 board. A standalone cross project: lib/'s
# sources are compiled here with the target's flags, against libccd built for the target.
#
#   ports/cortex-m/libccd.sh target build/cortex-m/libccd-target
#   cmake -S ports/cortex-m -B build/cortex-m/fw -G Ninja \
#         -DCMAKE_TOOLCHAIN_FILE=$PWD/ports/cortex-m/cmake/arm-none-eabi.cmake \
#         -DIBRRT_CM_CCD_ROOT=$PWD/build/cortex-m/libccd-target/install
#   cmake --build build/cortex-m/fw
#
# (ports/cortex-m/run.sh does all of this and runs the result.)
cmake_minimum_required(VERSION 3.25)
project(ibrrt_cortex_m LANGUAGES C CXX)

if(NOT CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "ports/cortex-m is a cross project: configure it with "
                      "-DCMAKE_TOOLCHAIN_FILE=ports/cortex-m/cmake/arm-none-eabi.cmake")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# One optimisation level for the whole image, independent of CMAKE_BUILD_TYPE (leave that empty).
# -O2: the 2D image is ~44 KiB; -Os saves ~3.5 KiB and costs ~20 % more instructions per iteration.
set(IBRRT_CM_OPT -O2 CACHE STRING "Optimisation flags of the firmware (lib, port, firmware)")

get_filename_component(IBRRT_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(IBRRT_CM_CCD_ROOT "" CACHE PATH "libccd built for the target (libccd.sh target OUT: OUT/install)")
set(IBRRT_CM_EIGEN_INCLUDE /usr/include/eigen3 CACHE PATH "Eigen's headers (header-only)")
option(IBRRT_CM_ASSERTS "Keep IBRRT_ASSERT checks in the firmware (routed to the port's sink)" ON)
option(IBRRT_WERROR "Treat warnings as errors in lib/ too" OFF)

if(NOT EXISTS ${IBRRT_CM_CCD_ROOT}/lib/libccd.a)
  message(FATAL_ERROR "IBRRT_CM_CCD_ROOT='${IBRRT_CM_CCD_ROOT}' has no lib/libccd.a: "
                      "run ports/cortex-m/libccd.sh target OUT and pass OUT/install")
endif()
if(NOT EXISTS ${IBRRT_CM_EIGEN_INCLUDE}/Eigen/Core)
  message(FATAL_ERROR "Eigen not found at IBRRT_CM_EIGEN_INCLUDE='${IBRRT_CM_EIGEN_INCLUDE}'")
endif()

# libccd for the target, under the name lib/ links (`ccd`).
add_library(ccd STATIC IMPORTED GLOBAL)
set_target_properties(ccd PROPERTIES
  IMPORTED_LOCATION ${IBRRT_CM_CCD_ROOT}/lib/libccd.a
  INTERFACE_INCLUDE_DIRECTORIES ${IBRRT_CM_CCD_ROOT}/include)
add_library(eigen INTERFACE IMPORTED)
set_target_properties(eigen PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${IBRRT_CM_EIGEN_INCLUDE})
# Eigen on the M4: no SIMD to use, no eigen_assert, and no iostream (EIGEN_NO_IO).
target_compile_definitions(eigen INTERFACE EIGEN_NO_DEBUG EIGEN_DONT_VECTORIZE EIGEN_NO_IO)

set(IBRRT_WARNINGS -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion)
# The port's own code is warning-free on this compiler; lib/'s warnings are errors only with
# IBRRT_WERROR (the host presets hold lib/ to that already).
set(IBRRT_CM_WARNINGS ${IBRRT_WARNINGS} -Werror)
if(IBRRT_WERROR)
  list(APPEND IBRRT_WARNINGS -Werror)
endif()
# What every object of the image is built with (the CPU flags come from the toolchain file).
add_library(ibrrt_cm_flags INTERFACE)
target_compile_options(ibrrt_cm_flags INTERFACE
  ${IBRRT_CM_OPT} -g -ffunction-sections -fdata-sections
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics>
  # Short __FILE__ in assert messages (and in flash).
  -fmacro-prefix-map=${IBRRT_ROOT}/=)
target_link_options(ibrrt_cm_flags INTERFACE -Wl,--gc-sections)

# The core, from lib/'s own sources.
file(GLOB IBRRT_LIB_SOURCES CONFIGURE_DEPENDS ${IBRRT_ROOT}/lib/src/*.cpp)
add_library(ibrrt STATIC ${IBRRT_LIB_SOURCES})
target_include_directories(ibrrt PUBLIC ${IBRRT_ROOT}/lib/include)
target_include_directories(ibrrt SYSTEM PUBLIC ${IBRRT_CM_EIGEN_INCLUDE})
target_link_libraries(ibrrt PUBLIC eigen ibrrt_cm_flags PRIVATE ccd)
target_compile_options(ibrrt PRIVATE ${IBRRT_WARNINGS})
if(NOT IBRRT_CM_ASSERTS)
  target_compile_definitions(ibrrt PUBLIC NDEBUG)
endif()

# The board: vector table, SysTick clock, semihosting console, assert sink.
add_library(ibrrt_cm_board OBJECT board/startup.c board/board.cpp)
target_include_directories(ibrrt_cm_board PUBLIC board)
target_link_libraries(ibrrt_cm_board PUBLIC ibrrt_cm_flags)
target_compile_options(ibrrt_cm_board PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${IBRRT_CM_WARNINGS}>)

# One firmware image: ibrrt_cm_image(NAME JOBS <2d|3d|2d3d> NODES <n> [FLASH <size> RAM <size>]
#                                    [WCET])
# WCET adds the --wcet jobs (src/wcet.hpp: all four planners, so it is kept out of the product
# image's flash).
# FLASH/RAM become the linker script's region lengths, so an image over budget does not link.
function(ibrrt_cm_image name)
  cmake_parse_arguments(A "WCET" "JOBS;NODES;FLASH;RAM" "" ${ARGN})
  add_executable(${name} src/firmware.cpp src/job.cpp $<$<BOOL:${A_WCET}>:src/wcet.cpp>)
  set_target_properties(${name} PROPERTIES SUFFIX .elf)
  target_include_directories(${name} PRIVATE src)
  target_link_libraries(${name} PRIVATE ibrrt ibrrt_cm_board ibrrt_cm_flags)
  target_compile_options(${name} PRIVATE ${IBRRT_CM_WARNINGS})
  string(FIND "${A_JOBS}" 2d has2d)
  string(FIND "${A_JOBS}" 3d has3d)
  target_compile_definitions(${name} PRIVATE IBRRT_CM_IMAGE="${name}"
    IBRRT_CM_NODES=${A_NODES} IBRRT_CM_JOB_2D=$<IF:$<EQUAL:${has2d},-1>,0,1>
    IBRRT_CM_JOB_3D=$<IF:$<EQUAL:${has3d},-1>,0,1> IBRRT_CM_WCET=$<BOOL:${A_WCET}>)
  set(ld ${CMAKE_CURRENT_SOURCE_DIR}/board/mps2_an386.ld)
  target_link_options(${name} PRIVATE -T${ld} -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map
                      -Wl,--print-memory-usage)
  if(A_FLASH)
    target_link_options(${name} PRIVATE -Wl,--defsym=__flash_size=${A_FLASH})
  endif()
  if(A_RAM)
    target_link_options(${name} PRIVATE -Wl,--defsym=__ram_size=${A_RAM})
  endif()
  # picolibc's integer-only printf: the firmware formats its own floats.
  target_link_options(${name} PRIVATE -DPICOLIBC_INTEGER_PRINTF_SCANF)
  set_property(TARGET ${name} APPEND PROPERTY LINK_DEPENDS ${ld})
endfunction()

# The product image: 2D-Cluttered (A), 4,096 nodes, in the targets (64 KiB flash, 160 KiB RAM).
ibrrt_cm_image(ibrrt_cm_2d JOBS 2d NODES 4096 FLASH 64K RAM 160K)
# The same with 16,384 nodes, for the RAM-per-node measurement (fits only the board).
ibrrt_cm_image(ibrrt_cm_2d_16k JOBS 2d NODES 16384)
# Both scenes (2D-Cluttered (A) and barriers-3d, which exercises libccd), 4,096 nodes each.
ibrrt_cm_image(ibrrt_cm JOBS 2d3d NODES 4096)
# The --wcet jobs (ports/cortex-m/wcet.sh): the four planners on both scenes, 4,096 nodes, the
# budget recycled; the board's full memory.
ibrrt_cm_image(ibrrt_cm_wcet JOBS 2d3d NODES 4096 WCET)
