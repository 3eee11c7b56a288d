# Pure navigation: pose estimation, obstacle memory, Tangent Bug, sensor scheduling (no I/O, no protocol).
tbots_module(navigation
  SOURCES
    distance_trend.cpp
    go_to_point.cpp
    obstacle_memory.cpp
    occupancy_grid.cpp
    path_planner.cpp
    pose_filter.cpp
    sensor_scheduler.cpp
    tangent_bug.cpp
    wall_continuation.cpp
  DEPS tbots_core Eigen3::Eigen)
