tbots_test(sim_test LABEL unit
  SOURCES
    geometry_test.cpp
    physics_test.cpp
    sensors_test.cpp
    radio_test.cpp
    rules_test.cpp
    determinism_test.cpp
  DEPS tbots_sim)
