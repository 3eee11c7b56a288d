tbots_test(team_test LABEL unit
  SOURCES team_message_test.cpp team_knowledge_test.cpp triangulation_test.cpp
  DEPS tbots_team)
