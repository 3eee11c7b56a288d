tbots_test(core_test LABEL unit
  SOURCES rng_test.cpp result_test.cpp angles_test.cpp sim_parameters_test.cpp command_line_test.cpp min_heap_test.cpp
          mirror_test.cpp
  DEPS tbots_core)
