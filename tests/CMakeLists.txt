include(GoogleTest)

# One executable per test file; the file sits in the folder of the module it
# tests, and its tests carry that module as their CTest label (tests/dlm/text
# -> dlm_text), so `ctest -L maps` runs one module's. S2T_SOURCE_DIR lets tests
# find the bundled scenarios.
function(s2t_add_test file)
  get_filename_component(name ${file} NAME_WE)
  get_filename_component(dir ${file} DIRECTORY)
  file(RELATIVE_PATH label ${CMAKE_CURRENT_SOURCE_DIR} ${dir})
  string(REPLACE "/" "_" label "${label}")
  add_executable(${name} ${file})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${ARGN})
  target_compile_definitions(${name} PRIVATE S2T_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1" LABELS ${label})
  set_property(GLOBAL APPEND PROPERTY S2T_TESTS_${label} ${name})
endfunction()

foreach(module core geometry maps constraints render)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  foreach(t ${tests})
    s2t_add_test(${t} s2t::${module} s2t::maps nlohmann_json::nlohmann_json PkgConfig::CAIRO)
  endforeach()
endforeach()

# Modules that may be absent from a partial build. A test links the library of
# its folder (tests/dlm/text -> s2t::dlm_text) and no more: a test binary that
# links LibTorch spends ~0.8 s loading it, once per test case. The model tests
# also train tiny networks (tests/dlm/tiny_training.h), so they link the trainer.
set(extra_dlm_model s2t::dlm_training)
foreach(module dlm/text dlm/synthetic dlm/model dlm/training speech planning guidance)
  string(REPLACE "/" "_" target ${module})
  if(TARGET s2t_${target})
    file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
    list(FILTER tests EXCLUDE REGEX "spoken_plan_test")
    foreach(t ${tests})
      s2t_add_test(${t} s2t::${target} ${extra_${target}} nlohmann_json::nlohmann_json)
    endforeach()
  endif()
endforeach()
# The comparison models of issue 18 (dlm/training/baseline.h), label dlm_baselines: short
# training runs, so apart from the trainer's own tests.
if(TARGET s2t_dlm_training)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dlm/baselines/*_test.cpp)
  foreach(t ${tests})
    s2t_add_test(${t} s2t::dlm_training nlohmann_json::nlohmann_json)
  endforeach()
endif()
# The shipped speech language model is rebuilt from the generated training commands.
if(TARGET dlm-speech-lm AND TARGET dlm-dataset)
  add_test(NAME Speech.ShippedLanguageModelIsReproducible
    COMMAND ${CMAKE_COMMAND} -DBIN=${PROJECT_BINARY_DIR}/examples -DSOURCE=${PROJECT_SOURCE_DIR}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/speech_lm_check -P ${CMAKE_CURRENT_SOURCE_DIR}/speech/check_language_model.cmake)
  # Minutes, not seconds: dlm-speech-lm reads every word of the CMU dictionary with the standardizer.
  set_tests_properties(Speech.ShippedLanguageModelIsReproducible PROPERTIES TIMEOUT 1200)
endif()
if(TARGET dlm-plan AND TARGET s2t_speech)
  add_test(NAME Speech.PlanAudioJsonHasTheTypedKeysAndTheTranscript
    COMMAND ${CMAKE_COMMAND} -DBIN=${PROJECT_BINARY_DIR}/examples -DSOURCE=${PROJECT_SOURCE_DIR}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/plan_audio_check -P ${CMAKE_CURRENT_SOURCE_DIR}/speech/check_plan_audio_json.cmake)
  set_tests_properties(Speech.PlanAudioJsonHasTheTypedKeysAndTheTranscript PROPERTIES TIMEOUT 120)
endif()
# Speech into the planner: the one speech test that needs the DLM (and LibTorch).
if(TARGET s2t_speech AND TARGET s2t_planning)
  s2t_add_test(${CMAKE_CURRENT_SOURCE_DIR}/speech/spoken_plan_test.cpp s2t::speech s2t::planning)
endif()

# The exported CMake package: install to a scratch prefix, then build and run
# a consumer project against it.
add_test(NAME Package.FindPackageBuildsAConsumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_check
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package/check_package.cmake)
set_tests_properties(Package.FindPackageBuildsAConsumer PROPERTIES TIMEOUT 300)

# The module rules of docs/ARCHITECTURE.md, read off the include lines; the
# second test runs the same check on a fixture tree that breaks them, so the
# check is known to fail when it should.
add_test(NAME Architecture.IncludesFollowTheModuleRules
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_includes.cmake)
add_test(NAME Architecture.ABrokenRuleIsCaught
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/architecture/bad_tree -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_includes.cmake)
set_tests_properties(Architecture.ABrokenRuleIsCaught PROPERTIES
  PASS_REGULAR_EXPRESSION "2 include\\(s\\) break the module rules")

# The Python module's pytest suite (tests/python/), one CTest test per file so they run in
# parallel; each imports the module from the build tree and finds the CLI programs (which it
# compares with) and the build (which it installs) through the environment.
if(TARGET s2t_python)
  set(python_env PYTHONPATH=${PROJECT_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1 OPENBLAS_NUM_THREADS=1
    S2T_SOURCE_DIR=${PROJECT_SOURCE_DIR} S2T_BUILD_DIR=${PROJECT_BINARY_DIR})
  if(TARGET dlm-plan)  # the tests that compare with the CLI skip without it
    list(APPEND python_env S2T_BIN_DIR=${PROJECT_BINARY_DIR}/examples)
  endif()
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(t ${python_tests})
    get_filename_component(file ${t} NAME)
    # -p no:cacheprovider and no bytecode: a test run writes nothing into the source tree.
    add_test(NAME Python.pytest:tests/python/${file}
      COMMAND ${Python3_EXECUTABLE} -m pytest -v -p no:cacheprovider ${t})
    set_tests_properties(Python.pytest:tests/python/${file} PROPERTIES
      LABELS python TIMEOUT 300
      ENVIRONMENT "${python_env}")
  endforeach()
endif()

# The command-line programs on issue 16's bad inputs: a status and an exit code for each.
if(TARGET dlm-plan AND TARGET dlm-render AND TARGET dlm-map)
  add_test(NAME Examples.BadInputsGetAStatusNeverACrashOrAHang
    COMMAND ${CMAKE_COMMAND} -DBIN=${PROJECT_BINARY_DIR}/examples -DSOURCE=${PROJECT_SOURCE_DIR}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bad_inputs_check -P ${CMAKE_CURRENT_SOURCE_DIR}/planning/check_plan_bad_inputs.cmake)
  set_tests_properties(Examples.BadInputsGetAStatusNeverACrashOrAHang PROPERTIES TIMEOUT 600 LABELS examples)
endif()

# bench_planner --ompl-log: OMPL's benchmark logs hold what Planner Arena reads (and, where
# Debian's ompl-demos is installed, its ompl_benchmark_statistics reads them into a database);
# the second test runs the same check on broken logs, so the check is known to fail when it should.
if(TARGET bench_planner)
  find_program(S2T_OMPL_BENCHMARK_STATISTICS NAMES ompl_benchmark_statistics ompl_benchmark_statistics.py)
  add_test(NAME Benchmarks.OmplLogsHoldWhatPlannerArenaReads
    COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:bench_planner> -DSOURCE=${PROJECT_SOURCE_DIR}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/ompl_log_check -DSTATS=${S2T_OMPL_BENCHMARK_STATISTICS}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/check_ompl_log.cmake)
  add_test(NAME Benchmarks.ABrokenOmplLogIsCaught
    COMMAND ${CMAKE_COMMAND} -DLOGS=${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/bad_logs
      -P ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/check_ompl_log.cmake)
  set_tests_properties(Benchmarks.OmplLogsHoldWhatPlannerArenaReads PROPERTIES
    TIMEOUT 300 LABELS benchmarks ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
  set_tests_properties(Benchmarks.ABrokenOmplLogIsCaught PROPERTIES
    LABELS benchmarks PASS_REGULAR_EXPRESSION "2 of 2 OMPL log\\(s\\) fail")
endif()

# bench_planner --prior-baseline: a baseline's answer planned as the DLM planner's prior (issue 18).
if(TARGET bench_planner AND TARGET dlm-baseline)
  add_test(NAME Benchmarks.ABaselinesPriorIsPlannedAndABadFileRefused
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:bench_planner> -DBASELINE=$<TARGET_FILE:dlm-baseline>
      -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/prior_baseline_check
      -P ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/check_prior_baseline.cmake)
  set_tests_properties(Benchmarks.ABaselinesPriorIsPlannedAndABadFileRefused PROPERTIES
    TIMEOUT 300 LABELS benchmarks ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
endif()

# The sanitizer set (scripts/sanitize.sh): the modules whose tests run under
# ASan + UBSan in CI, and the target that builds just them, the fuzz targets
# and every program (the bad-input tests call them; the package test installs
# them). Left out, for CI's time: guidance
# (minute-long trials), dlm/synthetic and dlm/training (training runs), speech
# (PocketSphinx decoding); at ASan's ~3x they would double the set's time.
set(S2T_SANITIZE_LABELS core geometry maps constraints render dlm_text dlm_model planning examples package architecture fuzz)
string(REPLACE ";" "|" regex "${S2T_SANITIZE_LABELS}")
file(WRITE ${PROJECT_BINARY_DIR}/sanitize_labels.txt "^(${regex})$\n")
add_custom_target(sanitize_set)
foreach(label ${S2T_SANITIZE_LABELS})
  get_property(exes GLOBAL PROPERTY S2T_TESTS_${label})
  if(exes)
    add_dependencies(sanitize_set ${exes})
  endif()
endforeach()
get_property(tools GLOBAL PROPERTY S2T_TOOLS)
if(tools)
  add_dependencies(sanitize_set ${tools})
endif()
set_tests_properties(Package.FindPackageBuildsAConsumer PROPERTIES LABELS package)
set_tests_properties(Architecture.IncludesFollowTheModuleRules Architecture.ABrokenRuleIsCaught PROPERTIES
  LABELS architecture)
