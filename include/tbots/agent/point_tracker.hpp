#pragma once
// Direct point tracking: along the planned path's sub-goals, and slowly in the crowded target area, where
// boundary following around teammates would take a robot out of the area: turn towards the spot (or drive
// the arc through it), at a capped power, stop if something is right in front.
#include "tbots/navigation/nav_types.hpp"

namespace tbots::agent {

struct PointTrackerConfig {
  double heading_gain = 0.6;        ///< omega per radian of heading error
  double distance_gain = 0.5;       ///< forward power per unit of distance
  double turn_in_place_rad = 1.0;   ///< larger heading errors: turn only
  double front_stop_value = 3.0;    ///< IR0 value (1/d) at which forward motion stops
  double reverse_distance = 0.6;    ///< a spot this close behind is reached backwards
  /// Heading errors within this are not corrected, larger ones by what exceeds it: the noise of the pose
  /// keeps the error a few degrees off, and every turn takes forward power (both wheels share 0.15).
  double heading_deadband_rad = 0.0;
  /// > 0: pure pursuit for heading errors up to pursuit_max_error_rad: the arc from the pose, tangent to the
  /// heading, through the goal (curvature 2 sin(error) / max(distance, this)), driven with the outer wheel at
  /// the cap, so that a small correction gives up only the forward power it needs. Larger errors, and all of
  /// them with 0, go to the heading controller (a turn proportional to the error, forward power times
  /// cos(error), both wheels scaled down to the cap), which turns sooner: up to turn_in_place_rad the arcs
  /// cost more than they gave (session 24: 2.597 against 2.571 x the oracle over the mirrored mazes).
  double pursuit_min_distance = 0.0;
  double pursuit_max_error_rad = 0.35;
};

/// Motor command towards `goal` from `pose`, powers within max_power.
navigation::MotorCommand track_point(const navigation::Pose2& pose, Vec2 goal, double max_power,
                                     const navigation::IrReadings& ir, const PointTrackerConfig& config = {});

}  // namespace tbots::agent
