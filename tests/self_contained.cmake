# A clone is whole: no test, script, preset, CMake file or source reads a path outside the
# repository. Run by ctest (test `self_contained`) as `cmake -DROOT=<source dir> -P` this file; it
# fails naming every file and line that refers to the project's hand-over folder beside the clone
# (the parent folder's `shared`) or climbs out of the source tree through PROJECT_SOURCE_DIR and
# a parent step. Documentation may cite where data came from, so docs/ and the data's own
# README are not scanned.
if(NOT ROOT)
  message(FATAL_ERROR "self_contained.cmake: pass -DROOT=<source dir>")
endif()
file(GLOB_RECURSE candidates LIST_DIRECTORIES false
     RELATIVE ${ROOT}
     ${ROOT}/CMakeLists.txt ${ROOT}/CMakePresets.json ${ROOT}/.ci/*
     ${ROOT}/cmake/* ${ROOT}/lib/* ${ROOT}/ports/* ${ROOT}/tests/* ${ROOT}/fuzz/*.cpp
     ${ROOT}/fuzz/*.hpp ${ROOT}/fuzz/*.cmake ${ROOT}/fuzz/*.sh ${ROOT}/scripts/*)
# The patterns are assembled from parts so that this file does not match itself.
set(dots "\\.\\.")
set(handover "${dots}/sha" "red")
string(CONCAT handover ${handover})
set(climb "PROJECT_SOURCE_DIR}/${dots}")
set(bad "")
foreach(rel IN LISTS candidates)
  if(rel MATCHES "^build/")
    continue()
  endif()
  file(STRINGS ${ROOT}/${rel} lines)
  set(n 0)
  foreach(line IN LISTS lines)
    math(EXPR n "${n} + 1")
    if(line MATCHES "${handover}" OR line MATCHES "${climb}")
      string(APPEND bad "${rel}:${n}: reads outside the repository: ${line}\n")
    endif()
  endforeach()
endforeach()
list(LENGTH candidates count)
if(bad)
  message(FATAL_ERROR "self_contained: ${bad}")
endif()
message(STATUS "self_contained: ${count} files read, none refers outside the repository")
