# The simulator core: pure (no sockets, files, clocks, protocol headers). Depends on core only.
tbots_module(sim
  SOURCES
    lab_geometry.cpp
    world.cpp
  DEPS tbots_core)
