#include "tbots/agent/point_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace tbots::agent {

navigation::MotorCommand track_point(const navigation::Pose2& pose, Vec2 goal, double max_power,
                                     const navigation::IrReadings& ir, const PointTrackerConfig& config) {
  const Vec2 to_goal = goal - pose.position;
  const double dist = norm(to_goal);
  double error = wrap_pi(angle_of(to_goal) - pose.heading_rad);
  double direction = 1.0;
  if (dist < config.reverse_distance && std::abs(error) > Pi / 2) {
    error = wrap_pi(error + Pi);  // back up instead of turning round
    direction = -1.0;
  }
  const bool blocked = (direction > 0 && ir[0] && *ir[0] >= config.front_stop_value) ||
                       (direction < 0 && ir[3] && *ir[3] >= config.front_stop_value);
  if (config.pursuit_min_distance > 0.0 && std::abs(error) <= config.pursuit_max_error_rad) {
    const double curvature = 2.0 * std::sin(error) / std::max(dist, config.pursuit_min_distance);
    const double v =
        blocked ? 0.0 : std::min(max_power, config.distance_gain * dist) / (1.0 + std::abs(curvature) / 2.0);
    // Blocked in front: turn on the spot as the heading controller does.
    const double omega =
        v > 0.0 ? v * curvature : std::clamp(config.heading_gain * error, -2.0 * max_power, 2.0 * max_power);
    return {direction * v - omega / 2.0, direction * v + omega / 2.0};
  }
  const double corrected = std::copysign(std::max(0.0, std::abs(error) - config.heading_deadband_rad), error);
  const double omega = std::clamp(config.heading_gain * corrected, -2.0 * max_power, 2.0 * max_power);
  double v = std::abs(error) > config.turn_in_place_rad ? 0.0 : std::min(max_power, config.distance_gain * dist);
  v *= std::cos(std::min(std::abs(error), Pi / 2));
  if (blocked) v = 0.0;
  v *= direction;
  navigation::MotorCommand c{v - omega / 2.0, v + omega / 2.0};
  const double peak = std::max(std::abs(c.left), std::abs(c.right));
  if (peak > max_power) c = {c.left * max_power / peak, c.right * max_power / peak};
  return c;
}

}  // namespace tbots::agent
