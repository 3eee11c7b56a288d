#include "tbots/agent/stuck_watch.hpp"

#include "tbots/navigation/nav_types.hpp"

namespace tbots::agent {

Status StuckConfig::validate() const {
  if (cycles < 0) return Error{"stuck_cycles", "must not be negative"};
  if (!(radius > 0.0) || !(min_goal_distance >= 0.0) || !(creep_lookahead > 0.0)) {
    return Error{"stuck", "radius and creep_lookahead must be positive, min_goal_distance not negative"};
  }
  if (creep_cycles <= 0) return Error{"stuck", "creep_cycles must be positive"};
  if (!(creep_power > 0.0) || creep_power > navigation::MaxMotorPower) {
    return Error{"stuck", "creep_power must be in (0, 0.15]"};
  }
  return ok_status();
}

bool StuckWatch::step(Vec2 position, Vec2 goal, bool has_path, Tick now) {
  if (config_.cycles == 0) return false;
  if (!anchor_ || distance(position, *anchor_) > config_.radius) {
    anchor_ = position;
    anchor_since_ = now;
  } else if (now - anchor_since_ >= config_.cycles && has_path && distance(position, goal) > config_.min_goal_distance) {
    creep_until_ = now + config_.creep_cycles;
    anchor_since_ = now;  // the next look at the end of the creep at the earliest
  }
  // A goal come within min_goal_distance is being reached: creeping there would push into whatever holds
  // the robot (teammates at the target's rim) and keep the mode's own ways round it from acting.
  return has_path && now < creep_until_ && distance(position, goal) > config_.min_goal_distance;
}

}  // namespace tbots::agent
