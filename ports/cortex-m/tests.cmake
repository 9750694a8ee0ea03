# ports/cortex-m's test, included by tests/CMakeLists.txt (so this is the tests directory scope).
#
# cortex_m_qemu builds the firmware for the Cortex-M4F (libccd for the target, if needed), runs
# it under qemu-system-arm -M mps2-an386, and checks its sizes, RAM, heap-freedom, timing, and
# that its paths are the host's for the same seed (see ports/cortex-m/test.sh). It is skipped
# (ctest SKIP_RETURN_CODE 77) only where the cross tools or QEMU are not installed.

set(IBRRT_CM_DIR ${PROJECT_SOURCE_DIR}/ports/cortex-m)

# The firmware's jobs on the host build of lib/, and the host-side checks of its output.
add_executable(ibrrt_cm_host ${IBRRT_CM_DIR}/host/host_main.cpp ${IBRRT_CM_DIR}/src/job.cpp)
target_include_directories(ibrrt_cm_host PRIVATE ${IBRRT_CM_DIR}/src)
target_link_libraries(ibrrt_cm_host PRIVATE ibrrt)
if(TARGET ibrrt::scene)
  target_link_libraries(ibrrt_cm_host PRIVATE ibrrt::scene ibrrt::report ibrrt::host_assert_sink)
  target_compile_definitions(ibrrt_cm_host PRIVATE IBRRT_CM_HAVE_HOST)
endif()
target_compile_options(ibrrt_cm_host PRIVATE ${IBRRT_WARNINGS} -ffp-contract=off)

set(IBRRT_CM_TEST_ARGS --host $<TARGET_FILE:ibrrt_cm_host>)
if(TARGET ibrrt_cli)
  list(APPEND IBRRT_CM_TEST_ARGS --cli $<TARGET_FILE:ibrrt_cli>)
endif()
# One firmware build tree for every preset: the image does not depend on the host build type,
# and the second preset then only re-runs QEMU.
add_test(NAME cortex_m_qemu
         COMMAND bash ${IBRRT_CM_DIR}/test.sh ${IBRRT_CM_TEST_ARGS}
                 --build ${PROJECT_SOURCE_DIR}/build/cortex-m)
set_tests_properties(cortex_m_qemu PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
                     RESOURCE_LOCK ibrrt_cortex_m_build FIXTURES_SETUP ibrrt_cortex_m_results)

# cortex_m_qemu_an500: the same checks on the second board, QEMU's mps2-an500 (Cortex-M7,
# FPv5-D16 double-precision FPU): its own images (build/cortex-m/fw-mps2-an500) and libccd, the
# same host twin, the same bit-for-bit comparisons.
add_test(NAME cortex_m_qemu_an500
         COMMAND bash ${IBRRT_CM_DIR}/test.sh ${IBRRT_CM_TEST_ARGS} --board mps2-an500
                 --build ${PROJECT_SOURCE_DIR}/build/cortex-m)
set_tests_properties(cortex_m_qemu_an500 PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900
                     RESOURCE_LOCK ibrrt_cortex_m_build FIXTURES_SETUP ibrrt_cortex_m_results)

# cortex_m_docs: docs/cortex-m.md's measured tables are exactly what the two tests above printed
# (ports/cortex-m/docs.sh; --update rewrites them).
add_test(NAME cortex_m_docs
         COMMAND bash ${IBRRT_CM_DIR}/docs.sh --build ${PROJECT_SOURCE_DIR}/build/cortex-m)
set_tests_properties(cortex_m_docs PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60
                     FIXTURES_REQUIRED ibrrt_cortex_m_results)

# cortex_m_example: the port as a package. The example firmware project examples/plan-2d, built
# through add_subdirectory(ports/cortex-m) and through find_package(ibrrt_cortex_m) from the
# top-level project built with the port's toolchain file and installed, run under QEMU
# (ports/cortex-m/examples/test.sh).
add_test(NAME cortex_m_example
         COMMAND bash ${IBRRT_CM_DIR}/examples/test.sh --build ${PROJECT_SOURCE_DIR}/build/cortex-m)
set_tests_properties(cortex_m_example PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900
                     RESOURCE_LOCK ibrrt_cortex_m_build)

# cortex_m_wcet: the --wcet jobs (src/wcet.hpp) for 2,000 iterations of every planner on both
# scenes and of the empty loop, checking that each histogram's bins add up to the iterations
# and its percentiles are ordered. Its outputs go to their own directory, so it leaves those of
# the 10^6-iteration table (ports/cortex-m/wcet.sh, docs/wcet.md) alone. A few seconds once
# cortex_m_qemu has built the firmware in the same tree.
add_test(NAME cortex_m_wcet
         COMMAND bash ${IBRRT_CM_DIR}/wcet.sh --check --empty --iterations 2000
                 --build ${PROJECT_SOURCE_DIR}/build/cortex-m
                 --out ${PROJECT_SOURCE_DIR}/build/cortex-m/wcet-test --timeout 120)
set_tests_properties(cortex_m_wcet PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
                     RESOURCE_LOCK ibrrt_cortex_m_build)
