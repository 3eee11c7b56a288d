tbots_test(sim_test LABEL unit
  SOURCES
    geometry_test.cpp
    physics_test.cpp
    sensors_test.cpp
    radio_test.cpp
    rules_test.cpp
    determinism_test.cpp
  DEPS tbots_sim)
# The culled geometry queries against the plain loops, and the path lengths, on the official mazes: links the
# protocol module only to read the lab files (../shared/labs, config/labs).
tbots_test(sim_geometry_culling_test LABEL unit
  SOURCES geometry_culling_test.cpp path_distance_test.cpp
  DEPS tbots_sim tbots_protocol)
