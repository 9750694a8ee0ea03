cmake_minimum_required(VERSION 3.25)
# No heap, statically: none of FILES (object files and archives: libibrrt.a and the planning
# loop's objects) refers to an allocation function, to exceptions or to RTTI, on any code path,
# executed or not. Run as a ctest test: cmake -DNM=... -DFILES=a;b -P check_symbols.cmake
set(forbidden
  malloc calloc realloc free aligned_alloc posix_memalign memalign valloc reallocarray strdup
  _Znwm _Znam _ZnwmRKSt9nothrow_t _ZnamRKSt9nothrow_t _ZnwmSt11align_val_t
  _ZnamSt11align_val_t _ZdlPv _ZdaPv _ZdlPvm _ZdaPvm _ZdlPvSt11align_val_t
  _ZdaPvSt11align_val_t _ZdlPvmSt11align_val_t _ZdaPvmSt11align_val_t
  __cxa_allocate_exception __cxa_throw __cxa_begin_catch __cxa_rethrow __gxx_personality_v0
  __dynamic_cast _Unwind_Resume)
set(bad "")
foreach(file IN LISTS FILES)
  execute_process(COMMAND ${NM} -u ${file} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${NM} -u ${file} failed (${rc})")
  endif()
  string(REGEX MATCHALL "U [^\n]+" undefined "${out}")
  foreach(u IN LISTS undefined)
    string(SUBSTRING "${u}" 2 -1 sym)
    # Typeinfo objects (_ZTI...) are RTTI; the rest by name.
    if(sym IN_LIST forbidden OR sym MATCHES "^_ZTI")
      list(APPEND bad "${file}: ${sym}")
    endif()
  endforeach()
  list(LENGTH undefined n)
  message(STATUS "${file}: ${n} undefined symbols checked")
endforeach()
if(bad)
  list(JOIN bad "\n  " text)
  message(FATAL_ERROR "references to allocation, exceptions or RTTI:\n  ${text}")
endif()
message(STATUS "no allocation, exception or RTTI reference in ${FILES}")
