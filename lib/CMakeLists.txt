# The core: no I/O, no clock, no platform. Built without exceptions and RTTI.
add_library(ibrrt
  src/status.cpp
  src/world.cpp
  src/occupancy_grid.cpp
  src/planner_base.cpp
  src/path_optimizer.cpp
  src/rrt_star.cpp
  src/b_rrt_star.cpp
  src/ib_rrt_star.cpp
  src/birrt.cpp
  src/c_api.cpp
)
add_library(ibrrt::ibrrt ALIAS ibrrt)
target_include_directories(ibrrt PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Eigen and libccd are system headers: their own warnings are not ours.
target_link_libraries(ibrrt PUBLIC Eigen3::Eigen PRIVATE ccd)
# (Imported targets' include directories are SYSTEM by default.)
set_target_properties(ibrrt PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(ibrrt PUBLIC cxx_std_20)
target_compile_options(ibrrt PRIVATE ${IBRRT_WARNINGS} -fno-exceptions -fno-rtti
  # Same seed, same tree: no fused multiply-add contraction, so every compiler rounds alike.
  -ffp-contract=off)
# Eigen's run-time allocation check, kept on in release builds (config.hpp routes eigen_assert to
# the assert sink); tests/test_eigen_no_malloc.cpp forbids allocation after init with it.
option(IBRRT_EIGEN_NO_MALLOC "Trap any Eigen heap allocation made while forbidden" OFF)
if(IBRRT_EIGEN_NO_MALLOC)
  target_compile_definitions(ibrrt PUBLIC IBRRT_EIGEN_NO_MALLOC)
endif()
