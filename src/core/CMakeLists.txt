tbots_module(core
  SOURCES
    command_line.cpp
    geometry.cpp
    lab.cpp
    rng.cpp
    sim_parameters.cpp)
