# Packaging (included by tests/CMakeLists.txt): the build installed to a temporary prefix, the
# README's C and C++ examples built as they stand against it (pkg-config with gcc and g++, and
# the README's CMakeLists.txt), a strict find_package consumer, and an add_subdirectory consumer
# whose own install leaves ibrrt out. tests/packaging/run.cmake does each step.
# IBRRT_INSTALL must be known here: it once was declared after tests/, and a first configure
# (every CI run on a clean clone) then defined no packaging test at all, silently.
if(NOT DEFINED IBRRT_INSTALL)
  message(FATAL_ERROR "tests/packaging.cmake: IBRRT_INSTALL is not declared yet (CMakeLists.txt)")
endif()
set(IBRRT_PACKAGING_WORK ${CMAKE_BINARY_DIR}/packaging)
set(IBRRT_PACKAGING_ARGS -DWORK=${IBRRT_PACKAGING_WORK} -DBUILD=${CMAKE_BINARY_DIR}
    -DSOURCE=${PROJECT_SOURCE_DIR} -DGENERATOR=${CMAKE_GENERATOR}
    -DC_COMPILER=${CMAKE_C_COMPILER} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DWERROR=${IBRRT_WERROR})
find_program(IBRRT_PKG_CONFIG pkg-config)
set(steps install readme_c_cmake find_package add_subdirectory)
if(IBRRT_PKG_CONFIG)
  list(APPEND steps readme_c readme_cxx)
endif()
if(NOT IBRRT_INSTALL)
  set(steps "")  # nothing to install from this build
endif()
foreach(step IN LISTS steps)
  add_test(NAME packaging_${step}
           COMMAND ${CMAKE_COMMAND} -DSTEP=${step} ${IBRRT_PACKAGING_ARGS}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/packaging/run.cmake)
  if(step STREQUAL "install")
    set_tests_properties(packaging_install PROPERTIES FIXTURES_SETUP ibrrt_prefix)
  else()
    set_tests_properties(packaging_${step} PROPERTIES FIXTURES_REQUIRED ibrrt_prefix TIMEOUT 600)
  endif()
  # Sanitizer builds install an instrumented library that plain consumers cannot link.
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
    set_tests_properties(packaging_${step} PROPERTIES DISABLED TRUE)
  endif()
endforeach()
if(NOT IBRRT_PKG_CONFIG)
  add_test(NAME packaging_pkg_config COMMAND ${CMAKE_COMMAND} -E echo
           "SKIPPED: pkg-config not installed")
  set_tests_properties(packaging_pkg_config PROPERTIES SKIP_REGULAR_EXPRESSION SKIPPED)
endif()
