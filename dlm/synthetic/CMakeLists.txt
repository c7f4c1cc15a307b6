# dlm/synthetic: invented people. Directives (the labels), drivers and their
# demonstrations, leaders' phrasings, paraphrases, corruptions, datasets and
# their file. Uses dlm/text, geometry/ and core/; never the network or a map.
add_library(s2t_dlm_synthetic
  src/directive.cpp
  src/driver.cpp
  src/demonstrator.cpp
  src/leader.cpp
  src/composer.cpp
  src/paraphraser.cpp
  src/corruption.cpp
  src/dataset.cpp
  src/dataset_file.cpp)
target_link_libraries(s2t_dlm_synthetic PUBLIC s2t::dlm_text s2t::geometry s2t::core)
s2t_module(dlm_synthetic dlm/synthetic)
