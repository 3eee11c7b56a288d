# Real UDP on 127.0.0.1 with OS-chosen ports; every wait bounded.
tbots_test(udp_socket_test LABEL integration
  SOURCES udp_socket_test.cpp
  DEPS tbots_net)
tbots_test(udp_link_test LABEL integration
  SOURCES udp_link_test.cpp
  DEPS tbots_net tbots_test_support)
tbots_test(agent_loop_udp_test LABEL integration
  SOURCES agent_loop_udp_test.cpp
  DEPS tbots_agent_loop tbots_net tbots_agent tbots_test_support)
tbots_test(tbot_process_test LABEL integration
  SOURCES tbot_process_test.cpp
  DEPS tbots_net tbots_test_support)
# The real executable, started as a child process.
target_compile_definitions(tbot_process_test PRIVATE TBOTS_TBOT_PATH="$<TARGET_FILE:tbot>")
add_dependencies(tbot_process_test tbot)
# The simulator, the agents and run-team as real processes, killed mid-run.
tbots_test(dead_peer_test LABEL integration
  SOURCES dead_peer_test.cpp)
target_compile_definitions(dead_peer_test PRIVATE TBOTS_TBOT_PATH="$<TARGET_FILE:tbot>"
  TBOTS_SIM_PATH="$<TARGET_FILE:tbots-sim>" TBOTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TBOTS_BUILD_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(dead_peer_test tbot tbots-sim)
# Missing or bad files given to every executable: exit 2 and one line naming the file.
tbots_test(bad_files_process_test LABEL integration
  SOURCES bad_files_process_test.cpp
  DEPS tbots_test_support)
target_compile_definitions(bad_files_process_test PRIVATE
  TBOTS_SIM_EXE="$<TARGET_FILE:tbots-sim>"
  TBOTS_TBOT_EXE="$<TARGET_FILE:tbot>"
  TBOTS_TRIAL_EXE="$<TARGET_FILE:tbots-trial>"
  TBOTS_COMPETE_EXE="$<TARGET_FILE:tbots-compete>")
add_dependencies(bad_files_process_test tbots-sim tbot tbots-trial tbots-compete)
