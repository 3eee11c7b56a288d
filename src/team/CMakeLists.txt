tbots_module(team
  SOURCES
    team_message.cpp
  DEPS tbots_core)
