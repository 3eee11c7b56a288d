#include "tbots/navigation/tangent_bug.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "navigation/scenarios.hpp"
#include "navigation/test_world.hpp"
#include "tbots/core/rng.hpp"

namespace tbots::navigation {
namespace {

using testing::Scenario;
using testing::TestWorld;

struct Outcome {
  NavStatus status = NavStatus::Running;
  int cycles = 0;
  int collisions = 0;
  double final_distance = 0.0;
};

constexpr int Budget = 3000;

// Perfect pose and noise-free IR: the planner alone.
Outcome run_perfect(const Scenario& sc, double start_heading, std::uint64_t seed) {
  TestWorld world(sc.walls, {sc.start, start_heading}, testing::WorldConfig{}, seed);
  ObstacleMemory memory;
  TangentBug bug;
  MotorCommand command;
  Outcome o;
  for (int t = 0; t < Budget; ++t) {
    if (t > 0) world.step(command);
    IrReadings ir{};
    for (int i = 0; i < NumIr; ++i) ir[static_cast<std::size_t>(i)] = world.ir_value(i);
    memory.add_readings(world.truth(), ir, t);
    const BugOutput out = bug.step(world.truth(), memory, ir, sc.goal, t);
    EXPECT_LE(std::abs(out.command.left), MaxMotorPower);
    EXPECT_LE(std::abs(out.command.right), MaxMotorPower);
    o.cycles = t;
    if (out.status != NavStatus::Running) {
      o.status = out.status;
      break;
    }
    command = out.command;
  }
  o.collisions = world.collisions();
  o.final_distance = distance(world.truth().position, sc.goal);
  return o;
}

double median(std::vector<int> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

TEST(TangentBug, ScenariosWithPerfectSensing) {
  std::printf("\n  Tangent Bug, perfect pose and IR, 8 start headings per scenario, budget %d cycles\n",
              Budget);
  std::printf("  %-18s %8s %9s %10s %10s %10s %11s\n", "scenario", "success", "median", "lower bnd", "ratio",
              "max ratio", "collisions");
  for (const Scenario& sc : testing::scenarios()) {
    int success = 0;
    int max_collisions = 0;
    std::vector<int> cycles;
    const double lower = distance(sc.start, sc.goal) / MaxMotorPower;
    for (std::uint64_t seed = 0; seed < 8; ++seed) {
      const double heading = -Pi + 2.0 * Pi * static_cast<double>(seed) / 8.0;
      const Outcome o = run_perfect(sc, heading, seed);
      const NavStatus expected = sc.reachable ? NavStatus::Reached : NavStatus::NoPath;
      if (o.status == expected) {
        ++success;
        cycles.push_back(o.cycles);
      } else {
        std::printf("    %s heading %.2f: %s after %d cycles, %.2f from goal\n", sc.name.c_str(), heading,
                    to_string(o.status), o.cycles, o.final_distance);
      }
      max_collisions = std::max(max_collisions, o.collisions);
      EXPECT_LE(o.collisions, 3) << sc.name << " heading " << heading;
      EXPECT_LE(o.cycles, 10.0 * lower) << sc.name << " heading " << heading;  // no endless dithering
    }
    const int worst = cycles.empty() ? 0 : *std::max_element(cycles.begin(), cycles.end());
    std::printf("  %-18s %5d/8 %9.0f %10.0f %10.2f %10.2f %11d\n", sc.name.c_str(), success, median(cycles),
                lower, median(cycles) / lower, worst / lower, max_collisions);
    EXPECT_EQ(success, 8) << sc.name;
  }
}

TEST(TangentBug, ReachedStopsAndGoalChangeRestarts) {
  const std::vector<testing::Segment> walls = testing::room();
  TestWorld world(walls, {{5, 5}, 0.0}, testing::WorldConfig{}, 1);
  ObstacleMemory memory;
  TangentBug bug;
  const IrReadings none{};
  BugOutput out = bug.step(world.truth(), memory, none, {5.2, 5.1}, 0);
  EXPECT_EQ(out.status, NavStatus::Reached);
  EXPECT_EQ(out.command, MotorCommand{});
  out = bug.step(world.truth(), memory, none, {9, 5}, 1);
  EXPECT_EQ(out.status, NavStatus::Running);
  EXPECT_EQ(out.mode, BugMode::MotionToGoal);
  EXPECT_GT(out.command.left, 0.0);  // straight ahead
  EXPECT_NEAR(out.command.left, out.command.right, 1e-12);
}

TEST(TangentBug, SlowsOnlyWithinGoalSlowDistanceOfTheGoal) {
  // Open space, the goal 1.0 straight ahead: 1.5 (the default) caps the power at 0.15 * 1.0 / 1.5; 0.3 (the
  // team's, whose goal is mostly a sub-goal of its plan) leaves the cruise power, and caps it only within 0.3.
  ObstacleMemory memory;
  const IrReadings none{};
  const auto forward = [&](double goal_slow_distance, double goal_x) {
    TangentBugConfig c;
    c.goal_slow_distance = goal_slow_distance;
    TangentBug bug(c);
    const BugOutput out = bug.step({{0, 0}, 0.0}, memory, none, {goal_x, 0}, 0);
    EXPECT_EQ(out.status, NavStatus::Running);
    return (out.command.left + out.command.right) / 2.0;
  };
  EXPECT_NEAR(forward(1.5, 1.0), MaxMotorPower / 1.5, 1e-9);
  EXPECT_NEAR(forward(0.3, 1.0), MaxMotorPower, 1e-9);
  EXPECT_NEAR(forward(0.3, 0.6), MaxMotorPower, 1e-9);  // goal_tolerance is 0.4: still running at 0.6
  EXPECT_NEAR(forward(1.5, 0.6), MaxMotorPower * 0.6 / 1.5, 1e-9);
}

TEST(TangentBug, NeverDrivesForwardIntoAWallAhead) {
  ObstacleMemory memory;
  TangentBug bug;
  IrReadings ir{};
  ir[0] = 3.0;  // wall about 0.33 ahead of the front sensor
  ir[1] = 0.2;  // left free
  ir[2] = 1.5;  // right close
  const BugOutput out = bug.step({{0, 0}, 0.0}, memory, ir, {10, 0}, 0);
  EXPECT_LE(out.command.left + out.command.right, 1e-12);
  EXPECT_GT(out.command.right - out.command.left, 0.05);  // turns left, away from the closer side
}

TEST(TangentBug, CrawlsBesideATeammateSoonerThanBesideAWall) {
  // Open space, the goal straight ahead, something close on the left (IR1 = 5, about 0.2 away): a reading
  // not marked as a wall slows the robot to min_power at side_slow_value (4); one marked as a wall only at
  // wall_side_slow_value (6 here; by default the same 4).
  ObstacleMemory memory;
  const auto forward = [&](const TangentBugConfig& c, double left_value, bool wall) {
    TangentBug bug(c);
    IrReadings ir{};
    ir[1] = left_value;
    WallReadings walls{};
    walls[1] = wall;
    const BugOutput out = bug.step({{0, 0}, 0.0}, memory, ir, {10, 0}, 0, walls);
    EXPECT_EQ(out.status, NavStatus::Running);
    return (out.command.left + out.command.right) / 2.0;
  };
  TangentBugConfig team;
  team.wall_side_slow_value = 6.0;
  EXPECT_NEAR(forward(team, 5.0, false), team.min_power, 1e-12);  // a teammate's body, or unknown
  EXPECT_NEAR(forward(team, 5.0, true), MaxMotorPower, 1e-12);    // a wall: full speed
  EXPECT_NEAR(forward(team, 6.5, true), team.min_power, 1e-12);   // a wall closer than 1/6
  EXPECT_NEAR(forward(team, 3.5, false), MaxMotorPower, 1e-12);
  EXPECT_NEAR(forward(TangentBugConfig{}, 5.0, true), TangentBugConfig{}.min_power, 1e-12);  // default: 4 too
  TangentBugConfig bad;
  bad.wall_side_slow_value = 0.0;
  EXPECT_FALSE(bad.validate().ok());
}

TEST(TangentBug, NoPathIsLatchedUntilTheGoalMoves) {
  const Scenario sc = testing::scenarios()[4];
  ASSERT_FALSE(sc.reachable);
  TestWorld world(sc.walls, {sc.start, 0.0}, testing::WorldConfig{}, 1);
  ObstacleMemory memory;
  TangentBug bug;
  MotorCommand command;
  BugOutput out;
  int t = 0;
  for (; t < Budget && out.status != NavStatus::NoPath; ++t) {
    if (t > 0) world.step(command);
    IrReadings ir{};
    for (int i = 0; i < NumIr; ++i) ir[static_cast<std::size_t>(i)] = world.ir_value(i);
    memory.add_readings(world.truth(), ir, t);
    out = bug.step(world.truth(), memory, ir, sc.goal, t);
    command = out.command;
  }
  ASSERT_EQ(out.status, NavStatus::NoPath);
  EXPECT_FALSE(out.reason.empty());
  EXPECT_EQ(out.command, MotorCommand{});
  out = bug.step(world.truth(), memory, {}, sc.goal + Vec2{0.2, 0.0}, t);  // a small move keeps it
  EXPECT_EQ(out.status, NavStatus::NoPath);
  out = bug.step(world.truth(), memory, {}, {2, 2}, t + 1);  // a new goal restarts
  EXPECT_EQ(out.status, NavStatus::Running);
}

TEST(TangentBug, GoalChangeDuringBoundaryFollowingRestartsMotionToGoal) {
  const Scenario sc = testing::scenarios()[2];  // the U trap: boundary following is certain
  TestWorld world(sc.walls, {sc.start, 0.0}, testing::WorldConfig{}, 1);
  ObstacleMemory memory;
  TangentBug bug;
  MotorCommand command;
  BugOutput out;
  int t = 0;
  for (; t < Budget && out.mode != BugMode::BoundaryFollowing; ++t) {
    if (t > 0) world.step(command);
    IrReadings ir{};
    for (int i = 0; i < NumIr; ++i) ir[static_cast<std::size_t>(i)] = world.ir_value(i);
    memory.add_readings(world.truth(), ir, t);
    out = bug.step(world.truth(), memory, ir, sc.goal, t);
    command = out.command;
  }
  ASSERT_EQ(out.mode, BugMode::BoundaryFollowing);
  EXPECT_EQ(out.reason, "heuristic distance not decreasing");
  // A slightly moved goal (e.g. a refined target estimate) keeps the mode...
  out = bug.step(world.truth(), memory, {}, sc.goal + Vec2{0.0, 0.5}, t);
  EXPECT_EQ(out.mode, BugMode::BoundaryFollowing);
  // ...a new goal behind the robot restarts motion-to-goal with a free way.
  out = bug.step(world.truth(), memory, {}, {2, 7}, t + 1);
  EXPECT_EQ(out.mode, BugMode::MotionToGoal);
  EXPECT_EQ(out.status, NavStatus::Running);
}

TEST(TangentBug, DeterministicTwice) {
  const Scenario sc = testing::scenarios()[2];
  const Outcome a = run_perfect(sc, 0.3, 5);
  const Outcome b = run_perfect(sc, 0.3, 5);
  EXPECT_EQ(a.cycles, b.cycles);
  EXPECT_EQ(a.final_distance, b.final_distance);
}

TEST(TangentBug, ConfigValidation) {
  TangentBugConfig c;
  EXPECT_TRUE(c.validate().ok());
  c.loop_return = 3.0;
  EXPECT_FALSE(c.validate().ok());
  c = {};
  c.max_omega = 0.5;
  EXPECT_FALSE(c.validate().ok());
  c = {};
  c.goal_slow_distance = 0.0;  // it divides
  EXPECT_FALSE(c.validate().ok());
  c = {};
  c.slow_distance = 0.0;
  EXPECT_FALSE(c.validate().ok());
}

}  // namespace
}  // namespace tbots::navigation
