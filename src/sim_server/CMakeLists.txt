# The simulator server: sockets (net::UdpSocket, poll), pacing, viewer protocol, log / trace / result files.
tbots_module(sim_server
  SOURCES
    fault_injector.cpp
    json_writer.cpp
    match_result.cpp
    outputs.cpp
    server_options.cpp
    sim_server.cpp
    translate.cpp
  DEPS tbots_core tbots_sim tbots_protocol tbots_net)
