add_library(s2t_maps
  src/footprint.cpp
  src/octomap_io.cpp
  src/scenario.cpp
  src/occupancy_grid.cpp
  src/grid_octree.cpp
  src/distance_field.cpp
  src/range_sensor.cpp)
target_link_libraries(s2t_maps
  PUBLIC s2t::geometry s2t::core Eigen3::Eigen octomap
  PRIVATE nlohmann_json::nlohmann_json)
s2t_module(maps)
