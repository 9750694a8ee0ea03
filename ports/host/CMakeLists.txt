# ports/host: the `ibrrt` command-line tool and the host-side code it is made of, in rooms (one
# folder and one static library each; README.md has the map). Exceptions, std::string and
# iostream are fine here, never in lib/. A room uses only the rooms listed after its USES, so
# the direction of use is
#
#   cli -> args, report, generate, import -> optimum -> scene -> lib
#
# (report and import also use scene directly; args uses only lib). Headers are included by room
# path from this folder, e.g. #include "scene/scene.hpp". A new .cpp in a room joins its library
# without a CMake edit.
set(IBRRT_HOST_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# JSON: Debian's nlohmann-json3-dev (header-only), for the host tools only. GLOBAL: the tests and
# the other ports' host tools, in other directories, read the reports too.
find_package(nlohmann_json 3.10 REQUIRED GLOBAL)

# ibrrt_host_room(NAME [DIR folder] [EXCLUDE files...] USES targets...): the static library
# ibrrt_NAME (alias ibrrt::NAME) of the room's *.cpp (the folder NAME unless DIR says otherwise).
function(ibrrt_host_room name)
  cmake_parse_arguments(ROOM "" "DIR" "USES;EXCLUDE" ${ARGN})
  if(NOT ROOM_DIR)
    set(ROOM_DIR ${name})
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${IBRRT_HOST_DIR}/${ROOM_DIR}/*.cpp)
  foreach(file IN LISTS ROOM_EXCLUDE)
    list(REMOVE_ITEM sources ${IBRRT_HOST_DIR}/${ROOM_DIR}/${file})
  endforeach()
  add_library(ibrrt_${name} STATIC ${sources})
  add_library(ibrrt::${name} ALIAS ibrrt_${name})
  target_include_directories(ibrrt_${name} PUBLIC ${IBRRT_HOST_DIR})
  target_link_libraries(ibrrt_${name} PUBLIC ${ROOM_USES})
  target_compile_options(ibrrt_${name} PRIVATE ${IBRRT_WARNINGS} -ffp-contract=off)
endfunction()

ibrrt_host_room(scene USES ibrrt)                                  # format, built-ins, worlds
ibrrt_host_room(optimum USES ibrrt::scene)                         # exact optimum solvers
ibrrt_host_room(import USES ibrrt::scene ibrrt::optimum)           # MovingAI, OMPL, MBM
ibrrt_host_room(generate USES ibrrt::scene ibrrt::optimum)         # scene families from a seed
ibrrt_host_room(report USES ibrrt::scene nlohmann_json::nlohmann_json)  # bench, SVG, JSON
# args/ is header-only (reading a command line): an interface library. suite.hpp reads lib's
# node limits (ibrrt/params.hpp).
add_library(ibrrt_args INTERFACE)
add_library(ibrrt::args ALIAS ibrrt_args)
target_include_directories(ibrrt_args INTERFACE ${IBRRT_HOST_DIR})
target_link_libraries(ibrrt_args INTERFACE ibrrt)

ibrrt_host_room(commands DIR cli EXCLUDE main.cpp                  # one file per command
                USES ibrrt::args ibrrt::report ibrrt::generate ibrrt::import ibrrt::optimum ibrrt::scene)

# lib's programmer-error reports printed where a user sees them (`FILE:LINE: assertion failed:
# EXPR`, then abort). It must override lib's weak default, which an archive member never does
# (status.cpp already defines the symbol weakly), so it is an object library: every executable
# that wants it links ibrrt::host_assert_sink directly (the CLI, the tests, the fuzzers, the
# other ports' host tools).
add_library(ibrrt_host_assert_sink OBJECT assert_sink.cpp)
add_library(ibrrt::host_assert_sink ALIAS ibrrt_host_assert_sink)
target_compile_options(ibrrt_host_assert_sink PRIVATE ${IBRRT_WARNINGS})

# The `ibrrt` executable: cli/main.cpp, the table of commands.
add_executable(ibrrt_cli cli/main.cpp)
set_target_properties(ibrrt_cli PROPERTIES OUTPUT_NAME ibrrt)
target_link_libraries(ibrrt_cli PRIVATE ibrrt::commands ibrrt::host_assert_sink)
target_compile_options(ibrrt_cli PRIVATE ${IBRRT_WARNINGS})
