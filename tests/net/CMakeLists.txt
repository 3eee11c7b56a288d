tbots_test(net_test LABEL unit
  SOURCES memory_link_test.cpp spin_window_test.cpp
  DEPS tbots_net)
tbots_test(tbot_options_test LABEL unit
  SOURCES tbot_options_test.cpp
  DEPS tbots_agent_loop)
tbots_test(agent_loop_test LABEL unit
  SOURCES agent_loop_test.cpp
  DEPS tbots_agent_loop)
