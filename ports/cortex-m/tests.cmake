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
