# A consumer project: proves that an installed s2t is usable with find_package.
cmake_minimum_required(VERSION 3.22)
project(s2t_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(s2t REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE s2t::constraints s2t::render s2t::maps)
