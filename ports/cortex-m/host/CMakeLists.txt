# The firmware's host twin: lib/ compiled for the host against libccd built in single precision
# (libccd.sh host OUT), so that host and target do the same arithmetic in every collision test,
# and ibrrt_cm_twin, which runs the firmware's jobs on it (host_main.cpp without ports/host).
# The main build's ibrrt_cm_host links the project's own lib (libccd double precision, as
# Debian ships it); for 2D-Cluttered (A), whose tests are all analytic, that makes no difference.
#
#   cmake -S ports/cortex-m/host -B build/cortex-m/twin -DIBRRT_CM_CCD_ROOT=.../libccd-host/install
cmake_minimum_required(VERSION 3.25)
project(ibrrt_cm_twin LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
get_filename_component(IBRRT_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../../.. ABSOLUTE)
set(IBRRT_CM_CCD_ROOT "" CACHE PATH "libccd built for the host in single precision (OUT/install)")
if(NOT EXISTS ${IBRRT_CM_CCD_ROOT}/lib/libccd.a)
  message(FATAL_ERROR "IBRRT_CM_CCD_ROOT='${IBRRT_CM_CCD_ROOT}' has no lib/libccd.a: "
                      "run ports/cortex-m/libccd.sh host OUT and pass OUT/install")
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(ccd STATIC IMPORTED)
set_target_properties(ccd PROPERTIES
  IMPORTED_LOCATION ${IBRRT_CM_CCD_ROOT}/lib/libccd.a
  INTERFACE_INCLUDE_DIRECTORIES ${IBRRT_CM_CCD_ROOT}/include)

# The firmware's options, where they could change a result: no contraction, Eigen unvectorised.
set(flags -O2 -fno-exceptions -fno-rtti -ffp-contract=off)
file(GLOB IBRRT_LIB_SOURCES CONFIGURE_DEPENDS ${IBRRT_ROOT}/lib/src/*.cpp)
add_library(ibrrt_twin_lib STATIC ${IBRRT_LIB_SOURCES})
target_include_directories(ibrrt_twin_lib PUBLIC ${IBRRT_ROOT}/lib/include)
target_link_libraries(ibrrt_twin_lib PUBLIC Eigen3::Eigen PRIVATE ccd)
target_compile_definitions(ibrrt_twin_lib PUBLIC EIGEN_NO_DEBUG EIGEN_DONT_VECTORIZE)
target_compile_options(ibrrt_twin_lib PRIVATE ${flags})

add_executable(ibrrt_cm_twin host_main.cpp ../src/job.cpp)
target_include_directories(ibrrt_cm_twin PRIVATE ../src)
target_link_libraries(ibrrt_cm_twin PRIVATE ibrrt_twin_lib)
target_compile_options(ibrrt_cm_twin PRIVATE ${flags})
