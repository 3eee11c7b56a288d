#pragma once
// A robot that goes nowhere for long while it has a planned path to a far goal: the Tangent Bug, which drives
// near walls, can circle at the mouth of a passage little wider than the robot for a thousand cycles while the
// plan goes straight through it (our default maze's east corridor, 1.5 wide). Then the robot creeps along the
// planned path for a while instead, slowly and with a short look-ahead (TeamBrain): the plan keeps the middle
// of the passage, and at low power a graze costs little.
#include <optional>
#include <span>

#include "tbots/core/result.hpp"
#include "tbots/core/tick.hpp"
#include "tbots/core/vec2.hpp"

namespace tbots::agent {

struct StuckConfig {
  Tick cycles = 150;              ///< within `radius` this long, going somewhere: stuck (0 = never)
  double radius = 1.5;            ///< units
  double min_goal_distance = 2.0;  ///< a goal this close is being reached, not missed, units
  Tick creep_cycles = 150;        ///< how long the robot then creeps along its path
  double creep_power = 0.06;      ///< forward power while creeping
  double creep_lookahead = 0.8;   ///< sub-goal distance along the path while creeping, units
  /// While creeping, a teammate this close in the way is passed on its right (keep_right_goal; 0 = never)
  double keep_right = 0.8;        ///< units to the right of the teammate's direction
  double keep_right_range = 1.6;  ///< centre distance, units
  /// Ranges: cycles >= 0, positive distances and creep_cycles, creep_power in (0, 0.15], keep_right and
  /// keep_right_range >= 0.
  [[nodiscard]] Status validate() const;
};

/// Two robots that want to pass each other in a passage, both stuck, creep into each other along their
/// plans for good (the planner does not see teammates: 2011 m2 seed 120 with bug_hold_cycles 3, over 1000
/// cycles). While creeping towards `goal`, a teammate within keep_right_range whose direction is within 1.2
/// rad of the goal's is in the way: aim 0.5 towards it and keep_right to the right of it, as it does too, so
/// that they pass each other. Nullopt: nobody in the way (or keep_right 0).
std::optional<Vec2> keep_right_goal(Vec2 position, Vec2 goal, std::span<const Vec2> teammates,
                                    const StuckConfig& config);

class StuckWatch {
 public:
  explicit StuckWatch(StuckConfig config = {}) : config_(config) {}

  /// One GoTo cycle: where the robot is, its goal, whether it has a planned path. True: creep this cycle
  /// (never with the goal within min_goal_distance: that is a goal being reached).
  bool step(Vec2 position, Vec2 goal, bool has_path, Tick now);
  /// Not going anywhere (stopped, tracking a spot, heading unknown): the watch starts again, a creep ends.
  void reset() {
    anchor_.reset();
    creep_until_ = 0;
  }
  [[nodiscard]] const StuckConfig& config() const { return config_; }

 private:
  StuckConfig config_;
  std::optional<Vec2> anchor_;  // where the robot was when it last got farther than radius from here
  Tick anchor_since_ = 0;
  Tick creep_until_ = 0;
};

}  // namespace tbots::agent
