# Compile- and link-level misuse checks (tests/test_misuse.cpp has the run-time ones), included
# by tests/CMakeLists.txt. See docs/robustness.md, "Bad input".

set(IBRRT_MISUSE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/misuse)

# misuse_abi_scalar: a file built with IBRRT_SCALAR=double needs other symbols than the float
# library defines (the scalar's inline namespace), read with nm.
foreach(scalar float double)
  add_library(ibrrt_abi_probe_${scalar} OBJECT ${IBRRT_MISUSE_DIR}/abi_probe.cpp)
  target_link_libraries(ibrrt_abi_probe_${scalar} PRIVATE ibrrt)
  target_compile_options(ibrrt_abi_probe_${scalar} PRIVATE ${IBRRT_WARNINGS})
endforeach()
target_compile_definitions(ibrrt_abi_probe_double PRIVATE IBRRT_SCALAR=double)
# The objects are not linked into anything: build them with the tests.
add_custom_target(ibrrt_abi_probes ALL DEPENDS ibrrt_abi_probe_float ibrrt_abi_probe_double)
add_test(NAME misuse_abi_scalar
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DFLOAT_OBJ=$<TARGET_OBJECTS:ibrrt_abi_probe_float>
                 -DDOUBLE_OBJ=$<TARGET_OBJECTS:ibrrt_abi_probe_double> -DLIB=$<TARGET_FILE:ibrrt>
                 -P ${IBRRT_MISUSE_DIR}/abi_check.cmake)

# misuse_nodiscard: dropping a Status (or an InvariantReport) does not compile under -Werror;
# with GCC, a double narrowed into a float argument is reported too (probe 6).
set(probes 1 2 3 4 5)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND probes 6)
endif()
set(probe_flags -std=c++20 -Werror -Wall -Wextra -Wconversion -Wfloat-conversion
    -I${PROJECT_SOURCE_DIR}/lib/include
    # (Eigen has one include directory; as a system header its own warnings are not ours.)
    "-isystem$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>")
add_test(NAME misuse_nodiscard
         COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} "-DFLAGS=${probe_flags}"
                 -DSOURCE=${IBRRT_MISUSE_DIR}/nodiscard_probe.cpp "-DPROBES=${probes}"
                 -P ${IBRRT_MISUSE_DIR}/probe.cmake)

# misuse_static_checks_cortex_m: the compile-time rules (misuse_static_checks.hpp) with a 32-bit
# size_t, by the Cortex-M port's compiler and CPU flags. Skipped where it is not installed.
find_program(IBRRT_ARM_GXX arm-none-eabi-g++)
if(IBRRT_ARM_GXX)
  add_test(NAME misuse_static_checks_cortex_m
           COMMAND ${IBRRT_ARM_GXX} -std=c++20 -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16
                   -mfloat-abi=hard --specs=picolibcpp.specs -fno-exceptions -fno-rtti
                   -DEIGEN_NO_DEBUG -DEIGEN_DONT_VECTORIZE -DEIGEN_NO_IO ${IBRRT_WARNINGS} -Werror
                   -I${PROJECT_SOURCE_DIR}/lib/include -I${CMAKE_CURRENT_SOURCE_DIR}
                   -isystem /usr/include/eigen3 -fsyntax-only
                   ${IBRRT_MISUSE_DIR}/cortex_m_static_checks.cpp)
else()
  add_test(NAME misuse_static_checks_cortex_m COMMAND ${CMAKE_COMMAND} -E echo
           "SKIPPED: arm-none-eabi-g++ not installed")
  set_tests_properties(misuse_static_checks_cortex_m PROPERTIES SKIP_REGULAR_EXPRESSION SKIPPED)
endif()
