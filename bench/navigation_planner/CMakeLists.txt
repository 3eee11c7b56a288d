# Cost of the occupancy-grid update and of A* planning on closed-loop inputs of the planner tests' maze.
add_executable(bench_navigation_planner bench_navigation_planner.cpp)
target_include_directories(bench_navigation_planner PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_navigation_planner PRIVATE tbots_flags tbots_navigation benchmark::benchmark
                                                       benchmark::benchmark_main)
