tbots_module(team
  SOURCES
    team_message.cpp
    team_knowledge.cpp
    triangulation.cpp
  DEPS tbots_core)
