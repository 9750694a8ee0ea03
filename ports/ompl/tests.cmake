# ports/ompl test wiring (included from tests/CMakeLists.txt, in its scope). Only where OMPL was
# found: ports/ompl/CMakeLists.txt defines ibrrt_ompl then, and nothing here exists otherwise.
if(TARGET ibrrt_ompl AND TARGET ibrrt::scene AND TARGET ibrrt_doctest_main)
  add_executable(test_ompl_port ${PROJECT_SOURCE_DIR}/ports/ompl/tests/test_ompl_port.cpp
                                $<TARGET_OBJECTS:ibrrt_doctest_main>)
  target_link_libraries(test_ompl_port PRIVATE ibrrt_ompl ibrrt::scene ibrrt::host_assert_sink
                                               doctest::doctest)
  target_compile_options(test_ompl_port PRIVATE ${IBRRT_WARNINGS})
  target_compile_definitions(test_ompl_port PRIVATE
    IBRRT_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  add_test(NAME test_ompl_port COMMAND test_ompl_port)
  set_tests_properties(test_ompl_port PROPERTIES TIMEOUT 300)

  # The tool end to end, briefly: tables, a plot and an ompl::tools::Benchmark log.
  if(TARGET ibrrt_vs_ompl)
    add_test(NAME test_ompl_tool
             COMMAND ${CMAKE_COMMAND}
               -DTOOL=$<TARGET_FILE:ibrrt_vs_ompl> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/ompl_tool
               -P ${PROJECT_SOURCE_DIR}/ports/ompl/tests/tool_smoke.cmake)
    set_tests_properties(test_ompl_tool PROPERTIES TIMEOUT 300)
  endif()
endif()
