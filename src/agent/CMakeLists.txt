# The agent brain: TeamBrain composes navigation, team knowledge and the mode machine.
# placeholder_brain.cpp is the stand-in used by the foundation's tests.
tbots_module(agent
  SOURCES
    placeholder_brain.cpp
    agent_config_file.cpp
    plan_bounds.cpp
    point_tracker.cpp
    stuck_watch.cpp
    team_brain.cpp
    wall_sharing.cpp
  DEPS tbots_core tbots_protocol tbots_navigation tbots_team tbots_behaviour)
