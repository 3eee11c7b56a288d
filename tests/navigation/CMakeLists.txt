tbots_test(navigation_test LABEL unit
  SOURCES
    pose_filter_test.cpp
    distance_trend_test.cpp
    obstacle_memory_test.cpp
    sensor_scheduler_test.cpp
  DEPS tbots_navigation tbots_core)

# The planner in small in-test worlds (perfect sensing, then V22 noise through the go-to-point facade).
tbots_test(navigation_bug_test LABEL unit
  SOURCES
    tangent_bug_test.cpp
    go_to_point_test.cpp
  DEPS tbots_navigation tbots_core)
