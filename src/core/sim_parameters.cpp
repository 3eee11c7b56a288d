#include "tbots/core/sim_parameters.hpp"

#include <string>

namespace tbots {
namespace {

Status check(bool good, const char* attribute, const std::string& why) {
  if (good) return ok_status();
  return Error{attribute, why};
}

}  // namespace

Status SimParameters::validate() const {
  const auto non_negative = [](double v) { return v >= 0.0; };
  const auto latency = [](int v) { return v >= 0 && v <= 100; };
  const Status checks[] = {
      check(sim_time >= 0, "SimTime", "must be >= 0"),
      check(cycle_time >= 0, "CycleTime", "must be >= 0"),
      check(key_time >= 0, "KeyTime", "must be >= 0"),
      check(non_negative(compass_noise), "CompassNoise", "must be >= 0"),
      check(non_negative(beacon_noise), "BeaconNoise", "must be >= 0"),
      check(non_negative(obstacle_noise), "ObstacleNoise", "must be >= 0"),
      check(non_negative(motors_noise), "MotorsNoise", "must be >= 0"),
      check(non_negative(gps_lin_noise), "GPSLinNoise", "must be >= 0"),
      check(non_negative(gps_dir_noise), "GPSDirNoise", "must be >= 0"),
      check(n_beacons >= 0, "NBeacons", "must be >= 0"),
      check(n_requests_per_cycle >= 0, "NRequestsPerCycle", "must be >= 0"),
      check(latency(obstacle_latency), "ObstacleLatency", "must be in [0, 100]"),
      check(latency(beacon_latency), "BeaconLatency", "must be in [0, 100]"),
      check(latency(ground_latency), "GroundLatency", "must be in [0, 100]"),
      check(latency(compass_latency), "CompassLatency", "must be in [0, 100]"),
      check(latency(collision_latency), "CollisionLatency", "must be in [0, 100]"),
      check(beacon_aperture >= 0.0 && beacon_aperture <= 3.1416, "BeaconAperture", "must be in [0, pi]"),
      check(return_time_penalty > 0, "ReturnTimePenalty", "must be > 0"),
      check(arrival_time_penalty >= 0, "ArrivalTimePenalty", "must be >= 0"),
      check(collision_wall_penalty >= 0, "CollisionWallPenalty", "must be >= 0"),
      check(collision_robot_penalty >= 0, "CollisionRobotPenalty", "must be >= 0"),
      check(target_reward >= 0, "TargetReward", "must be >= 0"),
      check(home_reward >= 0, "HomeReward", "must be >= 0"),
      check(beacon_range > 0.0, "BeaconRange", "must be > 0"),
      check(message_loss >= 0.0 && message_loss <= 1.0, "MessageLoss", "must be in [0, 1]"),
      check(latency(message_latency), "MessageLatency", "must be in [0, 100]"),
      check(message_bytes_per_cycle >= 0, "MessageBytesPerCycle", "must be >= 0"),
  };
  for (const auto& s : checks) {
    if (!s.ok()) return s;
  }
  return network_faults.validate();
}

}  // namespace tbots
