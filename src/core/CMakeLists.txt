tbots_module(core
  SOURCES
    lab.cpp
    rng.cpp
    sim_parameters.cpp)
