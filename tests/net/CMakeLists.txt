tbots_test(net_test LABEL unit
  SOURCES memory_link_test.cpp
  DEPS tbots_net)
