# The C API (lib/include/ibrrt/ibrrt.h), included by tests/CMakeLists.txt: its C test program,
# built as strict C11; the header alone as C99; tests/test_c_api.cpp (the glob) holds it against
# the C++ library.
add_executable(c_api_c11 ${CMAKE_CURRENT_SOURCE_DIR}/c_api/c_api_test.c)
target_link_libraries(c_api_c11 PRIVATE ibrrt m)
set_target_properties(c_api_c11 PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(c_api_c11 PRIVATE -Wall -Wextra -Werror -pedantic)
add_test(NAME c_api_c11 COMMAND c_api_c11)

foreach(std c99 c11 c17)
  add_test(NAME c_api_header_${std}
           COMMAND ${CMAKE_C_COMPILER} -std=${std} -Wall -Wextra -Werror -pedantic -fsyntax-only
                   -I${PROJECT_SOURCE_DIR}/lib/include ${CMAKE_CURRENT_SOURCE_DIR}/c_api/header_c99.c)
endforeach()
