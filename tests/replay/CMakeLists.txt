# Exact replay of the official noise-free recordings (needs ../shared; skips without it).
tbots_test(replay_test LABEL scenario
  SOURCES replay_test.cpp recording.cpp
  DEPS tbots_sim)
