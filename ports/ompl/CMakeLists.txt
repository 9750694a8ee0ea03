# ports/ompl — ibrrt side by side with OMPL (docs/ompl.md): OMPL's validity checker and motion
# validator backed by an ibrrt World, ibrrt's planners as ompl::base::Planner, and the
# ibrrt-vs-ompl measurement tool. Built only where OMPL is installed (Debian: libompl-dev);
# skipped with a message otherwise, so the rest of the build never needs it.
find_package(ompl QUIET)
if(NOT ompl_FOUND OR NOT OMPL_INCLUDE_DIR)
  message(STATUS "ports/ompl: OMPL not found, skipped (Debian: apt-get install libompl-dev)")
  return()
endif()
message(STATUS "ports/ompl: OMPL ${OMPL_VERSION}")

# OMPL's config also lists Boost libraries by their -dev symlinks, which libompl-dev does not
# install; libompl links them itself, so only the libraries that exist are kept.
set(IBRRT_OMPL_LIBRARIES)
foreach(lib IN LISTS OMPL_LIBRARIES)
  if(IS_ABSOLUTE "${lib}" AND EXISTS "${lib}")
    list(APPEND IBRRT_OMPL_LIBRARIES "${lib}")
  endif()
endforeach()
add_library(ibrrt_ompl_external INTERFACE)
# SYSTEM: OMPL's and Boost's headers warn under our flags, and their warnings are not ours. Only
# OMPL's own directory: /usr/include (also in OMPL_INCLUDE_DIRS) must never become -isystem.
target_include_directories(ibrrt_ompl_external SYSTEM INTERFACE ${OMPL_INCLUDE_DIR})
target_link_libraries(ibrrt_ompl_external INTERFACE ${IBRRT_OMPL_LIBRARIES})

# The port: adapter (World -> OMPL checks, problem) and ibrrt's planners as OMPL planners.
add_library(ibrrt_ompl STATIC src/adapter.cpp src/planners.cpp)
target_include_directories(ibrrt_ompl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ibrrt_ompl PUBLIC ibrrt ibrrt_ompl_external)
target_compile_options(ibrrt_ompl PRIVATE ${IBRRT_WARNINGS})

# ibrrt-vs-ompl: the measurements of docs/ompl.md (scripts/vs-ompl.sh runs it).
add_executable(ibrrt_vs_ompl tools/vs_ompl.cpp tools/runs.cpp tools/report.cpp
                             tools/alloc_counter.cpp)
set_target_properties(ibrrt_vs_ompl PROPERTIES OUTPUT_NAME ibrrt-vs-ompl)
target_link_libraries(ibrrt_vs_ompl PRIVATE ibrrt_ompl ibrrt::args ibrrt::scene ibrrt::report
                                            ibrrt::host_assert_sink)
target_compile_options(ibrrt_vs_ompl PRIVATE ${IBRRT_WARNINGS})
string(TOUPPER "${CMAKE_BUILD_TYPE}" IBRRT_OMPL_CONFIG)
target_compile_definitions(ibrrt_vs_ompl PRIVATE
  IBRRT_OMPL_VERSION="${OMPL_VERSION}"
  IBRRT_BUILD_DESCRIPTION="${CMAKE_BUILD_TYPE} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${IBRRT_OMPL_CONFIG}}")
