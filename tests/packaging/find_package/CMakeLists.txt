# A consumer of the installed package (tests/packaging/run.cmake, step find_package): the
# README's C++ and C examples, C++ built as a controller team would (no exceptions, no RTTI,
# every warning an error).
cmake_minimum_required(VERSION 3.25)
project(ibrrt_find_package_consumer LANGUAGES C CXX)
find_package(ibrrt 0.1 REQUIRED)
add_executable(example_cxx ${README}/example.cpp)
target_link_libraries(example_cxx PRIVATE ibrrt::ibrrt)
target_compile_features(example_cxx PRIVATE cxx_std_20)
target_compile_options(example_cxx PRIVATE -fno-exceptions -fno-rtti -Wall -Wextra -Wpedantic
                       -Wconversion -Wsign-conversion -Werror)
add_executable(example_c ${README}/example.c)
target_link_libraries(example_c PRIVATE ibrrt::ibrrt)
set_target_properties(example_c PROPERTIES C_STANDARD 11 C_EXTENSIONS OFF)
target_compile_options(example_c PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Werror)
