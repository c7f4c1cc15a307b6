# fuzz/: libFuzzer targets, one per reader of bytes from outside (a person's
# text, a scenario file, a map file, a model file, a batch). Built only with
# S2T_BUILD_FUZZERS=ON in the sanitized clang build; scripts/fuzz.sh builds and
# runs them from the seed corpora of fuzz/corpus/.
# s2t_add_fuzzer(name libs...): fuzz_<name> from fuzz_<name>.cpp. Every input
# once found to break it sits in regressions/<name>/; CTest replays them (a
# libFuzzer binary given files runs each once and fails on a finding).
function(s2t_add_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
  if(inputs AND S2T_BUILD_TESTS)
    add_test(NAME Fuzz.${name}.RegressionsStayFixed COMMAND fuzz_${name} -timeout=20 ${inputs})
    set_tests_properties(Fuzz.${name}.RegressionsStayFixed PROPERTIES LABELS fuzz)
  endif()
  if(TARGET sanitize_set)
    add_dependencies(sanitize_set fuzz_${name})
  endif()
endfunction()

s2t_add_fuzzer(standardizer s2t::dlm_text)
s2t_add_fuzzer(scenario s2t::maps)
s2t_add_fuzzer(octomap s2t::maps)
if(TARGET s2t_dlm_model)
  s2t_add_fuzzer(model_file s2t::dlm_model)
endif()
if(TARGET s2t_planning)
  s2t_add_fuzzer(batch s2t::planning s2t::dlm_text nlohmann_json::nlohmann_json)
endif()
