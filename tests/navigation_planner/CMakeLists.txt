# Occupancy grid and global planner in small in-test truth worlds (IR cone model, exact unicycle).
tbots_test(navigation_planner_test LABEL unit
  SOURCES
    occupancy_grid_test.cpp
    path_planner_test.cpp
    closed_loop_test.cpp
    planner_field_test.cpp
    wall_continuation_test.cpp
  DEPS tbots_navigation tbots_core)
