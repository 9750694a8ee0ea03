cmake_minimum_required(VERSION 3.25)
project(ibrrt VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Fixed-memory RRT*, B-RRT* and IB-RRT* for R^2 and R^3")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# With the Cortex-M port's toolchain file: no host tools or tests, libccd for the target.
if(IBRRT_CM_TOOLCHAIN)
  include(ports/cortex-m/cmake/top-level.cmake)
endif()

option(IBRRT_WERROR "Treat warnings as errors" OFF)
option(IBRRT_BUILD_HOST "Build ports/host (the ibrrt command-line tool)" ${PROJECT_IS_TOP_LEVEL})
option(IBRRT_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
# (Declared here, before tests/, whose packaging tests exist only when it is on: declared after
# them, a first configure, as every CI run on a clean clone is, defined no packaging test.)
option(IBRRT_INSTALL "Install the library, its headers, CMake package, ibrrt.pc and LICENSE"
       ${PROJECT_IS_TOP_LEVEL})

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ccd REQUIRED)

# Warnings for everything this project compiles itself.
set(IBRRT_WARNINGS -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion)
if(IBRRT_WERROR)
  list(APPEND IBRRT_WARNINGS -Werror)
endif()

add_subdirectory(lib)
if(IBRRT_CM_TOOLCHAIN)
  add_subdirectory(ports/cortex-m)  # the port's flags on lib, the board, the images
endif()

if(IBRRT_BUILD_HOST AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ports/host/CMakeLists.txt)
  add_subdirectory(ports/host)
endif()

option(IBRRT_BUILD_OMPL "Build ports/ompl where OMPL is installed" ${PROJECT_IS_TOP_LEVEL})
if(IBRRT_BUILD_OMPL AND IBRRT_BUILD_HOST AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ports/ompl/CMakeLists.txt)
  add_subdirectory(ports/ompl)
endif()

if(PROJECT_IS_TOP_LEVEL AND IBRRT_BUILD_TESTS)
  enable_testing()
  find_package(doctest REQUIRED)
  add_subdirectory(tests)
endif()

# Install and export (IBRRT_INSTALL, above): find_package(ibrrt) gives ibrrt::ibrrt; pkg-config
# gets ibrrt.pc. Off by default as a subproject (add_subdirectory, FetchContent): the consumer's
# own install then leaves ibrrt out unless it sets IBRRT_INSTALL.
if(IBRRT_INSTALL)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  install(TARGETS ibrrt EXPORT ibrrtTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY lib/include/ibrrt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT ibrrtTargets NAMESPACE ibrrt:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ibrrt)
  configure_package_config_file(cmake/ibrrtConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/ibrrtConfig.cmake
                                INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ibrrt)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ibrrtConfigVersion.cmake
                                   COMPATIBILITY SameMajorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ibrrtConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ibrrtConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ibrrt)
  install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
  include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/pkg_config.cmake)
endif()
