# dlm/model: the network, its diffusion schedule, sampling, ATLD, consensus and
# the model file. Uses dlm/text, geometry/, core/ and LibTorch; never the
# synthetic people, the trainer or a map.
add_library(s2t_dlm_model
  src/threads.cpp
  src/network.cpp
  src/denoiser.cpp
  src/diffusion_schedule.cpp
  src/atld.cpp
  src/consensus.cpp
  src/command_parts.cpp
  src/command_limits.cpp
  src/model_file.cpp
  src/directive_model.cpp)
target_link_libraries(s2t_dlm_model
  PUBLIC s2t::dlm_text s2t::geometry s2t::core torch nlohmann_json::nlohmann_json)
s2t_module(dlm_model dlm/model)
