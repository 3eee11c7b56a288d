# The server over real UDP on 127.0.0.1 (OS-chosen ports), scripted clients, the official recordings.
tbots_test(server_integration_test LABEL integration
  SOURCES
    faults_test.cpp
    hostile_test.cpp
    malformed_test.cpp
    match_test.cpp
    measures_format_test.cpp
    registration_test.cpp
    robustness_test.cpp
    say_test.cpp
    sync_start_test.cpp
    viewer_test.cpp
  DEPS tbots_sim_server tbots_agent_loop tbots_net tbots_agent tbots_test_support)
