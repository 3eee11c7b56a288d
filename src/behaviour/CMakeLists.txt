tbots_module(behaviour
  SOURCES
    absent_teammates.cpp
    arena_frame.cpp
    behaviour_config.cpp
    beacon_found_mode.cpp
    done_mode.cpp
    ground_access_mode.cpp
    ground_fixes.cpp
    ground_found_mode.cpp
    mode_machine.cpp
    quest_mode.cpp
    ring.cpp
    start_assignment.cpp
    team_trail.cpp
    target_estimate.cpp
    transitions.cpp
  DEPS tbots_core tbots_navigation tbots_team)
