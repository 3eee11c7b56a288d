#include "tbots/agent/plan_bounds.hpp"

#include <algorithm>

namespace tbots::agent {

Status PlanBorderConfig::validate() const {
  if (!(min_stretch >= 0.0)) return Error{"plan_border_stretch", "must be >= 0"};
  if (!(margin >= 0.0)) return Error{"plan_border_margin", "must be >= 0"};
  if (!(goal_clearance >= 0.0)) return Error{"plan_border_goal_clearance", "must be >= 0"};
  return ok_status();
}

std::optional<navigation::PlanBounds> plan_bounds(const behaviour::ArenaFrame& frame,
                                                  std::optional<Vec2> target_goal,
                                                  const PlanBorderConfig& config) {
  const auto& extent = frame.extent();
  if (!extent) return std::nullopt;
  // The arena holds everything seen inside it: no part of it lies farther than its size from that.
  navigation::PlanBounds bounds{extent->max - frame.size(), extent->min + frame.size()};
  if (!target_goal || config.min_stretch <= 0.0) return bounds;
  for (int axis = 0; axis < 2; ++axis) {
    double& low = axis == 0 ? bounds.min.x : bounds.min.y;
    double& high = axis == 0 ? bounds.max.x : bounds.max.y;
    const double goal = axis == 0 ? target_goal->x : target_goal->y;
    if (const auto border = frame.seen_border(axis, true, config.min_stretch)) {
      low = std::max(low, std::min(*border - config.margin, goal - config.goal_clearance));
    }
    if (const auto border = frame.seen_border(axis, false, config.min_stretch)) {
      high = std::min(high, std::max(*border + config.margin, goal + config.goal_clearance));
    }
  }
  return bounds;
}

}  // namespace tbots::agent
