# Real UDP on 127.0.0.1 with OS-chosen ports; every wait bounded.
tbots_test(udp_link_test LABEL integration
  SOURCES udp_link_test.cpp
  DEPS tbots_net)
