# geometry/: SE(2) poses and paths, headings kept continuous, the working
# area. Uses Eigen only (no OctoMap, FCL or LibTorch).
add_library(s2t_geometry src/pose.cpp)
target_link_libraries(s2t_geometry PUBLIC Eigen3::Eigen s2t::core)
s2t_module(geometry)
