# Per-cycle cost of the navigation stack (go-to-point step and its parts) in the in-test scenario worlds.
add_executable(bench_navigation bench_navigation.cpp)
target_include_directories(bench_navigation PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_navigation PRIVATE tbots_flags tbots_navigation benchmark::benchmark
                                               benchmark::benchmark_main)
