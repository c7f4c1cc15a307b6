# speech/: audio in, words out. WAV and raw PCM input, speexdsp's noise suppression and voice
# activity, PocketSphinx with the project's domain language model. Uses core/ only of the
# project: nothing below planning/ knows speech, and speech knows nothing of the DLM or a map.
# Debian 12's sphinxbase.pc names /usr/include/sphinxbase, which the package does not have (its
# headers are under the multiarch folder), so an IMPORTED_TARGET from pkg-config cannot be
# generated: the headers and libraries are found one by one instead.
pkg_check_modules(SPEEXDSP REQUIRED IMPORTED_TARGET speexdsp)
pkg_get_variable(S2T_POCKETSPHINX_MODELDIR pocketsphinx modeldir)
find_path(S2T_POCKETSPHINX_INCLUDE_DIR pocketsphinx.h PATH_SUFFIXES pocketsphinx REQUIRED)
find_path(S2T_SPHINXBASE_INCLUDE_DIR sphinxbase/cmd_ln.h REQUIRED)
find_library(S2T_POCKETSPHINX_LIBRARY pocketsphinx REQUIRED)
find_library(S2T_SPHINXBASE_LIBRARY sphinxbase REQUIRED)
add_library(s2t_speech
  src/audio.cpp
  src/noise_suppressor.cpp
  src/utterance_cutter.cpp
  src/recognizer.cpp
  src/pronunciation_dictionary.cpp
  src/listener.cpp
  src/word_errors.cpp)
target_link_libraries(s2t_speech
  PUBLIC s2t::core
  PRIVATE ${S2T_POCKETSPHINX_LIBRARY} ${S2T_SPHINXBASE_LIBRARY} PkgConfig::SPEEXDSP)
target_include_directories(s2t_speech SYSTEM PRIVATE ${S2T_POCKETSPHINX_INCLUDE_DIR} ${S2T_SPHINXBASE_INCLUDE_DIR}
  ${S2T_SPHINXBASE_INCLUDE_DIR}/sphinxbase)
target_compile_definitions(s2t_speech PRIVATE S2T_POCKETSPHINX_MODELDIR="${S2T_POCKETSPHINX_MODELDIR}")
s2t_module(speech)
