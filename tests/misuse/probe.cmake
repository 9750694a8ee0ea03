# ctest misuse_nodiscard: tests/misuse/nodiscard_probe.cpp compiles with every result used and
# fails to compile for each way of dropping one (so the test cannot pass on a compiler that
# ignores [[nodiscard]]: the PROBE=0 run must succeed and each other run must fail on that
# diagnostic).
#   cmake -DCXX=g++ "-DFLAGS=-std=c++20;-I...;..." -DSOURCE=... -DPROBES=1;2;3 -P probe.cmake
function(compile out_rc out_text probe)
  execute_process(COMMAND ${CXX} ${FLAGS} -DPROBE=${probe} -fsyntax-only ${SOURCE}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  set(${out_rc} ${rc} PARENT_SCOPE)
  set(${out_text} "${o}${e}" PARENT_SCOPE)
endfunction()

compile(rc text 0)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "PROBE=0 (every result used) does not compile:\n${text}")
endif()
foreach(probe IN LISTS PROBES)
  compile(rc text ${probe})
  if(rc EQUAL 0)
    message(FATAL_ERROR "PROBE=${probe} compiled: a dropped result went unreported")
  endif()
  if(NOT text MATCHES "ignoring return value|unused-result|float-conversion|loses floating-point")
    message(FATAL_ERROR "PROBE=${probe} failed for another reason:\n${text}")
  endif()
  message(STATUS "PROBE=${probe}: refused, as it should be")
endforeach()
