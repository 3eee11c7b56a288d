// Closed loop in a 28 x 14 maze of rooms (doors 1.6 and 2.0 wide, a block and a low wall): OccupancyGrid +
// PathPlanner sub-goals + pure pursuit, exact unicycle, perfect pose, IR noise 0.1 with 0.1 rounding. Every
// run starts in one room with the goal in another, with an unknown map; deterministic per seed.
#include "navigation_planner/closed_loop.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "tbots/navigation/obstacle_memory.hpp"
#include "tbots/navigation/tangent_bug.hpp"

namespace tbots::navigation {
namespace {

using planner_testing::LoopResult;
using planner_testing::LoopSetup;

struct Case {
  const char* name;
  Pose2 start;
  Vec2 goal;
};

const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      {"west room -> north-east room", {{3, 3}, 0.0}, {24.5, 10.5}},
      {"west room -> north-middle room", {{3, 11}, -1.0}, {17.5, 10.5}},
      {"middle room -> west room", {{10.5, 11}, 2.0}, {3, 3}},
      {"south-east -> west room", {{24, 3}, 3.0}, {3, 12}},
      {"south-east behind the low wall -> north-east", {{17, 4}, 1.5}, {24, 11}},
      {"west room -> middle room behind the block", {{3, 7}, 0.5}, {10.5, 3}},
  };
  return c;
}

struct Summary {
  int runs = 0;
  int reached = 0;
  double cycles_over_straight = 0.0;
  double cycles_over_oracle = 0.0;
  int collisions = 0;
};

Summary run_all(const std::vector<std::pair<Vec2, Vec2>>& patrols, unsigned even, unsigned odd, int seeds,
                bool every_run_must_reach = true) {
  const planner_testing::World world = planner_testing::maze28x14();
  Summary sum;
  for (const Case& c : cases()) {
    const double straight = distance(c.start.position, c.goal) / 0.15;
    const double oracle = planner_testing::oracle_length(world, c.start.position, c.goal) / 0.15;
    EXPECT_GT(oracle, 0.0) << c.name;
    for (int seed = 1; seed <= seeds; ++seed) {
      LoopSetup s;
      s.start = {c.start.position, c.start.heading_rad + seed};
      s.goal = c.goal;
      s.seed = static_cast<std::uint64_t>(seed);
      s.budget = 2500;
      s.patrols = patrols;
      s.ir_mask_even = even;
      s.ir_mask_odd = odd;
      const LoopResult r = planner_testing::run_loop(world, s);
      ++sum.runs;
      sum.collisions += r.collisions;
      std::printf(
          "  %-46s seed %d: %s in %4d cycles (straight-line bound %4.0f, map-known path %4.0f), "
          "%d replans, %d collisions\n",
          c.name, seed, r.reached ? "reached" : "FAILED ", r.cycles, straight, oracle, r.replans,
          r.collisions);
      EXPECT_TRUE(r.reached || !every_run_must_reach) << c.name << " seed " << seed << " ended at (" << r.final_pose.position.x << ", "
                             << r.final_pose.position.y << ")";
      if (!r.reached) continue;
      ++sum.reached;
      sum.cycles_over_straight += r.cycles / straight;
      sum.cycles_over_oracle += r.cycles / oracle;
    }
  }
  std::printf(
      "success %d/%d, mean cycles / straight-line bound %.2f, / map-known path %.2f, %.1f collisions "
      "per run\n",
      sum.reached, sum.runs, sum.reached ? sum.cycles_over_straight / sum.reached : 0.0,
      sum.reached ? sum.cycles_over_oracle / sum.reached : 0.0,
      static_cast<double>(sum.collisions) / sum.runs);
  return sum;
}

TEST(ClosedLoop, ReachesAGoalInAnotherRoomOfAnUnknownMaze) {
  const Summary s = run_all({}, 0xF, 0xF, 3);
  EXPECT_EQ(s.reached, s.runs);
  // The robot explores (unknown = free), so it needs more than the map-known path, but not without bound.
  EXPECT_LT(s.cycles_over_oracle / std::max(1, s.reached), 5.0);
}

