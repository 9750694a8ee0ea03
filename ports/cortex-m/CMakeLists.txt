# ports/cortex-m: the core built for an Arm Cortex-M board (IBRRT_CM_BOARD: QEMU's mps2-an386,
# Cortex-M4F, or mps2-an500, Cortex-M7), the board support a firmware links, and firmware images
# that plan on built-in scenes from static storage. Three ways in, all with the port's toolchain
# file (cmake/arm-none-eabi.cmake); each gives the targets
#
#   ibrrt::ibrrt           lib/, compiled with the port's flags (no PIC, IBRRT_CM_OPT, sections)
#   ibrrt::cortex_m_board  the board: vector table, SysTick clock, semihosting console, stack
#                          guard, assert sink, the linker script; links ibrrt::ibrrt and
#                          ibrrt::cortex_m_flags. A firmware links this one.
#   ibrrt::cortex_m_flags  what every object of an image is built with (usage requirements)
#
# and the function ibrrt_cm_firmware(TARGET [FLASH ..] [RAM ..] ...) (cmake/ibrrt_cm_firmware.cmake):
#
# 1. on its own (the port's images; ports/cortex-m/run.sh does this):
#      cmake -S ports/cortex-m -B build/cortex-m/fw -G Ninja \
#            -DCMAKE_TOOLCHAIN_FILE=$PWD/ports/cortex-m/cmake/arm-none-eabi.cmake
# 2. inside a firmware project: add_subdirectory(<ibrrt>/ports/cortex-m ibrrt-cortex-m)
#    (examples/plan-2d/CMakeLists.txt); the images are then not built (IBRRT_CM_IMAGES)
# 3. through the top-level project, which adds this directory when configured with the toolchain
#    file, and installs it: find_package(ibrrt_cortex_m) in the firmware project.
#
# libccd for the target comes from cmake/ccd.cmake: IBRRT_CM_CCD_ROOT, CMAKE_PREFIX_PATH, or
# built into the build tree by ports/cortex-m/libccd.sh.
cmake_minimum_required(VERSION 3.25)
project(ibrrt_cortex_m LANGUAGES C CXX)

if(NOT CMAKE_CROSSCOMPILING OR NOT IBRRT_CM_TOOLCHAIN)
  message(FATAL_ERROR "ports/cortex-m is a cross project: configure it with "
                      "-DCMAKE_TOOLCHAIN_FILE=<ibrrt>/ports/cortex-m/cmake/arm-none-eabi.cmake")
endif()

get_filename_component(IBRRT_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(IBRRT_CM_OPT -O2 CACHE STRING "Optimisation flags of the firmware (lib, libccd, port, firmware)")
option(IBRRT_CM_ASSERTS "Keep IBRRT_ASSERT checks in the firmware (routed to the port's sink)" ON)
# The port's images: built when the port is the project, or the top-level ibrrt project is.
if(PROJECT_IS_TOP_LEVEL OR CMAKE_SOURCE_DIR STREQUAL IBRRT_ROOT)
  set(_ibrrt_cm_images_default ON)
else()
  set(_ibrrt_cm_images_default OFF)
endif()
option(IBRRT_CM_IMAGES "Build the port's firmware images (ibrrt_cm, ibrrt_cm_2d, ...)"
       ${_ibrrt_cm_images_default})

# The board's facts (the toolchain file chose its CPU flags).
if(IBRRT_CM_BOARD STREQUAL "mps2-an386")
  set(IBRRT_CM_CORE cortex-m4f)
elseif(IBRRT_CM_BOARD STREQUAL "mps2-an500")
  set(IBRRT_CM_CORE cortex-m7)
endif()
# Both boards have the same memory map (code at 0, RAM at 0x20000000, 4 MiB each).
set(IBRRT_CM_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/board/mps2.ld)

include(GNUInstallDirs)  # (lib/ and the install rules use its directories)
set(IBRRT_CM_WARNINGS -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion -Werror)

# lib/: the top-level project's target if there is one (build 3), else lib/CMakeLists.txt here.
if(NOT TARGET ibrrt)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/ccd.cmake)
  option(IBRRT_WERROR "Treat warnings as errors in lib/ too" OFF)
  set(IBRRT_WARNINGS -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion)
  if(IBRRT_WERROR)
    list(APPEND IBRRT_WARNINGS -Werror)
  endif()
  add_subdirectory(${IBRRT_ROOT}/lib ${CMAKE_CURRENT_BINARY_DIR}/ibrrt-lib)
  set(_ibrrt_cm_lib_from_top OFF)
else()
  set(_ibrrt_cm_lib_from_top ON)
endif()

# What every object of an image is built with (the CPU flags come from the toolchain file).
add_library(ibrrt_cm_flags INTERFACE)
add_library(ibrrt::cortex_m_flags ALIAS ibrrt_cm_flags)
set_target_properties(ibrrt_cm_flags PROPERTIES EXPORT_NAME cortex_m_flags)
target_compile_options(ibrrt_cm_flags INTERFACE
  ${IBRRT_CM_OPT} -g -ffunction-sections -fdata-sections
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics>
  # Short __FILE__ in assert messages (and in flash).
  $<BUILD_INTERFACE:-fmacro-prefix-map=${IBRRT_ROOT}/=>)
# Eigen on a Cortex-M: no SIMD to use, no eigen_assert, no iostream. IBRRT_VALIDATE keeps
# IBRRT_ASSERT on whatever the build type (a CMAKE_BUILD_TYPE of Release adds -DNDEBUG).
target_compile_definitions(ibrrt_cm_flags INTERFACE EIGEN_NO_DEBUG EIGEN_DONT_VECTORIZE EIGEN_NO_IO
                           $<IF:$<BOOL:${IBRRT_CM_ASSERTS}>,IBRRT_VALIDATE,NDEBUG>)
