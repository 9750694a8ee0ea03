# libccd for the target, for find_package(ccd): included by ports/cortex-m/CMakeLists.txt (a build
# of the port on its own or inside a firmware project) and by the top-level CMakeLists.txt (a build
# with the port's toolchain file), before they look for libccd.
#
# Where it comes from, in order: IBRRT_CM_CCD_ROOT (an install prefix, e.g. OUT/install of
# `ports/cortex-m/libccd.sh target OUT BOARD`), CMAKE_PREFIX_PATH, and otherwise the same script,
# run here once into the build tree (IBRRT_CM_BUILD_CCD, on by default). Host libraries are never
# searched (the toolchain file's CMAKE_FIND_ROOT_PATH_MODE_PACKAGE).
set(IBRRT_CM_CCD_ROOT "" CACHE PATH
    "libccd for the target: the install prefix of ports/cortex-m/libccd.sh target OUT (OUT/install)")
option(IBRRT_CM_BUILD_CCD "Build libccd for the target with ports/cortex-m/libccd.sh if not found" ON)
set(IBRRT_CM_OPT -O2 CACHE STRING "Optimisation flags of the firmware (lib, libccd, port, firmware)")

if(IBRRT_CM_CCD_ROOT)
  list(PREPEND CMAKE_PREFIX_PATH ${IBRRT_CM_CCD_ROOT})
endif()
find_package(ccd CONFIG QUIET)
if(NOT ccd_FOUND)
  set(_ibrrt_cm_ccd_out ${CMAKE_BINARY_DIR}/libccd-target-${IBRRT_CM_BOARD})
  if(NOT IBRRT_CM_BUILD_CCD)
    message(FATAL_ERROR "libccd for ${IBRRT_CM_BOARD} not found: run ports/cortex-m/libccd.sh target "
                        "OUT ${IBRRT_CM_BOARD} and pass -DIBRRT_CM_CCD_ROOT=OUT/install")
  endif()
  message(STATUS "libccd for ${IBRRT_CM_BOARD} not found: building it "
                 "(ports/cortex-m/libccd.sh target ${_ibrrt_cm_ccd_out} ${IBRRT_CM_BOARD})")
  string(REPLACE ";" " " _ibrrt_cm_opt "${IBRRT_CM_OPT}")
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env "IBRRT_CM_OPT=${_ibrrt_cm_opt}"
            bash ${CMAKE_CURRENT_LIST_DIR}/../libccd.sh target ${_ibrrt_cm_ccd_out} ${IBRRT_CM_BOARD}
    RESULT_VARIABLE _ibrrt_cm_ccd_status)
  if(NOT _ibrrt_cm_ccd_status EQUAL 0)
    message(FATAL_ERROR "ports/cortex-m/libccd.sh failed (${_ibrrt_cm_ccd_status})")
  endif()
  list(PREPEND CMAKE_PREFIX_PATH ${_ibrrt_cm_ccd_out}/install)
  find_package(ccd CONFIG REQUIRED)
endif()
