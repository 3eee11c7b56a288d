tbots_test(team_test LABEL unit
  SOURCES team_message_test.cpp
  DEPS tbots_team)
