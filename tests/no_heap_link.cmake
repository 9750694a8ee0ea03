# No heap, shown at link level and with Eigen's own check (included from tests/CMakeLists.txt).
# docs/robustness.md says what each proof covers.

# 1. no_heap_link: a lib/-only planning loop (tests/no_heap_link/), -fno-exceptions -fno-rtti,
#    linked with every allocation function wrapped to a trap; it also counts shared libraries'
#    allocations while planning (must be 0).
add_library(no_heap_link_loop OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/no_heap_link/main.cpp)
target_link_libraries(no_heap_link_loop PRIVATE ibrrt)
target_compile_options(no_heap_link_loop PRIVATE ${IBRRT_WARNINGS} -fno-exceptions -fno-rtti
                       -ffp-contract=off)
add_library(no_heap_link_probe OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/no_heap_link/probe.cpp)
add_executable(no_heap_link $<TARGET_OBJECTS:no_heap_link_loop> $<TARGET_OBJECTS:no_heap_link_probe>
  ${CMAKE_CURRENT_SOURCE_DIR}/no_heap_link/traps.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/no_heap_link/interposer.cpp)
target_compile_options(no_heap_link PRIVATE ${IBRRT_WARNINGS} -fno-exceptions -fno-rtti)
target_link_libraries(no_heap_link PRIVATE ibrrt)
set(IBRRT_WRAPPED malloc calloc realloc free aligned_alloc posix_memalign memalign valloc
    _Znwm _Znam _ZnwmRKSt9nothrow_t _ZnamRKSt9nothrow_t _ZnwmSt11align_val_t
    _ZnamSt11align_val_t _ZnwmSt11align_val_tRKSt9nothrow_t _ZnamSt11align_val_tRKSt9nothrow_t
    _ZdlPv _ZdaPv _ZdlPvm _ZdaPvm _ZdlPvSt11align_val_t _ZdaPvSt11align_val_t
    _ZdlPvmSt11align_val_t _ZdaPvmSt11align_val_t)
list(TRANSFORM IBRRT_WRAPPED PREPEND "LINKER:--wrap=")
target_link_options(no_heap_link PRIVATE ${IBRRT_WRAPPED})
add_test(NAME no_heap_link COMMAND no_heap_link)
# The trap is live: a malloc call from the program's own objects kills it (in a child process).
add_test(NAME no_heap_link_trap_probe COMMAND no_heap_link --probe-trap)
# Sanitizer runtimes replace malloc themselves and allocate inside every instrumented call.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
  set_tests_properties(no_heap_link no_heap_link_trap_probe PROPERTIES DISABLED TRUE)
endif()

# 2. no_heap_link_symbols: libibrrt.a and the loop's objects refer to no allocation function,
#    exception or RTTI symbol at all (nm -u), on every path, executed or not.
add_test(NAME no_heap_link_symbols
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
                 "-DFILES=$<TARGET_FILE:ibrrt>;$<TARGET_OBJECTS:no_heap_link_loop>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/no_heap_link/check_symbols.cmake)
# The check is live: the probe's object, which calls malloc, fails it.
add_test(NAME no_heap_link_symbols_probe
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DFILES=$<TARGET_OBJECTS:no_heap_link_probe>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/no_heap_link/check_symbols.cmake)
set_tests_properties(no_heap_link_symbols_probe PROPERTIES WILL_FAIL TRUE)
# Instrumented code calls the sanitizer runtimes' allocators and unwinders.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
  set_tests_properties(no_heap_link_symbols PROPERTIES DISABLED TRUE)
endif()

# 3. test_eigen_no_malloc (tests/CMakeLists.txt makes the executable from the glob): linked
#    against a copy of the library compiled with IBRRT_EIGEN_NO_MALLOC, so the default build of
#    ibrrt stays as it is. The copy takes ibrrt's own sources, options and dependencies.
if(TARGET test_eigen_no_malloc)
  get_target_property(sources ibrrt SOURCES)
  get_target_property(source_dir ibrrt SOURCE_DIR)
  set(copy_sources "")
  foreach(src IN LISTS sources)
    if(IS_ABSOLUTE "${src}")
      list(APPEND copy_sources "${src}")
    else()
      list(APPEND copy_sources "${source_dir}/${src}")
    endif()
  endforeach()
  add_library(ibrrt_eigen_no_malloc STATIC ${copy_sources})
  foreach(prop COMPILE_OPTIONS COMPILE_DEFINITIONS INCLUDE_DIRECTORIES COMPILE_FEATURES
               INTERFACE_INCLUDE_DIRECTORIES INTERFACE_COMPILE_DEFINITIONS
               INTERFACE_COMPILE_FEATURES LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    get_target_property(value ibrrt ${prop})
    if(value)
      set_property(TARGET ibrrt_eigen_no_malloc PROPERTY ${prop} "${value}")
    endif()
  endforeach()
  target_compile_definitions(ibrrt_eigen_no_malloc PUBLIC IBRRT_EIGEN_NO_MALLOC)
  # Replaces the glob's ibrrt and the host assert sink (the test defines its own).
  set_property(TARGET test_eigen_no_malloc PROPERTY LINK_LIBRARIES
               ibrrt_eigen_no_malloc doctest::doctest)
endif()
