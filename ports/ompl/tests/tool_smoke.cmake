# ibrrt-vs-ompl end to end in a few seconds (run by ctest as test_ompl_tool): one seed, tiny
# budgets, every output. Fails unless the tool exits 0 and writes the Markdown, the plot and an
# ompl::tools::Benchmark log naming ibrrt's planners.
file(MAKE_DIRECTORY ${OUT})
execute_process(
  COMMAND ${TOOL} --scenes builtin:cluttered-a --seeds 1 --planners ib-rrt-star,birrt,RRTConnect,RRTConnect+simplify,APS
          --ibrrt-time-s 0.2 --ompl-time-s 0.2 --first-time-s 5 --nodes 200000 --quiet
          --markdown ${OUT}/ompl.md --img-dir ${OUT} --json ${OUT}/runs.json
          --benchmark-log ${OUT}/benchmark.log --benchmark-time-s 0.1 --benchmark-runs 1
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ibrrt-vs-ompl exited with ${rc}\n${out}\n${err}")
endif()
foreach(f ompl.md ompl-cluttered-a.svg runs.json benchmark.log)
  if(NOT EXISTS ${OUT}/${f})
    message(FATAL_ERROR "ibrrt-vs-ompl did not write ${f}")
  endif()
endforeach()
file(READ ${OUT}/benchmark.log log)
if(NOT log MATCHES "geometric_ibrrt_IBRRTstar")
  message(FATAL_ERROR "the Benchmark log does not name ibrrt's planners")
endif()
file(READ ${OUT}/ompl.md md)
if(NOT md MATCHES "ibrrt IB-RRT\\*")
  message(FATAL_ERROR "the Markdown has no row for ibrrt's IB-RRT*")
endif()
