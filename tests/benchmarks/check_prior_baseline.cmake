# bench_planner --prior-baseline (issue 18, point 4): the rule parser's file, made here by
# dlm-baseline (no training), is planned as the DLM planner's prior on one scenario, and its row
# holds a success; a file that is not a baseline is refused with exit code 1 and its name. Run as
#   cmake -DBENCH=<bench_planner> -DBASELINE=<dlm-baseline> -DSOURCE=<source tree> -DWORK=<scratch>
#         -P check_prior_baseline.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${BASELINE} train --kind rule --out ${WORK}/rule.baseline RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "dlm-baseline train --kind rule failed (${rc})")
endif()
execute_process(
  COMMAND ${BENCH} --runs 1 --scenario single_target_clear --model ${SOURCE}/models/dlm.model
    --prior-baseline ${WORK}/rule.baseline
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "bench_planner --prior-baseline failed (${rc}):\n${out}\n${err}")
endif()
if(NOT out MATCHES "\\| single_target_clear \\| DLM planner, rule prior \\| [1-9][0-9]*/[0-9]+ \\|")
  message(FATAL_ERROR "no successful 'DLM planner, rule prior' row in:\n${out}")
endif()
file(WRITE ${WORK}/not.baseline "not a baseline")
execute_process(COMMAND ${BENCH} --runs 1 --scenario single_target_clear --model ${SOURCE}/models/dlm.model
    --prior-baseline ${WORK}/not.baseline
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "not.baseline")
  message(FATAL_ERROR "a file that is not a baseline: exit ${rc}, '${err}' (want 1 and the file's name)")
endif()
message(STATUS "the rule baseline's prior was planned, and a bad file refused")
