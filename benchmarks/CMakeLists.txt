add_executable(bench_world bench_world.cpp)
target_link_libraries(bench_world PRIVATE benchmark::benchmark s2t::constraints s2t::maps)
target_compile_definitions(bench_world PRIVATE S2T_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_dlm bench_dlm.cpp)
target_link_libraries(bench_dlm PRIVATE benchmark::benchmark s2t::dlm)
target_compile_definitions(bench_dlm PRIVATE S2T_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
