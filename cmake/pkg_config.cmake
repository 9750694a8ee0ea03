# ibrrt.pc for pkg-config (included from the top-level CMakeLists.txt when IBRRT_INSTALL is on).
#
# Cflags: ibrrt's headers, and Eigen's for C++ users (a C user includes only ibrrt/ibrrt.h,
# which needs nothing else). Libs: the library, libccd, libm. lib/ refers to no symbol of the
# C++ runtime (no exceptions, RTTI, heap or iostreams), so a C program links the static library
# with gcc alone; the packaging tests (tests/packaging.cmake) link one so. A shared ibrrt needs
# libccd only privately.
#
# Eigen and libccd are named as pkg-config packages (eigen3, ccd) where pkg-config knows them,
# else by the directories CMake found them in.
find_package(PkgConfig QUIET)
set(ibrrt_pc_eigen "")
set(ibrrt_pc_ccd "")
if(PKG_CONFIG_FOUND)
  pkg_check_modules(IBRRT_PC_EIGEN3 QUIET eigen3)
  pkg_check_modules(IBRRT_PC_CCD QUIET ccd)
  if(IBRRT_PC_EIGEN3_FOUND)
    set(ibrrt_pc_eigen eigen3)
  endif()
  if(IBRRT_PC_CCD_FOUND)
    set(ibrrt_pc_ccd ccd)
  endif()
endif()

set(IBRRT_PC_REQUIRES "")
set(IBRRT_PC_REQUIRES_PRIVATE "")
set(IBRRT_PC_LIBS "")
set(IBRRT_PC_LIBS_PRIVATE "")
set(IBRRT_PC_CFLAGS "")
if(ibrrt_pc_eigen)
  list(APPEND IBRRT_PC_REQUIRES eigen3)
else()
  get_target_property(eigen_dirs Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  foreach(dir IN LISTS eigen_dirs)
    string(APPEND IBRRT_PC_CFLAGS " -I${dir}")
  endforeach()
endif()

set(ccd_libs "")
if(NOT ibrrt_pc_ccd)
  get_target_property(ccd_location ccd LOCATION)
  get_filename_component(ccd_dir "${ccd_location}" DIRECTORY)
  set(ccd_libs "-L${ccd_dir} -lccd")
endif()
get_target_property(ibrrt_type ibrrt TYPE)
if(ibrrt_type STREQUAL "STATIC_LIBRARY")
  if(ibrrt_pc_ccd)
    list(APPEND IBRRT_PC_REQUIRES ccd)
  endif()
  string(APPEND IBRRT_PC_LIBS "${ccd_libs} -lm")
else()
  if(ibrrt_pc_ccd)
    list(APPEND IBRRT_PC_REQUIRES_PRIVATE ccd)
  endif()
  string(APPEND IBRRT_PC_LIBS_PRIVATE "${ccd_libs} -lm")
endif()
list(JOIN IBRRT_PC_REQUIRES ", " IBRRT_PC_REQUIRES)
list(JOIN IBRRT_PC_REQUIRES_PRIVATE ", " IBRRT_PC_REQUIRES_PRIVATE)
string(STRIP "${IBRRT_PC_LIBS}" IBRRT_PC_LIBS)
string(STRIP "${IBRRT_PC_CFLAGS}" IBRRT_PC_CFLAGS)

# From <prefix>/<libdir>/pkgconfig back up to <prefix>.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  message(FATAL_ERROR "ibrrt.pc: CMAKE_INSTALL_LIBDIR must be relative to the prefix")
endif()
file(RELATIVE_PATH IBRRT_PC_UP "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
string(REGEX REPLACE "/$" "" IBRRT_PC_UP "${IBRRT_PC_UP}")
configure_file(${CMAKE_CURRENT_LIST_DIR}/ibrrt.pc.in ${CMAKE_CURRENT_BINARY_DIR}/ibrrt.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ibrrt.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
