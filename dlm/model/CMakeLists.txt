# dlm/model: the network, its diffusion schedule, sampling, ATLD, consensus and
# the model file. Uses dlm/text, geometry/, core/ and LibTorch; never the
# synthetic people, the trainer or a map. The inference loop's kernels call OpenBLAS's
# CBLAS directly (the BLAS LibTorch runs on here; scripts/setup.sh installs it) and
# glibc's vector math library, libmvec, for exp and erf.
find_library(S2T_OPENBLAS_LIBRARY NAMES openblas REQUIRED)
find_path(S2T_OPENBLAS_INCLUDE_DIR cblas.h PATH_SUFFIXES openblas-pthread openblas REQUIRED)
add_library(s2t_dlm_model
  src/threads.cpp
  src/network.cpp
  src/row_kernels.cpp
  src/helper_threads.cpp
  src/denoiser.cpp
  src/diffusion_schedule.cpp
  src/atld.cpp
  src/consensus.cpp
  src/command_parts.cpp
  src/command_limits.cpp
  src/model_file.cpp
  src/directive_model.cpp)
target_link_libraries(s2t_dlm_model
  PUBLIC s2t::dlm_text s2t::geometry s2t::core torch nlohmann_json::nlohmann_json
  PRIVATE ${S2T_OPENBLAS_LIBRARY} mvec)
target_include_directories(s2t_dlm_model SYSTEM PRIVATE ${S2T_OPENBLAS_INCLUDE_DIR})
s2t_module(dlm_model dlm/model)
