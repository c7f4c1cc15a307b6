# dlm/text: from free text to canonical text and token ids. Uses geometry/,
# core/ and WordNet; never the network, the synthetic people or a map.
add_library(s2t_dlm_text
  src/wordnet.cpp
  src/spoken_numbers.cpp
  src/spoken_form.cpp
  src/word_variants.cpp
  src/words.cpp
  src/lexicon.cpp
  src/lexing.cpp
  src/rewrites.cpp
  src/corrections.cpp
  src/speeds.cpp
  src/vocabulary.cpp
  src/spelling.cpp
  src/homophones.cpp
  src/wordnet_mapping.cpp
  src/meaning_reader.cpp
  src/word_mapper.cpp
  src/number_slots.cpp
  src/segments.cpp
  src/end_remarks.cpp
  src/direction_phrases.cpp
  src/place_statements.cpp
  src/output.cpp
  src/unplaced_goals.cpp
  src/standardizer.cpp
  src/tokenizer.cpp)
target_link_libraries(s2t_dlm_text
  PUBLIC s2t::core s2t::geometry
  PRIVATE nlohmann_json::nlohmann_json)
# Debian's wordnet-dev ships a static libwordnet.a and wn.h, no CMake package.
find_library(WORDNET_LIBRARY NAMES wordnet)
find_path(WORDNET_INCLUDE_DIR wn.h)
if(WORDNET_LIBRARY AND WORDNET_INCLUDE_DIR)
  target_include_directories(s2t_dlm_text PRIVATE ${WORDNET_INCLUDE_DIR})
  target_link_libraries(s2t_dlm_text PRIVATE ${WORDNET_LIBRARY})
endif()
# The CMU pronouncing dictionary of Debian's pocketsphinx-en-us (homophones.h); speech/ reads the same file.
pkg_get_variable(S2T_POCKETSPHINX_MODELDIR_FOR_TEXT pocketsphinx modeldir)
if(NOT S2T_POCKETSPHINX_MODELDIR_FOR_TEXT)
  set(S2T_POCKETSPHINX_MODELDIR_FOR_TEXT /usr/share/pocketsphinx/model)
endif()
target_compile_definitions(s2t_dlm_text
  PRIVATE S2T_PRONUNCIATION_DICTIONARY="${S2T_POCKETSPHINX_MODELDIR_FOR_TEXT}/en-us/cmudict-en-us.dict")
s2t_module(dlm_text dlm/text)
