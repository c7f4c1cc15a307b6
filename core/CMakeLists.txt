# core/: what every module shares and nothing geometric: the project's error
# base and its portable random numbers. Uses the standard library only.
add_library(s2t_core src/error.cpp src/utf8.cpp src/bounded_read.cpp)
s2t_module(core)
# A sanitized build exports its sanitizers: whoever links the installed package
# needs their runtimes too (tests/package builds such a consumer).
if(S2T_SANITIZE)
  target_link_options(s2t_core PUBLIC -fsanitize=${S2T_SANITIZE})
endif()
