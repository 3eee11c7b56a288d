# The agent brain. placeholder_brain.cpp is a stand-in until the go-to-point and team issues land.
tbots_module(agent
  SOURCES placeholder_brain.cpp
  DEPS tbots_core tbots_protocol)
