# Ipopt 3.11: headers under coin/, and HAVE_CSTDDEF must be defined; ipopt.pc's
# Cflags do both, so it comes in through pkg-config as an imported target.
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
add_library(s2t_constraints
  src/collision_checker.cpp
  src/dense_projection_nlp.cpp
  src/footprint_clearance.cpp
  src/knot_arc.cpp
  src/knot_path.cpp
  src/knot_projection_nlp.cpp
  src/trajectory_projection.cpp)
target_link_libraries(s2t_constraints PUBLIC s2t::maps fcl PRIVATE PkgConfig::IPOPT)
s2t_module(constraints)
