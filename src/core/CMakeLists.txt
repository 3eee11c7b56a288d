tbots_module(core
  SOURCES
    geometry.cpp
    lab.cpp
    rng.cpp
    sim_parameters.cpp)
