add_library(s2t_render
  src/map_picture.cpp
  src/path_file.cpp)
target_link_libraries(s2t_render
  PUBLIC s2t::maps
  PRIVATE PkgConfig::CAIRO nlohmann_json::nlohmann_json)
s2t_module(render)
