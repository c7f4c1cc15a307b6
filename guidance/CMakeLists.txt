# guidance/ closes the loop the paper's real-robot trials ran: a (simulated)
# person says one command after another, the planning plugin plans each, the
# robot drives it. It may use every module, like planning/, and render/ for
# the session pictures.
add_library(s2t_guidance
  src/simulated_leader.cpp
  src/session.cpp
  src/trial.cpp
  src/report.cpp
  src/session_picture.cpp
  src/plan_picture.cpp
  src/trial_kind.cpp
  src/unicycle_robot.cpp
  src/localization.cpp
  src/path_tracker.cpp
  src/robot_execution.cpp
  src/collision_monitor.cpp
  src/approach_observer.cpp)
target_link_libraries(s2t_guidance
  PUBLIC s2t::planning s2t::render s2t::maps s2t::dlm_synthetic
  PRIVATE nlohmann_json::nlohmann_json)
s2t_module(guidance)
