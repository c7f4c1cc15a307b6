# The shipped domain language model and dictionary are what scripts/build_speech_lm.sh builds:
# the training commands of `dlm-dataset generate --seed 1`, through dlm-speech-lm. Run as
#   cmake -DBIN=<build>/examples -DSOURCE=<source tree> -DWORK=<scratch> -P check_language_model.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${BIN}/dlm-dataset generate --seed 1 --out ${WORK}/data --quiet
  RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "dlm-dataset generate failed (${rc})")
endif()
execute_process(COMMAND ${BIN}/dlm-dataset commands ${WORK}/data/train.s2td --out ${WORK}/train_commands.tsv
  RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "dlm-dataset commands failed (${rc})")
endif()
execute_process(COMMAND ${BIN}/dlm-speech-lm --commands ${WORK}/train_commands.tsv --out ${WORK}/speech
  --corpus ${WORK}/corpus.txt RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "dlm-speech-lm failed (${rc})")
endif()
foreach(f commands.lm commands.dic)
  file(MD5 ${WORK}/speech/${f} built)
  file(MD5 ${SOURCE}/models/speech/${f} shipped)
  if(NOT built STREQUAL shipped)
    message(FATAL_ERROR "models/speech/${f} (md5 ${shipped}) is not what scripts/build_speech_lm.sh builds "
      "(md5 ${built}): rebuild it and commit")
  endif()
endforeach()
message(STATUS "models/speech/commands.lm and commands.dic are reproducible")
