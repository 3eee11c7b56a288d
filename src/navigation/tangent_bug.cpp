#include "tbots/navigation/tangent_bug.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>

namespace tbots::navigation {

const char* to_string(NavStatus status) {
  switch (status) {
    case NavStatus::Running:
      return "Running";
    case NavStatus::Reached:
      return "Reached";
    case NavStatus::NoPath:
      return "NoPath";
  }
  return "?";
}

const char* to_string(BugMode mode) {
  switch (mode) {
    case BugMode::MotionToGoal:
      return "MotionToGoal";
    case BugMode::BoundaryFollowing:
      return "BoundaryFollowing";
  }
  return "?";
}

Status TangentBugConfig::validate() const {
  const Status t = trend.validate();
  if (!t.ok()) return t;
  if (!(goal_tolerance > 0.0) || !(sensing_range > 0.0) || !(clearance > 0.0) || !(follow_distance > 0.0))
    return Error{"TangentBugConfig", "tolerance, sensing_range, clearance, follow_distance must be > 0"};
  if (!(slow_distance > 0.0) || !(goal_slow_distance > 0.0))
    return Error{"TangentBugConfig", "slow_distance and goal_slow_distance must be > 0 (they divide)"};
  if (!(scan_step_rad > 0.0) || scan_step_rad > Pi / 4)
    return Error{"TangentBugConfig", "scan_step_rad in (0, pi/4]"};
  if (!(loop_return < loop_departure))
    return Error{"TangentBugConfig", "loop_return must be < loop_departure"};
  if (!(heading_gain > 0.0) || !(max_omega > 0.0) || max_omega > 2.0 * MaxMotorPower)
    return Error{"TangentBugConfig", "heading_gain > 0 and max_omega in (0, 0.3]"};
  if (!(side_slow_value > 0.0) || !(wall_side_slow_value > 0.0) || !(front_stop_value > 0.0))
    return Error{"TangentBugConfig",
                 "side_slow_value, wall_side_slow_value and front_stop_value must be > 0"};
  if (!(cruise_power > 0.0) || cruise_power > MaxMotorPower || min_power < 0.0 || min_power > cruise_power)
    return Error{"TangentBugConfig", "0 <= min_power <= cruise_power <= 0.15"};
  if (max_stall_cycles < 1 || !(max_follow_length > 0.0) || !(goal_reset_distance >= 0.0) || !(reverse_follow_length >= 0.0))
    return Error{"TangentBugConfig", "max_stall_cycles >= 1, max_follow_length > 0"};
  return ok_status();
}

TangentBug::TangentBug(TangentBugConfig config) : config_(config), trend_(config.trend) {
  assert(config_.validate().ok() && "TangentBugConfig invalid");
  scratch_.reserve(512);
}

void TangentBug::reset() {
  mode_ = BugMode::MotionToGoal;
  has_goal_ = false;
  no_path_ = false;
  no_path_reason_.clear();
  trend_.reset();
  stall_cycles_ = 0;
  endpoint_side_ = 0;
  departed_ = false;
  follow_length_ = 0.0;
  last_tick_.reset();
}

bool TangentBug::any_point_within(double radius) const {
  return std::any_of(scratch_.begin(), scratch_.end(),
                     [&](const Vec2& r) { return dot(r, r) <= radius * radius; });
}

double TangentBug::free_towards(double direction_rad, double range) const {
  return free_distance_among(scratch_, direction_rad, range, config_.clearance);
}

void TangentBug::enter_boundary_following(const Pose2& pose, Vec2 goal) {
  mode_ = BugMode::BoundaryFollowing;
  x_bf_ = pose.position;
  departure_dir_.reset();
  departed_ = false;
  lost_cycles_ = 0;
  follow_length_ = 0.0;
  reversed_ = false;
  d_followed_ = std::numeric_limits<double>::infinity();
  const double r2 = config_.sensing_range * config_.sensing_range;
  const Vec2* nearest = nullptr;
  double nearest2 = r2;
  for (const Vec2& r : scratch_) {
    const double d2 = dot(r, r);
    if (d2 > r2) continue;
    d_followed_ = std::min(d_followed_, distance(pose.position + r, goal));
    if (d2 <= nearest2) {
      nearest2 = d2;
      nearest = &r;
    }
  }
  if (!std::isfinite(d_followed_)) d_followed_ = distance(pose.position, goal);
  if (endpoint_side_ != 0) {
    // Heading for the counter-clockwise endpoint turns the robot left around the obstacle: obstacle on the
    // right.
    follow_side_ = -endpoint_side_;
  } else if (nearest != nullptr) {
    follow_side_ = wrap_pi(angle_of(*nearest) - pose.heading_rad) >= 0.0 ? 1 : -1;
  } else {
    follow_side_ = -1;
  }
}

TangentBug::Heading TangentBug::follow_heading(const Pose2& pose) const {
  const double sgn = follow_side_;
  const double theta = pose.heading_rad;
  const Vec2* best = nullptr;
  double best2 = config_.sensing_range * config_.sensing_range;
  const double across_front = deg_to_rad(5.0);
  for (const Vec2& r : scratch_) {
    const double d2 = dot(r, r);
    if (d2 > best2) continue;
    // Only the followed side (and a little across the front): a wall on the other side is not the boundary.
    if (sgn * wrap_pi(angle_of(r) - theta) < -across_front) continue;
    best2 = d2;
    best = &r;
  }
  if (best == nullptr)
    return {wrap_pi(theta + sgn * deg_to_rad(10.0)), 0.5};  // lost it: arc towards the side
  const double dist = std::sqrt(best2);
  const double tangent = angle_of(*best) - sgn * Pi / 2;
  const double correction = std::clamp(config_.follow_gain * (dist - config_.follow_distance),
                                       -config_.max_follow_correction_rad, config_.max_follow_correction_rad);
  double direction = wrap_pi(tangent + sgn * correction);
  // A boundary turning towards us (concave corner, the far wall of a corridor) closes the way along the
  // tangent: rotate away from the followed side until the way is open.
  const double step = deg_to_rad(10.0);
  for (int k = 0; k <= 18; ++k) {
    const double candidate = wrap_pi(direction - sgn * k * step);
    if (free_distance_among(scratch_, candidate, 0.6, RobotRadius + 0.05) >= 0.4) {
      return {candidate, k == 0 ? 0.8 : 0.4};
    }
  }
  return {wrap_pi(theta - sgn * Pi / 2), 0.0};
}

MotorCommand TangentBug::drive(const Pose2& pose, Heading h, const IrReadings& ir,
                               double goal_distance) const {
  const double e = wrap_pi(h.direction_rad - pose.heading_rad);
  double omega = std::clamp(config_.heading_gain * e, -config_.max_omega, config_.max_omega);
  double v = 0.0;
  if (std::abs(e) < config_.turn_in_place_rad) {
    v = config_.cruise_power * h.speed_scale * std::cos(e);
    const double ahead =
        free_distance_among(scratch_, pose.heading_rad, config_.slow_distance, RobotRadius + 0.05);
    v *= std::clamp(ahead / config_.slow_distance, 0.0, 1.0);
    v = std::min(v, config_.cruise_power * std::max(0.2, goal_distance / config_.goal_slow_distance));
    if (ahead > 0.05) v = std::max(v, config_.min_power);
    if (side_close(ir, 1) || side_close(ir, 2)) v = std::min(v, config_.min_power);
    if (ir[0] && *ir[0] >= config_.front_stop_value) {
      // Never into a wall ahead; if the plan still says straight on (memory and IR disagree), turn
      // towards the side that reads farther.
      v = 0.0;
      if (std::abs(omega) < config_.max_omega / 4) {
        const double left = ir[1].value_or(0.0);
        const double right = ir[2].value_or(0.0);
        omega = (left <= right ? 1.0 : -1.0) * config_.max_omega / 2;
      }
    }
  }
  // Keep the turn, give up forward power if both would not fit in the motor range.
  v = std::min(v, std::max(0.0, MaxMotorPower - std::abs(omega) / 2));
  return clamped({v - omega / 2, v + omega / 2});
}

bool TangentBug::side_close(const IrReadings& ir, std::size_t i) const {
  const double value = wall_readings_[i] ? config_.wall_side_slow_value : config_.side_slow_value;
  return ir[i] && *ir[i] >= value;
}

BugOutput TangentBug::step(const Pose2& pose, const ObstacleMemory& memory, const IrReadings& latest_ir,
                           Vec2 goal, Tick tick, const WallReadings& wall_readings) {
  BugOutput out;
  wall_readings_ = wall_readings;
  if (!has_goal_ || distance(goal, goal_) > config_.goal_reset_distance) {
    reset();
    has_goal_ = true;
    last_position_ = pose.position;
  }
  goal_ = goal;
  const Vec2 x = pose.position;
  const bool moved = !last_tick_ || tick != *last_tick_;  // a repeated tick: the simulator did not move us
  last_tick_ = tick;
  const double d_goal = distance(x, goal);

  if (no_path_) {
    out.status = NavStatus::NoPath;
    out.mode = mode_;
    out.reason = no_path_reason_;
    return out;
  }
  if (d_goal <= config_.goal_tolerance) {
    mode_ = BugMode::MotionToGoal;
    trend_.reset();
    stall_cycles_ = 0;
    out.status = NavStatus::Reached;
    out.reason = "within goal tolerance";
    last_position_ = x;
    return out;
  }

  scratch_.clear();
  const double lim = config_.sensing_range + config_.clearance;
  for (const ObstaclePoint& p : memory.points()) {
    const Vec2 r = p.position - x;
    if (dot(r, r) <= lim * lim) scratch_.push_back(r);
  }

  const double goal_dir = angle_of(goal - x);
  const double reach = std::min(d_goal, config_.sensing_range);

  if (mode_ == BugMode::BoundaryFollowing) {
    follow_length_ += distance(x, last_position_);
    double d_sensed = std::numeric_limits<double>::infinity();  // nearest sensed boundary point to the goal
    for (const Vec2& r : scratch_) {
      if (dot(r, r) <= config_.sensing_range * config_.sensing_range)
        d_sensed = std::min(d_sensed, distance(x + r, goal));
    }
    d_followed_ = std::min(d_followed_, d_sensed);
    const double free_goal = free_towards(goal_dir, reach);
    const double d_reach = free_goal >= d_goal ? 0.0 : d_goal - free_goal;
    if (follow_length_ > 0.5 && d_reach < d_followed_ - config_.leave_hysteresis) {
      mode_ = BugMode::MotionToGoal;
      trend_.reset();
      stall_cycles_ = 0;
      out.reason = "left boundary: d_reach < d_followed";
    } else {
      if (!departure_dir_ && distance(x, x_bf_) > 0.3) departure_dir_ = angle_of(x - x_bf_);
      if (!departed_ && distance(x, x_bf_) > config_.loop_departure) departed_ = true;
      // A closed loop passes x_bf again in the direction it left in; coming back along the opposite wall of
      // a narrow passage is not one.
      const bool same_direction = !departure_dir_ || std::abs(wrap_pi(pose.heading_rad - *departure_dir_)) <
                                                         config_.loop_heading_tolerance_rad;
      if (!reversed_ && config_.reverse_follow_length > 0.0 && follow_length_ > config_.reverse_follow_length) {
        // Turn round: the loop test and d_followed start again from here, in the new direction (the
        // boundary followed so far may have been another obstacle: the memory does not tell them apart).
        reversed_ = true;
        follow_side_ = -follow_side_;
        x_bf_ = x;
        departure_dir_.reset();
        departed_ = false;
        d_followed_ = std::min(d_goal, d_sensed);
      } else if (departed_ && distance(x, x_bf_) < config_.loop_return && same_direction) {
        no_path_ = true;
        no_path_reason_ = "circled the obstacle back to where boundary following started";
      } else if (follow_length_ > config_.max_follow_length) {
        no_path_ = true;
        no_path_reason_ = "boundary longer than max_follow_length";
      }
      if (no_path_) {
        out.status = NavStatus::NoPath;
        out.mode = mode_;
        out.reason = no_path_reason_;
        last_position_ = x;
        return out;
      }
      lost_cycles_ = any_point_within(config_.sensing_range) ? 0 : lost_cycles_ + 1;
      if (lost_cycles_ > config_.max_lost_cycles) {
        mode_ = BugMode::MotionToGoal;
        trend_.reset();
        stall_cycles_ = 0;
        out.reason = "boundary lost";
      } else {
        out.command = drive(pose, follow_heading(pose), latest_ir, d_goal);
        out.mode = mode_;
        out.reason = "following boundary";
        last_position_ = x;
        return out;
      }
    }
  }
  // Motion-to-goal.
  double direction = goal_dir;
  double heuristic = d_goal;
  if (free_towards(goal_dir, reach) >= reach) {
    endpoint_side_ = 0;
    if (out.reason.empty()) out.reason = "goal direction free";
  } else {
    // The first free direction on each side of the blocked goal direction bounds the blocking obstacle.
    struct Endpoint {
      bool found = false;
      double direction = 0.0;
      double heuristic = 0.0;
    };
    std::array<Endpoint, 2> ends{};  // [0] counter-clockwise (+1), [1] clockwise (-1)
    const int steps = static_cast<int>(std::ceil(Pi / config_.scan_step_rad));
    for (int side = 0; side < 2; ++side) {
      const double sgn = side == 0 ? 1.0 : -1.0;
      // Before the first fully free direction, the longest free run is a candidate too: in a narrow
      // passage noise may keep every direction short of the sensing range.
      Endpoint most_open;
      double most_open_free = config_.min_open_distance;
      Endpoint& end_point = ends[static_cast<std::size_t>(side)];
      double previous_free = free_towards(goal_dir, config_.sensing_range);
      for (int k = 1; k <= steps; ++k) {
        const double dir = wrap_pi(goal_dir + sgn * k * config_.scan_step_rad);
        const double f = free_towards(dir, config_.sensing_range);
        if (f >= config_.sensing_range) {
          const double to_endpoint = std::min(config_.sensing_range, previous_free + config_.clearance);
          const Vec2 o = x + unit(dir) * to_endpoint;
          end_point = {true, dir, to_endpoint + distance(o, goal)};
          break;
        }
        if (f > most_open_free) {
          most_open_free = f;
          most_open = {true, dir, f + distance(x + unit(dir) * f, goal)};
        }
        previous_free = f;
      }
      if (most_open.found && (!end_point.found || most_open.heuristic < end_point.heuristic))
        end_point = most_open;
    }
    if (!ends[0].found && !ends[1].found) {
      enter_boundary_following(pose, goal);
      out.command = drive(pose, follow_heading(pose), latest_ir, d_goal);
      out.mode = mode_;
      out.reason = "no free direction within sensing range";
      last_position_ = x;
      return out;
    }
    int pick = !ends[1].found ? 0 : !ends[0].found ? 1 : (ends[0].heuristic <= ends[1].heuristic ? 0 : 1);
    const int kept = endpoint_side_ > 0 ? 0 : endpoint_side_ < 0 ? 1 : -1;
    if (kept >= 0 && kept != pick && ends[static_cast<std::size_t>(kept)].found &&
        ends[static_cast<std::size_t>(kept)].heuristic <=
            ends[static_cast<std::size_t>(pick)].heuristic + config_.endpoint_hysteresis) {
      pick = kept;
    }
    endpoint_side_ = pick == 0 ? 1 : -1;
    direction = ends[static_cast<std::size_t>(pick)].direction;
    heuristic = ends[static_cast<std::size_t>(pick)].heuristic;
    if (out.reason.empty()) out.reason = "heading for obstacle endpoint";
  }

  if (moved) {
    // Judge progress only while roughly facing the chosen direction; turning in place is no evidence.
    if (std::abs(wrap_pi(direction - pose.heading_rad)) < config_.progress_heading_rad) {
      trend_.add(heuristic);
      stall_cycles_ = 0;
    } else {
      ++stall_cycles_;
    }
  }
  const bool stalled = stall_cycles_ > config_.max_stall_cycles;
  if ((!trend_.decreasing() || stalled) && !any_point_within(config_.sensing_range)) {
    // Nothing to follow: the lack of progress is not an obstacle's doing (e.g. a slow start); keep going.
    trend_.reset();
    stall_cycles_ = 0;
  } else if (!trend_.decreasing() || stalled) {
    enter_boundary_following(pose, goal);
    out.command = drive(pose, follow_heading(pose), latest_ir, d_goal);
    out.mode = mode_;
    out.reason = stalled ? "stalled turning in place" : "heuristic distance not decreasing";
    last_position_ = x;
    return out;
  }
  out.command = drive(pose, {direction, 1.0}, latest_ir, d_goal);
  out.mode = mode_;
  last_position_ = x;
  return out;
}

}  // namespace tbots::navigation
