tbots_test(team_scenario_test LABEL scenario
  SOURCES team_scenario_test.cpp removed_teammate_test.cpp deaf_team_test.cpp planner_team_test.cpp
    map_snapshot_test.cpp refuted_frame_test.cpp ir_mounting_test.cpp area_rim_test.cpp
  DEPS tbots_match tbots_agent tbots_protocol)
