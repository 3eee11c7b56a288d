#pragma once
// Go to a point: pose filter + obstacle memory + Tangent Bug + sensor scheduler behind one per-cycle call.
// This is what the behaviour FSM drives. Input = one cycle's decoded sensor values in navigation's own struct
// (the agent translates protocol::Measures into it); output = motors, next cycle's sensor requests, status.
#include <optional>
#include <string>
#include <vector>

#include "tbots/core/result.hpp"
#include "tbots/core/tick.hpp"
#include "tbots/navigation/nav_types.hpp"
#include "tbots/navigation/obstacle_memory.hpp"
#include "tbots/navigation/pose_filter.hpp"
#include "tbots/navigation/sensor_scheduler.hpp"
#include "tbots/navigation/tangent_bug.hpp"

namespace tbots::navigation {

/// One cycle's decoded sensor values (nullopt = not in this Measures).
struct CycleInput {
  Tick time = 0;                      ///< Measures Time
  std::optional<Vec2> gps;            ///< GPS X, Y
  std::optional<double> compass_rad;  ///< as received (describes the heading compass_latency cycles ago)
  IrReadings ir{};                    ///< IR values by sensor id
  std::optional<bool> collision;      ///< collision flag
  MotorCommand last_command;          ///< motor inputs sent in the previous cycle (in force since)
};

struct GoToPointConfig {
  PoseFilterConfig filter;
  ObstacleMemoryConfig memory;
  TangentBugConfig bug;
  SensorSchedulerConfig scheduler;
  double heading_uncertain_sigma_rad = deg_to_rad(3.0);  ///< above: ask for the compass every cycle
  double near_target_distance = 0.0;  ///< goal distance below which Ground is asked for (0 = off)
  double acquire_power = 0.08;        ///< forward power while the heading is unknown
  /// Every part's validate(), sigma > 0, powers in [0, 0.15].
  [[nodiscard]] Status validate() const;
};

struct GoToPointOutput {
  MotorCommand motors;
  std::vector<std::string> requests;  ///< wire names for this cycle's SensorRequests
  NavStatus status = NavStatus::Running;
  BugMode mode = BugMode::MotionToGoal;
  std::string reason;
};

class GoToPoint {
 public:
  /// Precondition: config.validate() is ok.
  explicit GoToPoint(GoToPointConfig config = {});

  /// Set or move the goal (GPS frame). A large move restarts the planner
  /// (TangentBugConfig::goal_reset_distance).
  void set_goal(Vec2 goal) { goal_ = goal; }
  void clear_goal() { goal_.reset(); }
  [[nodiscard]] std::optional<Vec2> goal() const { return goal_; }

  /// Update estimator and memory only (for modes that drive themselves). Call once per cycle.
  void observe(const CycleInput& input);
  /// observe() + plan: motors, requests (needs of the caller are added), status. Without a goal: stop,
  /// status NoPath with reason "no goal". Call once per cycle instead of observe().
  GoToPointOutput step(const CycleInput& input, const SensorNeeds& extra_needs = {});
  /// Sensor requests only (after observe(), for modes that drive themselves).
  std::vector<std::string> requests(const SensorNeeds& needs);

  [[nodiscard]] const PoseFilter& filter() const { return filter_; }
  [[nodiscard]] const ObstacleMemory& memory() const { return memory_; }
  [[nodiscard]] const TangentBug& bug() const { return bug_; }
  [[nodiscard]] const GoToPointConfig& config() const { return config_; }

 private:
  GoToPointConfig config_;
  PoseFilter filter_;
  ObstacleMemory memory_;
  TangentBug bug_;
  SensorScheduler scheduler_;
  std::optional<Vec2> goal_;
  IrReadings last_ir_{};
};

}  // namespace tbots::navigation
