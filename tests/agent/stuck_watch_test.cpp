// StuckWatch: a robot that stays within `radius` for `cycles` while it has a path to a far goal creeps for
// creep_cycles; moving, a near goal, no path, a reset or cycles = 0 never start a creep, and a goal come near
// ends one.
#include "tbots/agent/stuck_watch.hpp"

#include <gtest/gtest.h>

namespace tbots::agent {
namespace {

constexpr Vec2 FarGoal{20.0, 0.0};

StuckConfig small_config() {
  StuckConfig c;
  c.cycles = 10;
  c.radius = 1.0;
  c.creep_cycles = 5;
  return c;
}

// Cycles 0..until-1 at a position that wobbles within the radius; returns the cycles that creep.
std::vector<Tick> creeping_cycles(StuckWatch& watch, Tick until, Vec2 goal = FarGoal, bool has_path = true) {
  std::vector<Tick> out;
  for (Tick t = 0; t < until; ++t) {
    const Vec2 p{0.3 * static_cast<double>(t % 3), 0.0};
    if (watch.step(p, goal, has_path, t)) out.push_back(t);
  }
  return out;
}

TEST(StuckWatch, CreepsAfterTheSetCyclesInPlaceAndAgainOnlyAfterAsManyMore) {
  StuckWatch watch(small_config());
  // Anchored at cycle 0: stuck at cycle 10, creeping 10..14; looked at again from cycle 20: 20..24.
  EXPECT_EQ(creeping_cycles(watch, 26), (std::vector<Tick>{10, 11, 12, 13, 14, 20, 21, 22, 23, 24}));
}

TEST(StuckWatch, AMovingRobotNeverCreeps) {
  StuckWatch watch(small_config());
  for (Tick t = 0; t < 100; ++t) {
    EXPECT_FALSE(watch.step(Vec2{0.2 * static_cast<double>(t), 0.0}, FarGoal, true, t)) << t;  // 1.0 per 5 cycles
  }
}

TEST(StuckWatch, ANearGoalOrNoPathOrOffNeverStartsACreep) {
  StuckWatch near(small_config());
  EXPECT_TRUE(creeping_cycles(near, 40, Vec2{1.0, 0.0}).empty());
  StuckWatch no_path(small_config());
  EXPECT_TRUE(creeping_cycles(no_path, 40, FarGoal, false).empty());
  StuckConfig off = small_config();
  off.cycles = 0;
  StuckWatch never(off);
  EXPECT_TRUE(creeping_cycles(never, 40).empty());
}

TEST(StuckWatch, ResetStartsTheWatchAgain) {
  StuckWatch watch(small_config());
  for (Tick t = 0; t < 9; ++t) EXPECT_FALSE(watch.step({0.0, 0.0}, FarGoal, true, t));
  watch.reset();  // e.g. a cycle of Stop
  for (Tick t = 9; t < 19; ++t) EXPECT_FALSE(watch.step({0.0, 0.0}, FarGoal, true, t)) << t;
  EXPECT_TRUE(watch.step({0.0, 0.0}, FarGoal, true, 19));  // 10 cycles after the new anchor at 9
  watch.reset();                                           // during the creep: it ends
  EXPECT_FALSE(watch.step({0.0, 0.0}, FarGoal, true, 20));
}

TEST(StuckWatch, LosingThePathEndsTheCreep) {
  StuckWatch watch(small_config());
  for (Tick t = 0; t < 10; ++t) watch.step({0.0, 0.0}, FarGoal, true, t);
  EXPECT_TRUE(watch.step({0.0, 0.0}, FarGoal, true, 10));
  EXPECT_FALSE(watch.step({0.0, 0.0}, FarGoal, false, 11));
}

TEST(StuckWatch, AGoalComeWithinTheMinimumDistanceEndsTheCreep) {
  // Stuck 2.5 from the goal (min_goal_distance 2): a creep starts at cycle 10. The robot gets to 1.9 from it
  // at cycle 12: the goal is being reached, the creep ends there (and resumes if the robot falls back).
  StuckWatch watch(small_config());
  const Vec2 goal{2.5, 0.0};
  for (Tick t = 0; t < 10; ++t) EXPECT_FALSE(watch.step({0.0, 0.0}, goal, true, t)) << t;
  EXPECT_TRUE(watch.step({0.0, 0.0}, goal, true, 10));
  EXPECT_TRUE(watch.step({0.4, 0.0}, goal, true, 11));
  EXPECT_FALSE(watch.step({0.6, 0.0}, goal, true, 12));
  EXPECT_FALSE(watch.step({0.7, 0.0}, goal, true, 13));
  EXPECT_TRUE(watch.step({0.3, 0.0}, goal, true, 14));
  EXPECT_FALSE(watch.step({0.3, 0.0}, goal, true, 15));  // creep_cycles 5: 10..14
}

TEST(KeepRight, ATeammateInTheWayIsPassedOnItsRight) {
  const StuckConfig c;  // keep_right 0.8 within 1.6
  const Vec2 mates[] = {{1.2, 0.0}};
  // Going east with the teammate 1.2 ahead: aim 0.5 towards it and 0.8 to its right (south).
  const auto goal = keep_right_goal({0.0, 0.0}, {5.0, 0.3}, mates, c);
  ASSERT_TRUE(goal.has_value());
  EXPECT_NEAR(goal->x, 0.5, 1e-12);
  EXPECT_NEAR(goal->y, -0.8, 1e-12);
  // The teammate's view: going west, we are ahead of it; it aims to its own right (north). They pass.
  const Vec2 us[] = {{0.0, 0.0}};
  const auto its = keep_right_goal({1.2, 0.0}, {-5.0, 0.0}, us, c);
  ASSERT_TRUE(its.has_value());
  EXPECT_NEAR(its->x, 0.7, 1e-12);
  EXPECT_NEAR(its->y, 0.8, 1e-12);
}

TEST(KeepRight, OnlyANearTeammateAheadCounts) {
  const StuckConfig c;
  const Vec2 behind[] = {{-1.0, 0.0}};
  EXPECT_FALSE(keep_right_goal({0.0, 0.0}, {5.0, 0.0}, behind, c).has_value());
  const Vec2 aside[] = {{0.0, 1.2}};  // 1.57 rad off the way: not in it
  EXPECT_FALSE(keep_right_goal({0.0, 0.0}, {5.0, 0.0}, aside, c).has_value());
  const Vec2 far[] = {{1.7, 0.0}};
  EXPECT_FALSE(keep_right_goal({0.0, 0.0}, {5.0, 0.0}, far, c).has_value());
  EXPECT_FALSE(keep_right_goal({0.0, 0.0}, {5.0, 0.0}, {}, c).has_value());
  // The nearest decides: a teammate behind at 0.9 hides one ahead at 1.5.
  const Vec2 two[] = {{1.5, 0.0}, {-0.9, 0.0}};
  EXPECT_FALSE(keep_right_goal({0.0, 0.0}, {5.0, 0.0}, two, c).has_value());
  StuckConfig off;
  off.keep_right = 0.0;
  const Vec2 ahead[] = {{1.2, 0.0}};
  EXPECT_FALSE(keep_right_goal({0.0, 0.0}, {5.0, 0.0}, ahead, off).has_value());
}

TEST(StuckConfig, Ranges) {
  EXPECT_TRUE(StuckConfig{}.validate().ok());
  auto bad = [](auto change) {
    StuckConfig c;
    change(c);
    return !c.validate().ok();
  };
  EXPECT_TRUE(bad([](StuckConfig& c) { c.cycles = -1; }));
  EXPECT_TRUE(bad([](StuckConfig& c) { c.radius = 0.0; }));
  EXPECT_TRUE(bad([](StuckConfig& c) { c.creep_cycles = 0; }));
  EXPECT_TRUE(bad([](StuckConfig& c) { c.creep_power = 0.2; }));
  EXPECT_TRUE(bad([](StuckConfig& c) { c.creep_lookahead = 0.0; }));
  EXPECT_TRUE(bad([](StuckConfig& c) { c.keep_right = -0.1; }));
  EXPECT_FALSE(bad([](StuckConfig& c) { c.keep_right = 0.0; }));
  EXPECT_FALSE(bad([](StuckConfig& c) { c.cycles = 0; }));
}

}  // namespace
}  // namespace tbots::agent
