tbots_module(core
  SOURCES
    command_line.cpp
    geometry.cpp
    lab.cpp
    network_faults.cpp
    rng.cpp
    sim_parameters.cpp)