target_link_options(ibrrt_cm_flags INTERFACE -Wl,--gc-sections)

# lib/ with the same flags, applied to its own compilation only (its exported interface stays
# lib's). No position-independent code on a bare-metal target.
set_target_properties(ibrrt PROPERTIES POSITION_INDEPENDENT_CODE OFF)
target_compile_options(ibrrt PRIVATE $<TARGET_PROPERTY:ibrrt_cm_flags,INTERFACE_COMPILE_OPTIONS>)
target_compile_definitions(ibrrt PRIVATE
                           $<TARGET_PROPERTY:ibrrt_cm_flags,INTERFACE_COMPILE_DEFINITIONS>)

# The board: vector table, SysTick clock, semihosting console, assert sink, linker script. An
# object library, so that its vector table and assert sink are always linked (from an archive,
# lib's weak assert default could win over the sink).
add_library(ibrrt_cm_board OBJECT board/startup.c board/board.cpp)
add_library(ibrrt::cortex_m_board ALIAS ibrrt_cm_board)
set_target_properties(ibrrt_cm_board PROPERTIES EXPORT_NAME cortex_m_board
                      IBRRT_CM_LINKER_SCRIPT ${IBRRT_CM_LINKER_SCRIPT})
target_include_directories(ibrrt_cm_board PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/board>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ibrrt/cortex-m>)
target_compile_definitions(ibrrt_cm_board PUBLIC IBRRT_CM_BOARD_NAME="${IBRRT_CM_BOARD}"
                           IBRRT_CM_CORE_NAME="${IBRRT_CM_CORE}")
target_link_libraries(ibrrt_cm_board PUBLIC ibrrt ibrrt_cm_flags)
target_link_options(ibrrt_cm_board INTERFACE
  $<BUILD_INTERFACE:-T${IBRRT_CM_LINKER_SCRIPT}>
  $<INSTALL_INTERFACE:-T$<INSTALL_PREFIX>/${CMAKE_INSTALL_LIBDIR}/cmake/ibrrt_cortex_m/mps2.ld>)
target_compile_options(ibrrt_cm_board PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${IBRRT_CM_WARNINGS}>)

include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/ibrrt_cm_firmware.cmake)

if(IBRRT_CM_IMAGES)
  # One of the port's images: ibrrt_cm_image(NAME JOBS <2d|3d|2d3d> NODES <n>
  #                                          [FLASH <size> RAM <size>] [WCET])
  # WCET adds the --wcet jobs (src/wcet.hpp: all four planners, so it is kept out of the
  # product image's flash).
  function(ibrrt_cm_image name)
    cmake_parse_arguments(A "WCET" "JOBS;NODES;FLASH;RAM" "" ${ARGN})
    add_executable(${name} src/firmware.cpp src/job.cpp $<$<BOOL:${A_WCET}>:src/wcet.cpp>)
    target_include_directories(${name} PRIVATE src)
    target_compile_options(${name} PRIVATE ${IBRRT_CM_WARNINGS})
    string(FIND "${A_JOBS}" 2d has2d)
    string(FIND "${A_JOBS}" 3d has3d)
    target_compile_definitions(${name} PRIVATE IBRRT_CM_IMAGE="${name}"
      IBRRT_CM_NODES=${A_NODES} IBRRT_CM_JOB_2D=$<IF:$<EQUAL:${has2d},-1>,0,1>
      IBRRT_CM_JOB_3D=$<IF:$<EQUAL:${has3d},-1>,0,1> IBRRT_CM_WCET=$<BOOL:${A_WCET}>)
    set(budget)
    if(A_FLASH)
      list(APPEND budget FLASH ${A_FLASH})
    endif()
    if(A_RAM)
      list(APPEND budget RAM ${A_RAM})
    endif()
    # picolibc's integer-only printf: the firmware formats its own floats.
    ibrrt_cm_firmware(${name} ${budget} INTEGER_PRINTF)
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
endif()

# Installed with the top-level project (build 3), next to lib: find_package(ibrrt_cortex_m)
# gives the targets above and ibrrt_cm_firmware() for the board it was built for.
if(_ibrrt_cm_lib_from_top AND (NOT DEFINED IBRRT_INSTALL OR IBRRT_INSTALL))
  include(CMakePackageConfigHelpers)
  set(_ibrrt_cm_pkg ${CMAKE_INSTALL_LIBDIR}/cmake/ibrrt_cortex_m)
  install(TARGETS ibrrt_cm_board ibrrt_cm_flags EXPORT ibrrt_cortex_mTargets
          OBJECTS DESTINATION ${CMAKE_INSTALL_LIBDIR}/ibrrt_cortex_m)
  install(FILES board/board.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ibrrt/cortex-m)
  install(FILES ${IBRRT_CM_LINKER_SCRIPT} cmake/ibrrt_cm_firmware.cmake DESTINATION ${_ibrrt_cm_pkg})
  install(EXPORT ibrrt_cortex_mTargets NAMESPACE ibrrt:: DESTINATION ${_ibrrt_cm_pkg})
  configure_package_config_file(cmake/ibrrt_cortex_mConfig.cmake.in
                                ${CMAKE_CURRENT_BINARY_DIR}/ibrrt_cortex_mConfig.cmake
                                INSTALL_DESTINATION ${_ibrrt_cm_pkg})
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ibrrt_cortex_mConfig.cmake DESTINATION ${_ibrrt_cm_pkg})
endif()
