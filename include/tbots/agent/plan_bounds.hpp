#pragma once
// Where a robot's plans may go. The arena lies within its size of everything seen inside it, so that box
// bounds the planner always. On the way to the target, a border that the frame's hints place on a side where
// an unbroken stretch of wall faces at least `min_stretch` long runs bounds the plans too, `margin` beyond
// it. Unknown cells are free, so plans went round the end of a seen stretch of border and along outside it
// (2013 m2 seed 5: a robot that knew the target turned back west along the north border at cycle 372 to go
// round outside it, and got in at 710; 575 with the bounds). Not in QUEST, where plans beyond a wrong hint
// are how the team finds it wrong; not for short stretches, which are more often inner walls taken for
// borders (RTSS08 Leg2: a 5.5-unit wall at the east edge of what was seen cut the team off the way round the
// low wall); and never so that the goal is within `goal_clearance` of the bounds: the target is inside the
// arena, a hint that puts it outside is wrong (Leg2 seed 1127: the 18-unit low wall taken for the south
// border, the target beyond it, no robot in).
#include <optional>

#include "tbots/behaviour/arena_frame.hpp"
#include "tbots/core/result.hpp"
#include "tbots/core/vec2.hpp"
#include "tbots/navigation/path_planner.hpp"

namespace tbots::agent {

struct PlanBorderConfig {
  double min_stretch = 8.0;     ///< units of unbroken wall faces along the border's side (0 = never bound)
  double margin = 0.5;          ///< units beyond the border the plans may still go
  double goal_clearance = 1.0;  ///< units the goal keeps from the bounds
  /// Ranges: all >= 0.
  [[nodiscard]] Status validate() const;
};

/// The planner's bounds (GPS frame): nullopt before the frame has seen anything. target_goal: the goal on
/// the way to the target (nullopt in QUEST: the arena's box alone).
std::optional<navigation::PlanBounds> plan_bounds(const behaviour::ArenaFrame& frame,
                                                  std::optional<Vec2> target_goal,
                                                  const PlanBorderConfig& config);

}  // namespace tbots::agent
