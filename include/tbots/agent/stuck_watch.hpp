#pragma once
// A robot that goes nowhere for long while it has a planned path to a far goal: the Tangent Bug, which drives
// near walls, can circle at the mouth of a passage little wider than the robot for a thousand cycles while the
// plan goes straight through it (our default maze's east corridor, 1.5 wide). Then the robot creeps along the
// planned path for a while instead, slowly and with a short look-ahead (TeamBrain): the plan keeps the middle
// of the passage, and at low power a graze costs little.
#include <optional>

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
  /// Ranges: cycles >= 0, positive distances and creep_cycles, creep_power in (0, 0.15].
  [[nodiscard]] Status validate() const;
};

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
