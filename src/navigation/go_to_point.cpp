#include "tbots/navigation/go_to_point.hpp"

#include <cassert>

namespace tbots::navigation {

Status GoToPointConfig::validate() const {
  for (const Status& s : {filter.validate(), memory.validate(), bug.validate(), scheduler.validate()}) {
    if (!s.ok()) return s;
  }
  if (!(heading_uncertain_sigma_rad > 0.0))
    return Error{"GoToPointConfig", "heading_uncertain_sigma_rad must be > 0"};
  if (acquire_power < 0.0 || acquire_power > MaxMotorPower)
    return Error{"GoToPointConfig", "acquire_power must be in [0, 0.15]"};
  if (near_target_distance < 0.0) return Error{"GoToPointConfig", "near_target_distance must be >= 0"};
  return ok_status();
}

GoToPoint::GoToPoint(GoToPointConfig config)
    : config_(config),
      filter_(config.filter),
      memory_(config.memory),
      bug_(config.bug),
      scheduler_(config.scheduler) {
  assert(config_.validate().ok() && "GoToPointConfig invalid");
}

void GoToPoint::observe(const CycleInput& input) {
  FilterInput f;
  f.tick = input.time;
  f.command = input.last_command;
  f.collided = input.collision.value_or(false);
  f.gps = input.gps;
  f.compass_rad = input.compass_rad;
  filter_.step(f);
  last_ir_ = input.ir;
  // Points need a heading: without one they would be placed in random directions.
  if (filter_.initialised() && filter_.heading_known()) {
    memory_.add_readings(filter_.pose(), input.ir, input.time);
  } else {
    memory_.expire(input.time);
  }
}

std::vector<std::string> GoToPoint::requests(const SensorNeeds& needs) {
  SensorNeeds n = needs;
  n.heading_uncertain = n.heading_uncertain || filter_.heading_sigma() > config_.heading_uncertain_sigma_rad;
  return scheduler_.choose(n);
}

GoToPointOutput GoToPoint::step(const CycleInput& input, const SensorNeeds& extra_needs) {
  observe(input);
  GoToPointOutput out;
  SensorNeeds needs = extra_needs;
  if (!goal_) {
    out.status = NavStatus::NoPath;
    out.reason = "no goal";
  } else if (!filter_.initialised()) {
    out.reason = "waiting for GPS";
    needs.driving = true;
  } else if (!filter_.heading_known()) {
    // Creep forward (the GPS track fixes the heading if no compass comes) unless something is close ahead.
    out.reason = "acquiring heading";
    const bool blocked = last_ir_[0] && *last_ir_[0] >= 1.0;
    out.motors = blocked ? MotorCommand{-config_.acquire_power / 2, config_.acquire_power / 2}
                         : MotorCommand{config_.acquire_power, config_.acquire_power};
    needs.driving = true;
  } else {
    const BugOutput b = bug_.step(filter_.pose(), memory_, last_ir_, *goal_, input.time);
    out.motors = b.command;
    out.status = b.status;
    out.mode = b.mode;
    out.reason = b.reason;
    needs.driving = needs.driving || (b.status == NavStatus::Running && b.mode == BugMode::MotionToGoal);
    needs.following_boundary = needs.following_boundary || b.mode == BugMode::BoundaryFollowing;
    needs.near_target =
        needs.near_target || distance(filter_.pose().position, *goal_) < config_.near_target_distance;
  }
  out.requests = requests(needs);
  return out;
}

}  // namespace tbots::navigation
