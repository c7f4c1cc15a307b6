# planning/ is where the language prior meets the obstacles: it may use
# geometry, core, maps, constraints, dlm/text, dlm/model and OMPL; never
# dlm/synthetic, dlm/training, guidance, speech. OMPL 1.5's CMake package defines variables, not a
# target; only its own include folder is added (OMPL_INCLUDE_DIRS also lists
# /usr/include, which must not become an -isystem path), and only libompl is
# linked: OMPL_LIBRARIES names Boost's unversioned .so links, which Debian's
# runtime packages lack (libompl.so carries its own Boost dependencies).
find_package(ompl REQUIRED)
find_library(S2T_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIR} NO_DEFAULT_PATH REQUIRED)
add_library(s2t_planning
  src/prior_sampler.cpp
  src/world.cpp
  src/se2.cpp
  src/dlm_planner.cpp
  src/planner.cpp
  src/safety_margin.cpp
  src/reanchor.cpp
  src/reachability.cpp
  src/plan_json.cpp
  src/batch.cpp)
target_include_directories(s2t_planning SYSTEM PUBLIC ${OMPL_INCLUDE_DIR})
target_link_libraries(s2t_planning
  PUBLIC s2t::constraints s2t::maps s2t::geometry s2t::core s2t::dlm_text s2t::dlm_model ${S2T_OMPL_LIBRARY}
         nlohmann_json::nlohmann_json)
s2t_module(planning)