TEST(ClosedLoop, TwoIrSensorsPerCycleAndPatrollingTeammates) {
  // Front + back on even cycles, the two sides on odd ones (V22 allows 4 requests, the team spends some on
  // the beacon and ground); four teammates walking back and forth through rooms and doorways.
  const std::vector<std::pair<Vec2, Vec2>> patrols = {
      {{10.5, 1.5}, {10.5, 12.5}}, {{15, 3}, {27, 3}}, {{22, 10}, {27, 10}}, {{2, 7}, {6, 7}}};
  // Teammates walking into the robot's way now and then corner it for good: 1 run in 30 fails with 5 seeds
  // (the same rate whether Period replans wait for news or not, see PathPlannerConfig::period_needs_news).
  const Summary s = run_all(patrols, 0x9, 0x6, 5, false);
  EXPECT_GE(s.reached, s.runs - 2);
}

// The existing local controller (Tangent Bug on its obstacle memory) driven to the final goal, or to the
// planner's sub-goal. Its wheel powers become (v, omega) of the exact unicycle (no motor filter).
struct BugRun {
  bool reached = false;
  int cycles = 0;
  bool no_path = false;
};

BugRun run_bug(const Case& c, int seed, bool with_planner) {
  const planner_testing::World world = planner_testing::maze28x14();
  const Vec2 offset{840.19, 394.38};
  OccupancyGrid grid;
  PathPlanner planner;
  ObstacleMemory memory;
  TangentBug bug;
  Rng rng = Rng::derive(static_cast<std::uint64_t>(seed), "ir");
  planner_testing::Unicycle robot{{c.start.position, c.start.heading_rad + seed}};
  const Vec2 goal = c.goal + offset;
  BugRun r;
  double v = 0.0;
  for (int t = 0; t < 2500; ++t) {
    const Pose2 est{robot.pose.position + offset, robot.pose.heading_rad};
    const IrReadings ir = world.ir(robot.pose, &rng, 0.1);
    grid.update(est, ir, t, robot.collided, v < 0.0);
    memory.add_readings(est, ir, t);
    r.cycles = t;
    if (distance(est.position, goal) < 0.4) {
      r.reached = true;
      break;
    }
    Vec2 target = goal;
    if (with_planner) {
      const PlannerStep s = planner.step(grid, est, goal, t);
      if (s.subgoal) target = *s.subgoal;
    }
    const BugOutput b = bug.step(est, memory, ir, target, t);
    if (b.status == NavStatus::NoPath) {
      r.no_path = true;
      if (!with_planner) break;
      // Its NoPath concerns the sub-goal; reachability is the planner's call (Unreachable).
      bug.reset();
    }
    v = 0.5 * (b.command.left + b.command.right);
    robot.step(world, v, b.command.right - b.command.left);
  }
  return r;
}

TEST(ClosedLoop, TangentBugGetsOutOfRoomsWithPlannerSubgoals) {
  int alone = 0;
  int planned = 0;
  int runs = 0;
  for (const Case& c : cases()) {
    for (int seed = 1; seed <= 2; ++seed) {
      const BugRun a = run_bug(c, seed, false);
      const BugRun p = run_bug(c, seed, true);
      ++runs;
      alone += a.reached ? 1 : 0;
      planned += p.reached ? 1 : 0;
      std::printf("  %-46s seed %d: bug alone %s (%4d cycles%s), bug + planner %s (%4d cycles)\n", c.name,
                  seed, a.reached ? "reached" : "stuck  ", a.cycles, a.no_path ? ", NoPath" : "",
                  p.reached ? "reached" : "FAILED ", p.cycles);
      EXPECT_TRUE(p.reached) << c.name << " seed " << seed;
    }
  }
  std::printf("Tangent Bug alone %d/%d, with planner sub-goals %d/%d\n", alone, runs, planned, runs);
  EXPECT_GE(planned, alone);
}

}  // namespace
}  // namespace tbots::navigation
