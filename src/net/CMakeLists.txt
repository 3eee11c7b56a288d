# The native UDP socket (poll, recvmmsg), the agent-side UDP link on it and the in-memory link pair for tests.
tbots_module(net
  SOURCES link.cpp udp_socket.cpp udp_link.cpp memory_link.cpp
  DEPS tbots_core Boost::boost Threads::Threads)
