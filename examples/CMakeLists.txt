# The command-line programs. Each is a thin shell over the modules: argument
# parsing (CLI11), clear errors, exit codes; no algorithm lives here.
function(s2t_add_tool name file)
  add_executable(${name} ${file})
  target_link_libraries(${name} PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json ${ARGN})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

s2t_add_tool(dlm-map dlm_map.cpp s2t::maps)
s2t_add_tool(dlm-render dlm_render.cpp s2t::render s2t::maps)
s2t_add_tool(dlm-vocab-report dlm_vocab_report.cpp s2t::dlm_text)
s2t_add_tool(dlm-speech-lm dlm_speech_lm.cpp s2t::dlm_text s2t::speech)
s2t_add_tool(dlm-transcribe dlm_transcribe.cpp s2t::speech)
if(TARGET s2t_dlm_training)
  # The dataset, training and evaluation programs (speech sets included) are the only ones that
  # link dlm/training.
  s2t_add_tool(dlm-dataset dlm_dataset.cpp s2t::dlm_training)
  s2t_add_tool(dlm-train dlm_train.cpp s2t::dlm_training)
  s2t_add_tool(dlm-eval dlm_eval.cpp s2t::dlm_training)
  s2t_add_tool(dlm-plan dlm_plan.cpp s2t::planning s2t::render s2t::speech)
  s2t_add_tool(dlm-consistency dlm_consistency.cpp s2t::dlm_training s2t::render)
  s2t_add_tool(dlm-speech-set dlm_speech_set.cpp s2t::dlm_training s2t::speech)
  s2t_add_tool(dlm-speech-eval dlm_speech_eval.cpp s2t::dlm_training s2t::speech)
  if(TARGET s2t_guidance)
    s2t_add_tool(dlm-scenario dlm_scenario.cpp s2t::guidance)
    s2t_add_tool(dlm-guide dlm_guide.cpp s2t::guidance s2t::speech)
  endif()
endif()
