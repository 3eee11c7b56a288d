# Agent-side UDP link (Boost.Asio, header-only), the native UDP socket (poll, recvmmsg) and the in-memory
# link pair for tests.
tbots_module(net
  SOURCES link.cpp udp_socket.cpp asio_udp_link.cpp memory_link.cpp
  DEPS tbots_core Boost::boost Threads::Threads)
