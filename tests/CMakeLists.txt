# One doctest executable per tests/test_*.cpp (so a test may replace global operator new).
add_library(ibrrt_doctest_main OBJECT doctest_main.cpp)
target_link_libraries(ibrrt_doctest_main PUBLIC doctest::doctest)

# The host rooms (ports/host/README.md) a test uses beyond lib/; a test not named uses lib/ only.
set(uses_test_bench ibrrt::report)
set(uses_test_cli ibrrt::report)
set(uses_test_environments ibrrt::optimum)
set(uses_test_generate ibrrt::generate)
set(uses_test_mbm ibrrt::import nlohmann_json::nlohmann_json)  # support/cli.hpp reads JSON
set(uses_test_movingai ibrrt::commands)
set(uses_test_occupancy_grid ibrrt::import)
set(uses_test_optimum_3d ibrrt::optimum)
set(uses_test_path_opt_3d ibrrt::scene)
set(uses_test_regression_scenes ibrrt::generate)
set(uses_test_scene ibrrt::scene)
set(uses_test_svg ibrrt::report)
set(uses_test_visibility_graph ibrrt::optimum)

file(GLOB IBRRT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src IN LISTS IBRRT_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  set(absent "")
  foreach(room IN LISTS uses_${name})
    if(NOT TARGET ${room})
      set(absent ${room})
    endif()
  endforeach()
  if(absent)  # IBRRT_BUILD_HOST=OFF: the tests of the host rooms are not built
    continue()
  endif()
  add_executable(${name} ${src} $<TARGET_OBJECTS:ibrrt_doctest_main>)
  target_link_libraries(${name} PRIVATE ibrrt doctest::doctest ${uses_${name}})
  # Failed asserts print `FILE:LINE: assertion failed: EXPR` (lib's weak default only traps).
  if(TARGET ibrrt::host_assert_sink)
    target_link_libraries(${name} PRIVATE ibrrt::host_assert_sink)
  endif()
  target_compile_options(${name} PRIVATE ${IBRRT_WARNINGS} -ffp-contract=off)
  target_compile_definitions(${name} PRIVATE
    IBRRT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    IBRRT_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    $<$<TARGET_EXISTS:ibrrt_cli>:IBRRT_CLI="$<TARGET_FILE:ibrrt_cli>">)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 900)
endforeach()

# Benchmarks: built with the tests so they keep compiling, never run by ctest (they measure and
# check nothing; docs/design.md says how to run them).
add_executable(bench_motion_free bench_motion_free.cpp)
target_link_libraries(bench_motion_free PRIVATE ibrrt)
target_compile_options(bench_motion_free PRIVATE ${IBRRT_WARNINGS} -ffp-contract=off)
if(TARGET ibrrt::optimum)  # (the host rooms: the exact optimum and the scene reader)
  add_executable(bench_path_route bench_path_route.cpp)
  target_link_libraries(bench_path_route PRIVATE ibrrt ibrrt::optimum)
  if(TARGET ibrrt::host_assert_sink)
    target_link_libraries(bench_path_route PRIVATE ibrrt::host_assert_sink)
  endif()
  target_compile_options(bench_path_route PRIVATE ${IBRRT_WARNINGS} -ffp-contract=off)
endif()

# Ports that add their own tests (each file is owned by its port).
include(${PROJECT_SOURCE_DIR}/ports/cortex-m/tests.cmake OPTIONAL)
include(${PROJECT_SOURCE_DIR}/ports/host/tests.cmake OPTIONAL)
include(${PROJECT_SOURCE_DIR}/ports/ompl/tests.cmake OPTIONAL)
include(${PROJECT_SOURCE_DIR}/fuzz/tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/no_heap_link.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/misuse.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/c_api.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/packaging.cmake)

# A clone is whole: nothing the build, the tests or the scripts read lives outside the repository.
add_test(NAME self_contained
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/self_contained.cmake)
