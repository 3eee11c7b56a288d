# Unit tests of the server module: translation, JSON, result logic, options, log/trace text. No sockets.
tbots_test(sim_server_test LABEL unit
  SOURCES
    fault_injector_test.cpp
    json_writer_test.cpp
    match_result_test.cpp
    outputs_test.cpp
    server_options_test.cpp
    translate_test.cpp
  DEPS tbots_sim_server)
