add_library(s2t_constraints
  src/collision_checker.cpp
  src/footprint_clearance.cpp)
target_link_libraries(s2t_constraints PUBLIC s2t::maps fcl)
s2t_module(constraints)
