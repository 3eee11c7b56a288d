add_executable(bench_world bench_world.cpp)
target_link_libraries(bench_world PRIVATE tbots_flags tbots_sim benchmark::benchmark benchmark::benchmark_main)
