# dlm/ knows what the person asked and how people drive; it never includes maps/
# headers beyond the pose types, nor constraints/ or planning/.
file(GLOB S2T_DLM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(S2T_DLM_SOURCES)
  add_library(s2t_dlm ${S2T_DLM_SOURCES})
  target_link_libraries(s2t_dlm
    PUBLIC s2t::maps torch nlohmann_json::nlohmann_json)
  # Debian's wordnet-dev ships a static libwordnet.a and wn.h, no CMake package.
  find_library(WORDNET_LIBRARY NAMES wordnet)
  find_path(WORDNET_INCLUDE_DIR wn.h)
  if(WORDNET_LIBRARY AND WORDNET_INCLUDE_DIR)
    target_include_directories(s2t_dlm PRIVATE ${WORDNET_INCLUDE_DIR})
    target_link_libraries(s2t_dlm PRIVATE ${WORDNET_LIBRARY})
  endif()
  s2t_module(dlm)
endif()
