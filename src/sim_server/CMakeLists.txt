# The simulator server: sockets (Boost.Asio, header-only), pacing, viewer protocol, log / trace / result files.
tbots_module(sim_server
  SOURCES
    fault_injector.cpp
    json_writer.cpp
    match_result.cpp
    outputs.cpp
    server_options.cpp
    sim_server.cpp
    translate.cpp
  DEPS tbots_core tbots_sim tbots_protocol Boost::boost Threads::Threads)
