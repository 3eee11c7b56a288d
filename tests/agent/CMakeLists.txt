tbots_test(agent_test LABEL unit
  SOURCES agent_config_file_test.cpp plan_bounds_test.cpp point_tracker_test.cpp stuck_watch_test.cpp
          team_brain_test.cpp wall_sharing_test.cpp
  DEPS tbots_agent)
