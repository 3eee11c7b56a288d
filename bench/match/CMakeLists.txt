# How the in-process match time grows with the number of robots and the maze size.
add_executable(bench_in_process_match bench_in_process_match.cpp)
target_link_libraries(bench_in_process_match PRIVATE tbots_flags tbots_match tbots_agent benchmark::benchmark
                                                     benchmark::benchmark_main)
