#include "tbots/agent/stuck_watch.hpp"

#include <cmath>

#include "tbots/core/angles.hpp"
#include "tbots/navigation/nav_types.hpp"

namespace tbots::agent {

Status StuckConfig::validate() const {
  if (cycles < 0) return Error{"stuck_cycles", "must not be negative"};
  if (!(radius > 0.0) || !(min_goal_distance >= 0.0) || !(creep_lookahead > 0.0)) {
    return Error{"stuck", "radius and creep_lookahead must be positive, min_goal_distance not negative"};
  }
  if (creep_cycles <= 0) return Error{"stuck", "creep_cycles must be positive"};
  if (!(keep_right >= 0.0) || !(keep_right_range >= 0.0)) {
    return Error{"stuck_keep_right", "keep_right and keep_right_range must not be negative"};
  }
  if (!(creep_power > 0.0) || creep_power > navigation::MaxMotorPower) {
    return Error{"stuck", "creep_power must be in (0, 0.15]"};
  }
  return ok_status();
}

std::optional<Vec2> keep_right_goal(Vec2 position, Vec2 goal, std::span<const Vec2> teammates,
                                    const StuckConfig& config) {
  constexpr double InTheWayRad = 1.2;  // the teammate's direction within this of the goal's
  constexpr double Towards = 0.5;      // units towards the teammate, then keep_right to its right
  if (config.keep_right <= 0.0) return std::nullopt;
  const Vec2* nearest = nullptr;
  for (const Vec2& mate : teammates) {
    if (distance(mate, position) > config.keep_right_range) continue;
    if (nearest == nullptr || distance(mate, position) < distance(*nearest, position)) nearest = &mate;
  }
  if (nearest == nullptr || *nearest == position) return std::nullopt;
  const double to_mate = angle_of(*nearest - position);
  if (std::abs(wrap_pi(to_mate - angle_of(goal - position))) >= InTheWayRad) return std::nullopt;
  const Vec2 ahead = unit(to_mate);
  const Vec2 right{ahead.y, -ahead.x};
  return position + ahead * Towards + right * config.keep_right;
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
