tbots_test(oracle_test LABEL unit SOURCES oracle_test.cpp DEPS tbots_oracle tbots_protocol)
