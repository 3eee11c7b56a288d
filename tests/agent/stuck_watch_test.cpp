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
  EXPECT_FALSE(bad([](StuckConfig& c) { c.cycles = 0; }));
}

}  // namespace
}  // namespace tbots::agent
