# World::step; the protocol module only to read the official maze of the second case from ../shared/labs.
add_executable(bench_world bench_world.cpp)
target_link_libraries(bench_world PRIVATE tbots_flags tbots_sim tbots_protocol benchmark::benchmark
                                          benchmark::benchmark_main)
target_compile_definitions(bench_world PRIVATE TBOTS_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
