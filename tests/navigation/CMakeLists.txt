tbots_test(navigation_test LABEL unit
  SOURCES
    pose_filter_test.cpp
    distance_trend_test.cpp
    obstacle_memory_test.cpp
  DEPS tbots_navigation tbots_core)
