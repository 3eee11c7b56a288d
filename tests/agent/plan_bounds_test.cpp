// The planner's bounds: the arena's box around what was seen; on the way to the target, a long seen border
// too.
#include "tbots/agent/plan_bounds.hpp"

#include <gtest/gtest.h>

namespace tbots::agent {
namespace {

// The arena's lab origin at GPS (100, 196): a robot has run 10 units down the west border (x = 100) and seen
// a point 3 units east of it, so the frame has a border hint there (an unbroken stretch of 10 units).
behaviour::ArenaFrame frame_by_west_border() {
  behaviour::ArenaFrame f({28, 14}, 4.0, 10.0);
  for (double y = 199.5; y <= 209.5; y += 0.25) {
    f.observe(Vec2{100.3, y});
    f.observe_wall(Vec2{100.0, y});
  }
  f.observe(Vec2{103.0, 205.0});
  f.settle_hints();
  return f;
}

TEST(PlanBounds, NoneBeforeTheFrameHasSeenAnything) {
  const behaviour::ArenaFrame f({28, 14}, 4.0, 10.0);
  EXPECT_FALSE(plan_bounds(f, std::nullopt, PlanBorderConfig{}));
  EXPECT_FALSE(plan_bounds(f, Vec2{110, 200}, PlanBorderConfig{}));
}

TEST(PlanBounds, InQuestTheArenasBoxAroundWhatWasSeen) {
  const behaviour::ArenaFrame f = frame_by_west_border();
  const auto b = plan_bounds(f, std::nullopt, PlanBorderConfig{});
  ASSERT_TRUE(b);
  // Seen: x in [100.3, 103], y in [199.5, 209.5]; the arena is 28 x 14.
  EXPECT_NEAR(b->min.x, 103.0 - 28.0, 1e-9);
  EXPECT_NEAR(b->max.x, 100.3 + 28.0, 1e-9);
  EXPECT_NEAR(b->min.y, 209.5 - 14.0, 1e-9);
  EXPECT_NEAR(b->max.y, 199.5 + 14.0, 1e-9);
}

TEST(PlanBounds, OnTheWayToTheTargetALongSeenBorderBoundsThePlansAMarginBeyondIt) {
  const behaviour::ArenaFrame f = frame_by_west_border();
  const PlanBorderConfig config;  // a stretch of 8, a margin of 0.5, the goal 1 inside
  const auto b = plan_bounds(f, Vec2{110, 204}, config);
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->min.x, 99.5, 1e-9);
  // The other sides hold no hint: the arena's box as in QUEST.
  EXPECT_NEAR(b->max.x, 100.3 + 28.0, 1e-9);
  EXPECT_NEAR(b->min.y, 209.5 - 14.0, 1e-9);
  EXPECT_NEAR(b->max.y, 199.5 + 14.0, 1e-9);
  // A stretch shorter than asked for, or 0 (off): the box alone.
  PlanBorderConfig longer = config;
  longer.min_stretch = 11.0;  // the stretch is 21 bins of 0.5
  EXPECT_NEAR(plan_bounds(f, Vec2{110, 204}, longer)->min.x, 103.0 - 28.0, 1e-9);
  PlanBorderConfig off = config;
  off.min_stretch = 0.0;
  EXPECT_NEAR(plan_bounds(f, Vec2{110, 204}, off)->min.x, 103.0 - 28.0, 1e-9);
}

TEST(PlanBounds, TheGoalStaysInsideEvenIfTheBorderPutsItOutside) {
  // The target lies west of the "border": the hint is an inner wall, and the goal keeps its clearance.
  const behaviour::ArenaFrame f = frame_by_west_border();
  const auto b = plan_bounds(f, Vec2{96.0, 204}, PlanBorderConfig{});
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->min.x, 95.0, 1e-9);
  // A goal by the border: the bounds keep it 1 inside (99.2), beyond the margin's 99.5.
  EXPECT_NEAR(plan_bounds(f, Vec2{100.2, 204}, PlanBorderConfig{})->min.x, 99.2, 1e-9);
}

TEST(PlanBounds, ConfigRanges) {
  EXPECT_TRUE(PlanBorderConfig{}.validate().ok());
  EXPECT_DOUBLE_EQ(PlanBorderConfig{}.min_stretch, 8.0);
  for (double PlanBorderConfig::*field :
       {&PlanBorderConfig::min_stretch, &PlanBorderConfig::margin, &PlanBorderConfig::goal_clearance}) {
    PlanBorderConfig c;
    c.*field = -0.1;
    EXPECT_FALSE(c.validate().ok());
  }
}

}  // namespace
}  // namespace tbots::agent
