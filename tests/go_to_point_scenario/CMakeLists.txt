tbots_test(go_to_point_scenario_test LABEL scenario
  SOURCES go_to_point_scenario_test.cpp
  DEPS tbots_match tbots_navigation tbots_protocol)
