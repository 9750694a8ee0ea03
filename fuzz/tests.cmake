# fuzz/: the fuzz targets (included from tests/CMakeLists.txt, in the tests directory scope).
#
# Every build: each target is also built without a fuzzing engine as a replay driver
# (fuzz_replay_<target>: fuzz_<target>.cpp + replay_main.cpp), and ctest replays its corpus
# fuzz/corpus/<target>/ (test fuzz_replay_<target>), with g++ or clang; each input of
# fuzz/open-findings/<target>/ is a test that expects the failure (fuzz_open_<target>_<input>).
# The fuzz preset (clang, IBRRT_FUZZ=ON): also fuzz_<target>, the libFuzzer executables that
# fuzz/run.sh drives; everything is instrumented there, libccd included (scripts/fuzz-deps.sh).
option(IBRRT_FUZZ "Build the libFuzzer executables (clang; see the fuzz preset and fuzz/run.sh)" OFF)

set(IBRRT_FUZZ_DIR ${PROJECT_SOURCE_DIR}/fuzz)
set(IBRRT_FUZZ_TARGETS planner spatial_hash motion api)
if(TARGET ibrrt::scene AND TARGET ibrrt::import)
  list(APPEND IBRRT_FUZZ_TARGETS scene mbm)  # the scene parser and importers live in ports/host
endif()
set(IBRRT_FUZZ_USES_scene ibrrt::scene)
set(IBRRT_FUZZ_USES_mbm ibrrt::import)
if(IBRRT_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "IBRRT_FUZZ needs clang (libFuzzer): use the fuzz preset")
endif()

foreach(target IN LISTS IBRRT_FUZZ_TARGETS)
  set(kinds replay)
  if(IBRRT_FUZZ)
    list(APPEND kinds engine)
  endif()
  foreach(kind IN LISTS kinds)
    if(kind STREQUAL "replay")
      set(exe fuzz_replay_${target})
      add_executable(${exe} ${IBRRT_FUZZ_DIR}/fuzz_${target}.cpp ${IBRRT_FUZZ_DIR}/replay_main.cpp)
    else()
      set(exe fuzz_${target})
      add_executable(${exe} ${IBRRT_FUZZ_DIR}/fuzz_${target}.cpp)
      target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
    endif()
    # tests/ for support/ (the twin and other test support, shared with the unit tests).
    target_include_directories(${exe} PRIVATE ${IBRRT_FUZZ_DIR} ${PROJECT_SOURCE_DIR}/tests)
    target_link_libraries(${exe} PRIVATE ibrrt ${IBRRT_FUZZ_USES_${target}})
    # The host port's assert sink prints the failed assertion (lib's weak default only traps).
    if(TARGET ibrrt::host_assert_sink)
      target_link_libraries(${exe} PRIVATE ibrrt::host_assert_sink)
    endif()
    target_compile_options(${exe} PRIVATE ${IBRRT_WARNINGS} -ffp-contract=off)
  endforeach()
  add_test(NAME fuzz_replay_${target}
           COMMAND fuzz_replay_${target} ${IBRRT_FUZZ_DIR}/corpus/${target})
  set_tests_properties(fuzz_replay_${target} PROPERTIES TIMEOUT 600 LABELS fuzz)
  # Open findings (fuzz/open-findings/<target>/, reported and not fixed): one test per input that
  # expects its own failure: INPUT.expect holds text that the failure prints (a FUZZ_CHECK's
  # condition, a sanitizer's report line), and the test passes only if the input fails and
  # prints it (replay_main.cpp --expect). So a fix shows up as this test failing (then move the
  # input to the corpus), and so does a different failure on the same input.
  file(GLOB open_inputs CONFIGURE_DEPENDS ${IBRRT_FUZZ_DIR}/open-findings/${target}/*)
  list(FILTER open_inputs EXCLUDE REGEX "\\.expect$")
  foreach(input IN LISTS open_inputs)
    get_filename_component(name ${input} NAME)
    if(NOT EXISTS ${input}.expect)
      message(FATAL_ERROR "${input}: an open finding needs ${name}.expect (the text its failure prints)")
    endif()
    file(READ ${input}.expect expected)
    string(STRIP "${expected}" expected)
    add_test(NAME fuzz_open_${target}_${name}
             COMMAND fuzz_replay_${target} --expect "${expected}" ${input})
    set_tests_properties(fuzz_open_${target}_${name} PROPERTIES LABELS fuzz)
  endforeach()
endforeach()
