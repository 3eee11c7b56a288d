# The whole agent step (decode Measures, estimate, decide, encode Actions) on recorded official Measures.
add_executable(bench_agent bench_agent.cpp)
target_link_libraries(bench_agent PRIVATE tbots_flags tbots_agent tbots_protocol tbots_test_support benchmark::benchmark)
target_compile_definitions(bench_agent PRIVATE TBOTS_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
