# A whole lock-step match over UDP: the server plus five scripted client threads.
add_executable(bench_match bench_match.cpp)
target_link_libraries(bench_match PRIVATE tbots_sim_server benchmark::benchmark Threads::Threads)
target_compile_definitions(bench_match PRIVATE TBOTS_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
                                               TBOTS_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
