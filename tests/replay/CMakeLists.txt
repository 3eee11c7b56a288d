# Exact replay of the official noise-free recordings (needs ../shared; skips without it). Links the protocol
# module because it reads the official lab/grid/parameter files and decodes the recorded Measures.
tbots_test(replay_test LABEL scenario
  SOURCES replay_test.cpp recording.cpp
  DEPS tbots_sim tbots_protocol tbots_test_support)
