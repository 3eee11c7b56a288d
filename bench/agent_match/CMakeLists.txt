# Whole lock-step matches with the real executables: tbots-sim and five tbot processes over loopback UDP.
add_executable(bench_agent_match bench_agent_match.cpp)
target_link_libraries(bench_agent_match PRIVATE benchmark::benchmark)
add_dependencies(bench_agent_match tbots-sim tbot)
target_compile_definitions(bench_agent_match PRIVATE TBOTS_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
                                                     TBOTS_SIM_EXE="$<TARGET_FILE:tbots-sim>"
                                                     TBOTS_TBOT_EXE="$<TARGET_FILE:tbot>")
