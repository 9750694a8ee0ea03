# ports/host test wiring (included from tests/CMakeLists.txt): test_cli runs the built tool.
if(TARGET test_cli AND TARGET ibrrt_cli)
  add_dependencies(test_cli ibrrt_cli)
endif()
