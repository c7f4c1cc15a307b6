# core/: what every module shares and nothing geometric: the project's error
# base and its portable random numbers. Uses the standard library only.
add_library(s2t_core src/error.cpp src/utf8.cpp src/bounded_read.cpp)
s2t_module(core)
