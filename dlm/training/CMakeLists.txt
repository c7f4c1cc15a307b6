# dlm/training: the trainer and the paper's evaluation. Uses every dlm library;
# only the training, evaluation and dataset programs (and tests) link it.
add_library(s2t_dlm_training
  src/trainer.cpp
  src/training_config.cpp
  src/training_examples.cpp
  src/word_corruption.cpp
  src/evaluation.cpp
  src/command_set.cpp
  src/baseline.cpp
  src/rule_parser.cpp
  src/learned_baseline.cpp
  src/regression_baseline.cpp
  src/autoregressive_baseline.cpp
  src/action_policy_baseline.cpp
  src/baseline_training.cpp
  src/motion_measures.cpp)
target_link_libraries(s2t_dlm_training
  PUBLIC s2t::dlm_model s2t::dlm_synthetic s2t::dlm_text
  PRIVATE nlohmann_json::nlohmann_json)
s2t_module(dlm_training dlm/training)
