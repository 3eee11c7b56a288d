tbots_module(oracle SOURCES oracle.cpp DEPS tbots_core)
