tbots_test(compete_test LABEL unit SOURCES compete_test.cpp DEPS tbots_compete_lib)
tbots_test(oracle_reference_test LABEL unit SOURCES oracle_reference_test.cpp DEPS tbots_oracle tbots_protocol)
# End to end with real processes; the executables are found through generator expressions, the test skips
# when tbots-sim or tbot has not been built.
tbots_test(compete_integration_test LABEL integration SOURCES compete_integration_test.cpp DEPS tbots_render)
target_compile_definitions(compete_integration_test PRIVATE
  TBOTS_COMPETE_EXE="$<TARGET_FILE:tbots-compete>"
  TBOTS_SIM_EXE="$<TARGET_FILE:tbots-sim>"
  TBOTS_TBOT_EXE="$<TARGET_FILE:tbot>")
add_dependencies(compete_integration_test tbots-compete)
