# Included by the top-level CMakeLists.txt when it is configured with the Cortex-M port's
# toolchain file (cmake/arm-none-eabi.cmake sets IBRRT_CM_TOOLCHAIN): the host tools, the tests
# and the OMPL port are host programs, so they default to off, and libccd for the target is found
# or built (cmake/ccd.cmake). The top-level then adds ports/cortex-m after lib/, which puts the
# port's flags on lib and adds the board, the images and their install rules.
set(IBRRT_BUILD_HOST OFF CACHE BOOL "Build ports/host (the ibrrt command-line tool)")
set(IBRRT_BUILD_TESTS OFF CACHE BOOL "Build the test suite")
set(IBRRT_BUILD_OMPL OFF CACHE BOOL "Build ports/ompl where OMPL is installed")
include(${CMAKE_CURRENT_LIST_DIR}/ccd.cmake)
