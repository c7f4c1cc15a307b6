# dlm-plan and dlm-render on the bad inputs of issue 16: each answered with a status and an
# exit code, never a crash (a signal), a hang (CTest's timeout) or a silent exit 0. Run as
#   cmake -DBIN=<build>/examples -DSOURCE=<source tree> -DWORK=<scratch> -P check_plan_bad_inputs.cmake
file(MAKE_DIRECTORY ${WORK})
set(model --model ${SOURCE}/models/dlm.model)
set(scenario ${SOURCE}/scenarios/single_target_one_obstacle.json)

# expect(<exit code> <regex the output must match> <command...>)
function(expect code pattern)
  execute_process(COMMAND ${ARGN} OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc TIMEOUT 120)
  if(NOT "${rc}" STREQUAL "${code}" OR NOT "${out}${err}" MATCHES "${pattern}")
    message(FATAL_ERROR "${ARGN}\n  exit ${rc} (expected ${code}), output:\n${out}${err}\n  expected to match: ${pattern}")
  endif()
  message(STATUS "ok: exit ${rc}: ${ARGN}")
endfunction()

# Endless streams are refused after the limit, not read until memory runs out.
expect(1 "bad map" ${BIN}/dlm-plan --command "move forward" --map /dev/zero --json - ${model})
expect(1 "bad map" ${BIN}/dlm-plan --command "move forward" --scenario /dev/zero --json - ${model})
expect(1 "bad model" ${BIN}/dlm-plan --command "move forward" --model /dev/zero --json -)
expect(1 "no end" ${BIN}/dlm-plan --batch /dev/zero --json - ${model})

# A .bt whose header says a resolution octomap cannot slice: bad map, in dlm-plan and dlm-render.
execute_process(COMMAND ${BIN}/dlm-map --scenario ${scenario} --out ${WORK}/map.bt RESULT_VARIABLE rc)
foreach(res 1e-05 1e-07 1e-09 1e300)
  # The header is text; sed rewrites its "res" line and leaves the tree's bytes as they are.
  execute_process(COMMAND env LC_ALL=C sed "s/^res .*$/res ${res}/" ${WORK}/map.bt OUTPUT_FILE ${WORK}/res_${res}.bt)
  expect(1 "bad map" ${BIN}/dlm-plan --command "move forward" --map ${WORK}/res_${res}.bt --json - ${model})
  expect(1 "res" ${BIN}/dlm-render --map ${WORK}/res_${res}.bt --out ${WORK}/res.png)
endforeach()

# With no map, a far start is a bad request naming the start.
expect(1 "start: .*farther than" ${BIN}/dlm-plan --command "move forward" --start 1e4,0,0 --json - ${model})
# A NaN timeout is a usage error.
expect(2 "finite" ${BIN}/dlm-plan --command "move forward" --timeout nan ${model})

# A batch: every line answered in order, the non-UTF-8 one too.
file(WRITE ${WORK}/batch.txt "move forward two meters\n")
execute_process(COMMAND printf "turn \\377\\376 left\\n" OUTPUT_VARIABLE bad_line)
file(APPEND ${WORK}/batch.txt "${bad_line}move forward 999999 meters\nturn right\n")
execute_process(COMMAND ${BIN}/dlm-plan --batch ${WORK}/batch.txt --json - ${model}
  OUTPUT_VARIABLE out RESULT_VARIABLE rc TIMEOUT 120)
string(REGEX MATCHALL "[^\n]+" lines "${out}")
list(LENGTH lines n)
if(NOT rc EQUAL 0 OR NOT n EQUAL 4)
  message(FATAL_ERROR "a batch of 4 lines gave exit ${rc} and ${n} answers:\n${out}")
endif()
list(GET lines 1 second)
list(GET lines 2 third)
list(GET lines 3 fourth)
string(JSON warnings GET "${second}" warnings)
string(JSON status3 GET "${third}" status)
string(JSON command4 GET "${fourth}" command)
if(NOT warnings MATCHES "UTF-8" OR NOT status3 STREQUAL "bad request" OR NOT command4 STREQUAL "turn right")
  message(FATAL_ERROR "batch answers out of order or unexplained:\n${out}")
endif()
string(JSON map_ms ERROR_VARIABLE no_map GET "${second}" timing_ms map)
message(STATUS "ok: a batch of 4 lines gave 4 answers")

# A directory as the batch, and an answer that cannot be written: exit 1, said.
expect(1 "directory" ${BIN}/dlm-plan --batch ${WORK} --json - ${model})
expect(1 "cannot write" ${BIN}/dlm-plan --command "move forward" --json /dev/full ${model})
expect(1 "cannot write" ${BIN}/dlm-plan --batch ${WORK}/batch.txt --json /dev/full ${model})
# With a map, the map's building time is reported apart from the plan's.
expect(0 "\"map\":" ${BIN}/dlm-plan --command "move forward" --scenario ${scenario} --json - ${model})
