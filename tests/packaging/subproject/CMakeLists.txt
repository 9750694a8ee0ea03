# A consumer that builds ibrrt from source beside itself, as add_subdirectory and FetchContent
# do (tests/packaging/run.cmake, step add_subdirectory): ibrrt's tests, CLI and install are off
# by default for a subproject, and the consumer installs its own program only.
cmake_minimum_required(VERSION 3.25)
project(ibrrt_subproject_consumer LANGUAGES C CXX)
add_subdirectory(${IBRRT_SOURCE} ibrrt)
foreach(target ibrrt_cli test_planners)
  if(TARGET ${target})
    message(FATAL_ERROR "a subproject build made ${target}: tests and host tools must be off")
  endif()
endforeach()
add_executable(example_cxx ${README}/example.cpp)
target_link_libraries(example_cxx PRIVATE ibrrt::ibrrt)
target_compile_options(example_cxx PRIVATE -fno-exceptions -fno-rtti -Wall -Wextra -Werror)
add_executable(example_c ${README}/example.c)
target_link_libraries(example_c PRIVATE ibrrt::ibrrt)
set_target_properties(example_c PROPERTIES C_STANDARD 11 C_EXTENSIONS OFF)
install(TARGETS example_c DESTINATION bin)
