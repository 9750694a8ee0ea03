# ctest misuse_abi_scalar: the scalar is part of the ABI (lib/include/ibrrt/config.hpp).
#   cmake -DNM=nm -DFLOAT_OBJ=... -DDOUBLE_OBJ=... -DLIB=libibrrt.a -P abi_check.cmake
# FLOAT_OBJ and DOUBLE_OBJ are tests/misuse/abi_probe.cpp built with IBRRT_SCALAR float and
# double; LIB is the library (built with float).
function(symbols out file)
  execute_process(COMMAND ${NM} -C ${ARGN} ${file} OUTPUT_VARIABLE text RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${NM} ${ARGN} ${file} failed (${rc})")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

symbols(float_needs ${FLOAT_OBJ} -u)
symbols(double_needs ${DOUBLE_OBJ} -u)
symbols(lib_defines ${LIB} --defined-only)

set(float_sym "ibrrt::scalar_float::World<2>::finalize()")
set(double_sym "ibrrt::scalar_double::World<2>::finalize()")
set(float_step "ibrrt::scalar_float::IbRrtStar<2>::step()")
set(double_step "ibrrt::scalar_double::IbRrtStar<2>::step()")
foreach(pair "float_needs;${float_sym}" "double_needs;${double_sym}" "float_needs;${float_step}"
        "double_needs;${double_step}" "lib_defines;${float_sym}" "lib_defines;${float_step}")
  list(GET pair 0 var)
  list(GET pair 1 sym)
  string(FIND "${${var}}" "${sym}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${var}: no ${sym}:\n${${var}}")
  endif()
endforeach()
# The library built with float does not define what the double file needs: the link fails.
foreach(sym ${double_sym} ${double_step})
  string(FIND "${lib_defines}" "${sym}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "the float library defines ${sym}: a double file would link to it")
  endif()
endforeach()
message(STATUS "float file needs ${float_sym} (defined by the library); double file needs "
               "${double_sym} (not defined: no silent link)")
