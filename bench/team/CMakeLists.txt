# Cost of the team message: decode (every robot reads four per cycle), encode, and TeamKnowledge::hear.
add_executable(bench_team_message bench_team_message.cpp)
target_link_libraries(bench_team_message PRIVATE tbots_flags tbots_team benchmark::benchmark benchmark::benchmark_main)
