#pragma once
// The oracle lower bound of a maze: with full knowledge of the walls, the shortest collision-free path of
// each robot (a disc) from its start pose to a point where its whole body is inside target 0, driven at
// the maximum speed, plus the unavoidable initial turn. The team bound is the largest robot bound.
#include <optional>
#include <vector>

#include "tbots/core/lab.hpp"
#include "tbots/core/tick.hpp"

namespace tbots::oracle {

struct OracleOptions {
  double robot_radius = 0.5;
  double max_speed = 0.15;      ///< units per cycle (both motors at 0.15)
  double max_turn_rate = 0.3;   ///< rad per cycle (motors at -0.15 / +0.15)
  int arc_points = 24;          ///< nodes per wall corner on the circle of radius robot_radius
  int goal_points = 48;         ///< goal nodes on the boundary of the reachable target disc
};

struct RobotBound {
  bool reachable = false;
  double path_length = 0.0;       ///< units
  double initial_turn_rad = 0.0;  ///< from the start heading to the first segment
  Tick cycles = 0;                ///< ceil(path_length / max_speed + initial_turn / max_turn_rate)
  std::vector<Vec2> path;         ///< start, corner nodes..., goal point
};

struct TeamBound {
  std::vector<RobotBound> robots;  ///< one per grid position used
  std::optional<Tick> team_cycles; ///< max over robots; nullopt if one cannot reach the target
};

/// Shortest path for one robot from start (heading start_dir_rad) into target (whole body inside).
RobotBound robot_lower_bound(const Lab& lab, Vec2 start, double start_dir_rad, const Target& target,
                             const OracleOptions& options = {});

/// Bound for the first `robots` grid positions (all of them if robots <= 0) to target 0 of the lab.
/// Precondition: the lab has at least one target.
TeamBound team_lower_bound(const Lab& lab, const Grid& grid, int robots = 0, const OracleOptions& options = {});

}  // namespace tbots::oracle
