# ports/host: the `ibrrt` command-line tool and the host-side code it is made of (scene I/O,
# importers, world building, SVG, JSON). Exceptions, std::string and iostream are fine here.

file(GLOB IBRRT_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# The assert sink must override lib's weak default. From an archive member it would never be
# pulled in (status.cpp already defines the symbol weakly), so it is an object library whose
# objects every consumer of ibrrt_host links directly.
list(REMOVE_ITEM IBRRT_HOST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/assert_sink.cpp)

add_library(ibrrt_host_assert_sink OBJECT src/assert_sink.cpp)
target_compile_options(ibrrt_host_assert_sink PRIVATE ${IBRRT_WARNINGS})

add_library(ibrrt_host STATIC ${IBRRT_HOST_SOURCES})
target_include_directories(ibrrt_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ibrrt_host PUBLIC ibrrt)
target_sources(ibrrt_host INTERFACE $<TARGET_OBJECTS:ibrrt_host_assert_sink>)
target_compile_options(ibrrt_host PRIVATE ${IBRRT_WARNINGS} -ffp-contract=off)

add_executable(ibrrt_cli main.cpp)
set_target_properties(ibrrt_cli PROPERTIES OUTPUT_NAME ibrrt)
target_link_libraries(ibrrt_cli PRIVATE ibrrt_host)
target_compile_options(ibrrt_cli PRIVATE ${IBRRT_WARNINGS})
