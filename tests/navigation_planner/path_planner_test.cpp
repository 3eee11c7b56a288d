// PathPlanner on grids holding the truth (rasterised walls) or learned from noisy IR: doors, walls to go
// around, enclosed and blocked goals, clearance, sub-goals in line of sight, the replanning policy.
#include "tbots/navigation/path_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "navigation_planner/planner_world.hpp"

namespace tbots::navigation {
namespace {

using planner_testing::Box;
using planner_testing::World;

const Vec2 Offset{840.19, 394.38};

Vec2 g(Vec2 lab) {
  return lab + Offset;
}

// A grid centred on lab point `centre` that knows the truth of `world` (walls Occupied, the rest Unknown).
OccupancyGrid known_grid(const World& world, Vec2 centre) {
  OccupancyGrid grid;
  grid.initialise(g(centre));
  world.rasterise(grid, Offset);
  return grid;
}

// Smallest distance from p (GPS) to an Occupied cell centre, by brute force.
double nearest_occupied(const OccupancyGrid& grid, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      if (grid.state({x, y}) == CellState::Occupied) best = std::min(best, distance(grid.centre({x, y}), p));
    }
  }
  return best;
}

// Room 20 x 12 split by a wall at x = 8 with a door 1.6 wide at y in [5.2, 6.8].
World door_world() {
  std::vector<Box> b = planner_testing::border(20.0, 12.0);
  b.push_back({7.9, 0.0, 8.1, 5.2});
  b.push_back({7.9, 6.8, 8.1, 12.0});
  World w(b);
  w.set_arena(20.0, 12.0);
  return w;
}

bool passes_door(const Plan& plan) {
  for (const Vec2 p : plan.points) {
    const Vec2 q = p - Offset;
    if (std::abs(q.x - 8.0) < 0.25 && q.y > 5.2 && q.y < 6.8) return true;
  }
  return false;
}

void expect_clearance(const OccupancyGrid& grid, const Plan& plan, double inflation) {
  ASSERT_GE(plan.points.size(), 2U);
  for (std::size_t k = 1; k + 1 < plan.points.size(); ++k) {
    EXPECT_GE(nearest_occupied(grid, plan.points[k]), inflation - 1e-6) << "point " << k;
  }
}

TEST(PathPlannerConfig, DefaultsValidAndBadValuesRejected) {
  EXPECT_TRUE(PathPlannerConfig{}.validate().ok());
  PathPlannerConfig c;
  c.cost_range = 0.5;
  EXPECT_FALSE(c.validate().ok());
  c = {};
  c.replan_period = 0;
  EXPECT_FALSE(c.validate().ok());
  c = {};
  c.max_expansions = -1;
  EXPECT_FALSE(c.validate().ok());
  c = {};
  c.turn_cost = -1.0;
  EXPECT_FALSE(c.validate().ok());
  c = {};
  c.turn_cost_radius = 0.0;
  EXPECT_FALSE(c.validate().ok());
  c = {};
  c.line_tie_break = -0.01;
  EXPECT_FALSE(c.validate().ok());
  c = {};
  c.continuation_cost = -1.0;
  EXPECT_FALSE(c.validate().ok());
  c = {};
  c.continuation_length = 0.0;
  EXPECT_FALSE(c.validate().ok());
  EXPECT_STREQ(to_string(PlanStatus::Unreachable), "Unreachable");
  EXPECT_STREQ(to_string(ReplanReason::PathBlocked), "PathBlocked");
}

TEST(PathPlanner, NoMapBeforeTheGridExists) {
  OccupancyGrid grid;
  PathPlanner planner;
  EXPECT_EQ(planner.plan(grid, g({1, 1}), g({5, 5}), 0).status, PlanStatus::NoMap);
  EXPECT_FALSE(planner.subgoal({g({1, 1}), 0.0}).has_value());
}

TEST(PathPlanner, NonFiniteStartOrGoalIsNoMap) {
  OccupancyGrid grid;
  grid.initialise(g({10, 6}));
  PathPlanner planner;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(planner.plan(grid, g({2, 3}), {nan, 1.0}, 0).status, PlanStatus::NoMap);
  EXPECT_EQ(planner.plan(grid, {1.0, nan}, g({2, 3}), 0).status, PlanStatus::NoMap);
  EXPECT_EQ(planner.plan(grid, g({2, 3}), g({5, 3}), 0).status, PlanStatus::Found);
}

TEST(PathPlanner, UnknownSpaceIsFreeStraightPath) {
  OccupancyGrid grid;
  grid.initialise(g({10, 6}));
  PathPlanner planner;
  const Plan& plan = planner.plan(grid, g({2, 3}), g({17, 9}), 0);
  ASSERT_EQ(plan.status, PlanStatus::Found) << plan.reason;
  const double straight = distance(g({2, 3}), g({17, 9}));
  EXPECT_GE(plan.length, straight - 1e-9);
  EXPECT_LE(plan.length, straight * 1.09);  // 8-connected grid path: at most ~8 % longer than a straight line
  EXPECT_EQ(plan.points.front(), g({2, 3}));
  EXPECT_EQ(plan.points.back(), g({17, 9}));
  EXPECT_FALSE(plan.goal_snapped);
}

// Largest distance of a plan's points from the straight line through its ends.
double off_line(const Plan& plan) {
  const Vec2 a = plan.points.front();
  const Vec2 d = plan.points.back() - a;
  double worst = 0.0;
  for (const Vec2 p : plan.points) worst = std::max(worst, std::abs(cross(d, p - a)) / norm(d));
  return worst;
}

TEST(PathPlanner, TheLineTieBreakTakesTheEqualPathAlongTheStraightLine) {
  // Unknown space, a goal 15 units away at about 22 degrees: many 8-connected paths have the octile length.
  OccupancyGrid grid;
  grid.initialise(g({10, 6}));
  const Vec2 start = g({2, 3});
  const Vec2 goal = g({16, 8.6});
  PathPlanner plain;
  const Plan untied = plain.plan(grid, start, goal, 0);
  PathPlannerConfig c;
  c.line_tie_break = 0.05;
  PathPlanner tied(c);
  const Plan& along = tied.plan(grid, start, goal, 0);
  ASSERT_EQ(untied.status, PlanStatus::Found) << untied.reason;
  ASSERT_EQ(along.status, PlanStatus::Found) << along.reason;
  // Without the tie-break A* takes one of the equal paths far from the line (diagonal first or last); with
  // it, every point lies within a cell or so of the line, and the path is no longer than the first.
  EXPECT_GT(off_line(untied), 1.0);
  EXPECT_LT(off_line(along), 0.3);
  EXPECT_LE(along.length, untied.length + 1e-3);
  // The setter changes the weight of the next plans.
  plain.set_line_tie_break(0.05);
  EXPECT_DOUBLE_EQ(plain.line_tie_break(), 0.05);
  EXPECT_LT(off_line(plain.plan(grid, start, goal, 1)), 0.3);
}

TEST(PathPlanner, WithTheLineTieBreakReplansAlongTheWayAgree) {
  // Replanning from points along the first plan: without the tie-break the sub-goal 2 units along swings from
  // one plan to the next; with it, it stays within a few degrees of the direction to the goal.
  OccupancyGrid grid;
  grid.initialise(g({10, 6}));
  const Vec2 goal = g({16, 8.6});
  const auto worst_swing = [&](double weight) {
    PathPlannerConfig c;
    c.line_tie_break = weight;
    PathPlanner planner(c);
    double worst = 0.0;
    for (int k = 0; k < 8; ++k) {
      const Vec2 from = g({2.0 + 0.7 * k, 3.0 + 0.3 * k});
      const Plan& plan = planner.plan(grid, from, goal, k);
      EXPECT_EQ(plan.status, PlanStatus::Found);
      const std::optional<Vec2> sub = planner.subgoal({from, angle_of(goal - from)});
      if (!sub) return 10.0;
      worst = std::max(worst, std::abs(wrap_pi(angle_of(*sub - from) - angle_of(goal - from))));
    }
    return worst;
  };
  EXPECT_GT(worst_swing(0.0), deg_to_rad(15.0));
  EXPECT_LT(worst_swing(0.05), deg_to_rad(8.0));
}

TEST(PathPlanner, FindsTheDoorOutOfTheRoom) {
  const World world = door_world();
  const OccupancyGrid grid = known_grid(world, {4, 3});
  PathPlanner planner;
  const Plan& plan = planner.plan(grid, g({4, 3}), g({14, 3}), 0);
  ASSERT_EQ(plan.status, PlanStatus::Found) << plan.reason;
  EXPECT_TRUE(passes_door(plan));
  expect_clearance(grid, plan, planner.config().inflation_radius);
  std::printf("door 1.6: path %.2f (straight %.2f), %d expansions\n", plan.length, 10.0, plan.expansions);
  EXPECT_LT(plan.length, 16.0);
  for (const Vec2 p : plan.points) EXPECT_FALSE(world.inside_wall(p - Offset));
}

// Room 20 x 12 with a wall across the middle at x = 11, y in [3, 9]: a robot at y = 6 west of it can go round
// either end, both the same length.
World wall_in_front_world() {
  std::vector<Box> b = planner_testing::border(20.0, 12.0);
  b.push_back({11.0, 3.0, 11.5, 9.0});
  return World(b);
}

TEST(PathPlanner, GoesAroundAWallInFrontOfTheTarget) {
  const World world = wall_in_front_world();
  const OccupancyGrid grid = known_grid(world, {4, 6});
  PathPlanner planner;
  const Plan& plan = planner.plan(grid, g({4, 6}), g({14, 6}), 0);
  ASSERT_EQ(plan.status, PlanStatus::Found) << plan.reason;
  expect_clearance(grid, plan, planner.config().inflation_radius);
  for (std::size_t k = 1; k < plan.points.size(); ++k) {
    EXPECT_TRUE(world.segment_clear(plan.points[k - 1] - Offset, plan.points[k] - Offset, 0.4)) << k;
  }
  EXPECT_GT(plan.length, 10.0 + 1.0);
}

// The extreme lab y of a plan's points (max if `north`, else min).
double extreme_y(const Plan& plan, bool north) {
  double best = north ? -1e9 : 1e9;
  for (const Vec2 p : plan.points) {
    const double y = (p - Offset).y;
    best = north ? std::max(best, y) : std::min(best, y);
  }
  return best;
}

TEST(PathPlanner, TurnCostKeepsTheWayTheRobotFacesRoundAWall) {
  // The robot stands at the middle of a wall between it and the goal: both ways round are as long. Turning
  // round costs time, so the way it faces wins, whichever it is; with no heading given nothing changes.
  const World world = wall_in_front_world();
  const OccupancyGrid grid = known_grid(world, {9.6, 6});
  PathPlannerConfig turning;
  turning.turn_cost = 2.5;
  PathPlanner planner(turning);
  PathPlanner plain;
  const Vec2 start = g({9.6, 6});
  const Vec2 goal = g({14, 6});
  const Plan& facing_north = planner.plan(grid, start, goal, 0, Pi / 2);
  ASSERT_EQ(facing_north.status, PlanStatus::Found) << facing_north.reason;
  EXPECT_GT(extreme_y(facing_north, true), 9.0);
  EXPECT_GT(extreme_y(facing_north, false), 5.9);
  const Plan& facing_south = planner.plan(grid, start, goal, 1, -Pi / 2);
  ASSERT_EQ(facing_south.status, PlanStatus::Found) << facing_south.reason;
  EXPECT_LT(extreme_y(facing_south, false), 3.0);
  EXPECT_LT(extreme_y(facing_south, true), 6.1);
  // The extra cost lasts one plan: without a heading the plan is the one a planner with no turn cost makes.
  const std::vector<Vec2> no_heading = planner.plan(grid, start, goal, 2).points;
  EXPECT_EQ(no_heading, plain.plan(grid, start, goal, 2).points);
  EXPECT_EQ(planner.plan(grid, start, goal, 3, std::numeric_limits<double>::quiet_NaN()).points, no_heading);
  // A goal straight behind is still reached: the plan may leave sideways and come round (a turn on the move
  // instead of one in place), at most a unit or so longer than the straight line (5.6).
  const Plan& behind = planner.plan(grid, start, g({4, 6}), 4, 0.0);
  ASSERT_EQ(behind.status, PlanStatus::Found) << behind.reason;
  EXPECT_LT(behind.length, 5.6 + 1.5);
  EXPECT_GT(plain.plan(grid, start, g({4, 6}), 4).length, 5.6 - 0.1);
  EXPECT_LT(plain.last_plan().length, 5.6 + 0.3);
  // step() plans with the pose's heading.
  PathPlanner stepping(turning);
  ASSERT_TRUE(stepping.step(grid, Pose2{start, -Pi / 2}, goal, 5).subgoal);
  EXPECT_LT(extreme_y(stepping.last_plan(), false), 3.0);
}

TEST(PathPlanner, EnclosedGoalIsUnreachable) {
  const std::vector<Box> box{{12, 4, 16, 4.3}, {12, 7.7, 16, 8}, {12, 4, 12.3, 8}, {15.7, 4, 16, 8}};
  std::vector<Box> b = planner_testing::border(20.0, 12.0);
  b.insert(b.end(), box.begin(), box.end());
  const OccupancyGrid grid = known_grid(World(b), {4, 6});
  PathPlanner planner;
  const Plan& plan = planner.plan(grid, g({4, 6}), g({14, 6}), 0);
  EXPECT_EQ(plan.status, PlanStatus::Unreachable) << plan.reason;
  EXPECT_TRUE(plan.points.empty());
  EXPECT_FALSE(planner.subgoal({g({4, 6}), 0.0}).has_value());
  std::printf("enclosed goal, arena border known: %d expansions\n", plan.expansions);
  // Only the box known, unknown = free: A* alone would search the whole 300 x 160 grid before giving up;
  // the flood from the goal (from FloodDelay expansions on) proves the box closed after a few hundred cells.
  const OccupancyGrid box_only = known_grid(World(box), {4, 6});
  PathPlanner open;
  const Plan whole = open.plan(box_only, g({4, 6}), g({14, 6}), 0);
  EXPECT_EQ(whole.status, PlanStatus::Unreachable);
  EXPECT_NE(whole.reason.find("enclosed"), std::string::npos) << whole.reason;
  std::printf("enclosed goal, only the box known: %d expansions\n", whole.expansions);
  EXPECT_LT(whole.expansions, PathPlanner::FloodDelay + 1000 / PathPlanner::FloodSteps);
  // A robot boxed in (the start enclosed) exhausts its own small region.
  PathPlanner boxed;
  const Plan& trapped = boxed.plan(box_only, g({14, 6}), g({4, 6}), 0);
  EXPECT_EQ(trapped.status, PlanStatus::Unreachable);
  EXPECT_LT(trapped.expansions, 1000);
}

TEST(PathPlanner, AnEnclosedGoalIsKnownSoUntilItsRegionCanBeEntered) {
  const std::vector<Box> box{{12, 4, 16, 4.3}, {12, 7.7, 16, 8}, {12, 4, 12.3, 8}, {15.7, 4, 16, 8}};
  OccupancyGrid grid = known_grid(World(box), {4, 6});
  PathPlanner planner;
  const Vec2 goal = g({14, 6});
  const Plan first = planner.plan(grid, g({4, 6}), goal, 0);
  ASSERT_EQ(first.status, PlanStatus::Unreachable);
  EXPECT_GT(first.expansions, 0);
  // Nothing near the box changed: the answer comes without a search, from anywhere outside.
  const Plan again = planner.plan(grid, g({8, 2}), goal, 10);
  EXPECT_EQ(again.status, PlanStatus::Unreachable);
  EXPECT_EQ(again.reason, first.reason);
  EXPECT_EQ(again.expansions, 0);
  // A wall cell cleared far away changes nothing; next to the box the search runs again.
  grid.set_log_odds(*grid.cell_of(g({2, 10})), 3.0F);
  grid.set_log_odds(*grid.cell_of(g({2, 10})), -1.0F);
  EXPECT_EQ(planner.plan(grid, g({4, 6}), goal, 20).expansions, 0);
  // A start beside the wall: the cells opened around it (open_escape) end at the wall, far from the region.
  const Plan beside = planner.plan(grid, g({11.4, 6}), goal, 30);
  EXPECT_EQ(beside.status, PlanStatus::Unreachable);
  EXPECT_EQ(beside.expansions, 0);
  // A robot that got into the box (away from its walls: no cells opened around it) finds its way to the goal.
  EXPECT_EQ(planner.plan(grid, g({13.6, 5.6}), goal, 40).status, PlanStatus::Found);
  ASSERT_EQ(planner.plan(grid, g({4, 6}), goal, 50).status, PlanStatus::Unreachable);
  // A door opened in the left wall: the goal is reachable at once.
  for (double y = 5.3; y <= 6.7; y += 0.05) {
    for (double x = 11.95; x <= 12.35; x += 0.05) {
      if (const auto c = grid.cell_of(g({x, y}))) grid.set_log_odds(*c, -1.0F);
    }
  }
  const Plan door = planner.plan(grid, g({4, 6}), goal, 60);
  EXPECT_EQ(door.status, PlanStatus::Found) << door.reason;
  // Behind a wall one cell thin, the cells opened around a start at the wall reach the region's edge
  // across it: searched again (and still enclosed: the escape never opens an Occupied cell).
  const std::vector<Box> thin{{12, 4, 16, 4.3}, {12, 7.7, 16, 8}, {12.0, 4, 12.1, 8}, {15.7, 4, 16, 8}};
  const OccupancyGrid thin_grid = known_grid(World(thin), {4, 6});
  PathPlanner p;
  ASSERT_EQ(p.plan(thin_grid, g({4, 6}), goal, 0).status, PlanStatus::Unreachable);
  ASSERT_EQ(p.plan(thin_grid, g({4, 6}), goal, 10).expansions, 0);
  const Plan at_wall = p.plan(thin_grid, g({11.9, 6}), goal, 20);
  EXPECT_EQ(at_wall.status, PlanStatus::Unreachable);
  EXPECT_GT(at_wall.expansions, 0);
  // A door in the right wall that the bounds cut off: enclosed until the bounds grow.
  const std::vector<Box> right_door{{12, 4, 16, 4.3}, {12, 7.7, 16, 8}, {12, 4, 12.3, 8}, {15.7, 4, 16, 5.2},
                                    {15.7, 6.8, 16, 8}};
  const OccupancyGrid door_grid = known_grid(World(right_door), {4, 6});
  PathPlanner bounded;
  bounded.set_bounds(PlanBounds{g({9, 1}), g({16.2, 11})});
  ASSERT_EQ(bounded.plan(door_grid, g({10, 2}), goal, 0).status, PlanStatus::Unreachable);
  ASSERT_EQ(bounded.plan(door_grid, g({10, 2}), goal, 10).expansions, 0);
  bounded.set_bounds(PlanBounds{g({0, 0}), g({20, 12})});
  EXPECT_EQ(bounded.plan(door_grid, g({10, 2}), goal, 20).status, PlanStatus::Found);
}

TEST(PathPlanner, SearchLimitIsReportedApartFromUnreachable) {
  OccupancyGrid grid;
  grid.initialise(g({10, 6}));
  PathPlannerConfig c;
  c.max_expansions = 50;
  PathPlanner planner(c);
  EXPECT_EQ(planner.plan(grid, g({2, 3}), g({17, 9}), 0).status, PlanStatus::SearchLimit);
}

TEST(PathPlanner, GoalInsideAnObstacleSnapsToTheNearestFreeCell) {
  std::vector<Box> b = planner_testing::border(20.0, 12.0);
  b.push_back({13.0, 5.0, 15.0, 7.0});
  const World world(b);
  const OccupancyGrid grid = known_grid(world, {4, 6});
  PathPlanner planner;
  const Plan& plan = planner.plan(grid, g({4, 6}), g({14, 6}), 0);
  ASSERT_EQ(plan.status, PlanStatus::Found) << plan.reason;
  EXPECT_TRUE(plan.goal_snapped);
  EXPECT_FALSE(planner.blocked(plan.goal));
  EXPECT_LE(distance(plan.goal, g({14, 6})), planner.config().goal_snap_radius);
  EXPECT_GE(distance(plan.goal, g({14, 6})), 1.0);  // outside the 2 x 2 block plus inflation
  EXPECT_EQ(plan.points.back(), plan.goal);
  // Too deep inside for the snap radius: unreachable.
  PathPlannerConfig c;
  c.goal_snap_radius = 0.5;
  PathPlanner strict(c);
  EXPECT_EQ(strict.plan(grid, g({4, 6}), g({14, 6}), 0).status, PlanStatus::Unreachable);
}

TEST(PathPlanner, GoalOffTheGridIsClamped) {
  OccupancyGrid grid;
  grid.initialise(g({10, 6}));
  PathPlanner planner;
  const Plan& plan = planner.plan(grid, g({10, 6}), g({500, 6}), 0);
  ASSERT_EQ(plan.status, PlanStatus::Found) << plan.reason;
  EXPECT_TRUE(plan.goal_snapped);
  EXPECT_NE(plan.reason.find("off the grid"), std::string::npos);
  EXPECT_TRUE(grid.cell_of(plan.goal).has_value());
}

TEST(PathPlanner, StartInsideTheInflationCanLeaveIt) {
  const World world = door_world();
  const OccupancyGrid grid = known_grid(world, {4, 3});
  PathPlanner planner;
  // 0.55 from the wall face at x = 7.9: inside the inflated band.
  const Plan& plan = planner.plan(grid, g({7.35, 3.0}), g({4, 3}), 0);
  ASSERT_EQ(plan.status, PlanStatus::Found) << plan.reason;
  EXPECT_LT(plan.length, 4.5);
}

TEST(PathPlanner, KeepsToTheMiddleOfACorridor) {
  std::vector<Box> b = planner_testing::border(20.0, 8.0);
  b.push_back({0.0, 0.0, 20.0, 3.0});
  b.push_back({0.0, 5.0, 20.0, 8.0});  // corridor 2 wide, centre y = 4
  const World world(b);
  const OccupancyGrid grid = known_grid(world, {10, 4});
  PathPlannerConfig hug;
  hug.cost_gain = 0.0;
  PathPlanner centred;
  PathPlanner plain(hug);
  const Plan a = centred.plan(grid, g({2, 3.6}), g({18, 4.4}), 0);
  const Plan b2 = plain.plan(grid, g({2, 3.6}), g({18, 4.4}), 0);
  ASSERT_EQ(a.status, PlanStatus::Found);
  ASSERT_EQ(b2.status, PlanStatus::Found);
  const auto max_offset = [](const Plan& p) {
    double m = 0.0;
    for (const Vec2 q : p.points) {
      if (q.x - Offset.x > 5.0 && q.x - Offset.x < 15.0) m = std::max(m, std::abs(q.y - Offset.y - 4.0));
    }
    return m;
  };
  std::printf("corridor: max offset from the centre line %.2f with the obstacle cost, %.2f without\n",
              max_offset(a), max_offset(b2));
  EXPECT_LE(max_offset(a), 0.15);
  EXPECT_GT(max_offset(b2), max_offset(a));
}

TEST(PathPlanner, SubgoalIsAheadWithinLookaheadAndInLineOfSight) {
  const World world = door_world();
  const OccupancyGrid grid = known_grid(world, {4, 3});
  PathPlanner planner;
  const Plan plan = planner.plan(grid, g({4, 3}), g({14, 9}), 0);
  ASSERT_EQ(plan.status, PlanStatus::Found);
  // Walk the path; at each point ask for a sub-goal (lookahead 2).
  double last_progress = -1.0;
  int asked = 0;
  for (std::size_t k = 0; k < plan.points.size(); k += 3) {
    const Pose2 pose{plan.points[k], 0.0};
    const std::optional<Vec2> sg = planner.subgoal(pose, 2.0);
    ASSERT_TRUE(sg.has_value());
    ++asked;
    EXPECT_LE(distance(*sg, pose.position), 2.0 + 1e-9);
    EXPECT_TRUE(planner.line_of_sight(pose.position, *sg));
    EXPECT_TRUE(world.segment_clear(pose.position - Offset, *sg - Offset, 0.4)) << k;
    // Ahead along the path: its index does not go backwards.
    const auto it = std::find(plan.points.begin(), plan.points.end(), *sg);
    ASSERT_NE(it, plan.points.end());
    const auto idx = static_cast<double>(it - plan.points.begin());
    EXPECT_GE(idx, last_progress);
    last_progress = idx;
    if (k + 1 < plan.points.size()) {
      EXPECT_GT(distance(*sg, pose.position), 0.0);
    }
  }
  EXPECT_GT(asked, 5);
  // Near the door the sub-goal does not cut the corner through the wall.
  const Pose2 before_door{g({6.0, 4.0}), 0.0};
  PathPlanner p2;
  p2.plan(grid, before_door.position, g({10, 3}), 0);
  const std::optional<Vec2> sg = p2.subgoal(before_door, 4.0);
  ASSERT_TRUE(sg.has_value());
  EXPECT_TRUE(world.segment_clear(before_door.position - Offset, *sg - Offset, 0.4));
  // The last sub-goal is the goal itself.
  const Pose2 near_goal{g({13.5, 8.5}), 0.0};
  PathPlanner p3;
  p3.plan(grid, near_goal.position, g({14, 9}), 0);
  EXPECT_EQ(p3.subgoal(near_goal), g({14, 9}));
}

TEST(PathPlanner, ArenaBoundsStopPathsOutsideTheArena) {
  // Only an inner wall across the whole arena is known; the border is not: unknown = free lets the path
  // go round outside the arena unless the bounds say where the arena may be.
  const World inner(std::vector<Box>{{9.9, 0.0, 10.1, 12.0}});
  const OccupancyGrid grid = known_grid(inner, {4, 6});
  PathPlanner open;
  EXPECT_EQ(open.plan(grid, g({4, 6}), g({16, 6}), 0).status, PlanStatus::Found);
  PathPlanner bounded;
  bounded.set_bounds(PlanBounds{g({0, 0}), g({20, 12})});
  EXPECT_EQ(bounded.plan(grid, g({4, 6}), g({16, 6}), 0).status, PlanStatus::Unreachable);
}

TEST(PathPlanner, ReplanPolicy) {
  const World world = door_world();
  OccupancyGrid grid = known_grid(world, {4, 3});
  PathPlanner planner;
  const Pose2 start{g({4, 3}), 0.0};
  const Vec2 goal = g({14, 3});
  EXPECT_EQ(planner.replan_reason(grid, start, goal, 0), ReplanReason::NoPlan);
  PlannerStep s = planner.step(grid, start, goal, 0);
  EXPECT_EQ(s.replanned, ReplanReason::NoPlan);
  EXPECT_EQ(s.status, PlanStatus::Found);
  ASSERT_TRUE(s.subgoal.has_value());
  EXPECT_EQ(planner.replan_reason(grid, start, goal, 1), ReplanReason::None);
  // The period is up, but nothing happened that could give a better path and the robot has moved on along
  // it: keep it; a robot that has not moved (stuck) replans.
  const Pose2 moved{planner.last_plan().points[3], 0.0};
  EXPECT_EQ(planner.replan_reason(grid, moved, goal, 10), ReplanReason::None);
  EXPECT_EQ(planner.replan_reason(grid, start, goal, 10), ReplanReason::Period);
  PathPlannerConfig every_period;
  every_period.period_needs_news = false;
  PathPlanner eager(every_period);
  eager.plan(grid, start.position, goal, 0);
  EXPECT_EQ(eager.replan_reason(grid, moved, goal, 10), ReplanReason::Period);
  {
    // News: a wall cell far from the path is not; one within cost_range of it is; a cleared cell near the
    // way is, a far one is not; so is the robot beside its path, or bounds that moved.
    OccupancyGrid copy = grid;
    PathPlanner p;
    const auto along = [&p] { return Pose2{p.last_plan().points[3], 0.0}; };  // on the path, moved on
    p.plan(copy, start.position, goal, 0);
    copy.set_log_odds(*copy.cell_of(g({4, 10})), 3.0F);
    EXPECT_EQ(p.replan_reason(copy, along(), goal, 10), ReplanReason::None);
    copy.set_log_odds(*copy.cell_of(p.last_plan().points[10] + Vec2{0.0, 0.9}), 3.0F);
    EXPECT_EQ(p.replan_reason(copy, along(), goal, 10), ReplanReason::Period);
    p.plan(copy, start.position, goal, 0);
    EXPECT_EQ(p.replan_reason(copy, along(), goal, 10), ReplanReason::None);
    // Cleared far away (no way through there beats the rest of the path), then a door jamb cleared.
    copy.set_log_odds(*copy.cell_of(g({4, 10})), -1.0F);
    EXPECT_EQ(p.replan_reason(copy, along(), goal, 10), ReplanReason::None);
    ASSERT_EQ(copy.state(*copy.cell_of(g({8.0, 5.1}))), CellState::Occupied);
    copy.set_log_odds(*copy.cell_of(g({8.0, 5.1})), -1.0F);
    EXPECT_EQ(p.replan_reason(copy, along(), goal, 10), ReplanReason::Period);
    p.plan(copy, start.position, goal, 0);
    EXPECT_EQ(p.replan_reason(copy, {along().position + Vec2{0.0, 0.5}, 0.0}, goal, 10), ReplanReason::Period);
    p.set_bounds(PlanBounds{g({0, 0}), g({20, 12})});
    EXPECT_EQ(p.replan_reason(copy, along(), goal, 10), ReplanReason::Period);
    // Kept at cycle 10 (the robot had moved on): the next look is at 20, and the robot must move on again.
    p.set_bounds(std::nullopt);
    p.plan(copy, start.position, goal, 0);
    EXPECT_EQ(p.step(copy, along(), goal, 10).replanned, ReplanReason::None);
    EXPECT_EQ(p.replan_reason(copy, along(), goal, 19), ReplanReason::None);
    EXPECT_EQ(p.replan_reason(copy, along(), goal, 20), ReplanReason::Period);
    EXPECT_EQ(p.replan_reason(copy, {p.last_plan().points[6], 0.0}, goal, 20), ReplanReason::None);
  }
  EXPECT_EQ(planner.replan_reason(grid, start, goal + Vec2{0.0, 0.6}, 1), ReplanReason::GoalMoved);
  EXPECT_EQ(planner.replan_reason(grid, start, goal + Vec2{0.0, 0.4}, 1), ReplanReason::None);
  EXPECT_EQ(planner.replan_reason(grid, {g({4, 6}), 0.0}, goal, 1), ReplanReason::OffPath);
  // A new obstacle on the path 1.5 ahead.
  const Vec2 ahead = planner.last_plan().points[8];
  for (int dy = -1; dy <= 1; ++dy) {
    const CellIndex c = *grid.cell_of(ahead);
    grid.set_log_odds({c.x, c.y + dy}, 3.0F);
  }
  EXPECT_EQ(planner.replan_reason(grid, start, goal, 1), ReplanReason::PathBlocked);
  s = planner.step(grid, start, goal, 1);
  EXPECT_EQ(s.replanned, ReplanReason::PathBlocked);
  ASSERT_EQ(s.status, PlanStatus::Found);
  EXPECT_EQ(planner.replan_reason(grid, start, goal, 2), ReplanReason::None);
  expect_clearance(grid, planner.last_plan(), planner.config().inflation_radius);
  // A re-initialised grid (new geometry) is a new map.
  OccupancyGrid other;
  other.initialise(g({0, 0}));
  EXPECT_EQ(planner.replan_reason(other, start, goal, 2), ReplanReason::NoPlan);
  planner.reset();
  EXPECT_EQ(planner.replan_reason(grid, start, goal, 2), ReplanReason::NoPlan);
}

TEST(PathPlanner, DeferredPlansAreMadeByRunPendingAndEqualTheImmediateOnes) {
  const World world = door_world();
  const OccupancyGrid grid = known_grid(world, {4, 3});
  PathPlannerConfig deferring;
  deferring.defer_plans = true;
  PathPlanner now;
  PathPlanner later(deferring);
  const Pose2 start{g({4, 3}), 0.0};
  const Vec2 goal = g({14, 3});
  // The first step asks for the plan but leaves it for run_pending(): no sub-goal yet.
  const PlannerStep first = later.step(grid, start, goal, 0);
  EXPECT_EQ(first.replanned, ReplanReason::NoPlan);
  EXPECT_FALSE(first.subgoal);
  EXPECT_TRUE(later.plan_pending());
  later.run_pending(grid);
  EXPECT_FALSE(later.plan_pending());
  ASSERT_TRUE(now.step(grid, start, goal, 0).subgoal);
  ASSERT_EQ(later.last_plan().status, PlanStatus::Found);
  EXPECT_EQ(later.last_plan().points, now.last_plan().points);
  EXPECT_EQ(later.last_plan().tick, 0);
  // Kept plans give the same sub-goals.
  const Pose2 moved{now.last_plan().points[3], 0.0};
  const PlannerStep a = now.step(grid, moved, goal, 1);
  const PlannerStep b = later.step(grid, moved, goal, 1);
  EXPECT_EQ(b.replanned, ReplanReason::None);
  ASSERT_TRUE(a.subgoal && b.subgoal);
  EXPECT_EQ(*a.subgoal, *b.subgoal);
  // The goal moves: until run_pending() the old plan's sub-goal stands; a step() runs a forgotten plan
  // itself, first, so nothing is lost if nobody calls run_pending().
  const Vec2 other_goal = g({14, 9});
  const PlannerStep c = later.step(grid, moved, other_goal, 2);
  EXPECT_EQ(c.replanned, ReplanReason::GoalMoved);
  ASSERT_TRUE(c.subgoal);
  EXPECT_EQ(*c.subgoal, *b.subgoal);
  EXPECT_EQ(later.last_plan().requested_goal, goal);
  const PlannerStep d = later.step(grid, moved, other_goal, 3);
  EXPECT_FALSE(later.plan_pending());
  EXPECT_EQ(d.replanned, ReplanReason::None);
  EXPECT_EQ(later.last_plan().requested_goal, other_goal);
  EXPECT_EQ(later.last_plan().tick, 2);
  now.plan(grid, moved.position, other_goal, 2);
  EXPECT_EQ(later.last_plan().points, now.last_plan().points);
  // reset() forgets a pending plan too.
  (void)later.step(grid, moved, goal, 4);
  ASSERT_TRUE(later.plan_pending());
  later.reset();
  EXPECT_FALSE(later.plan_pending());
}

TEST(PathPlanner, DoorFoundOnAMapLearnedFromNoisyIr) {
  const World world = door_world();
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    OccupancyGrid grid;
    Rng rng = Rng::derive(seed, "ir");
    Rng pose_rng = Rng::derive(seed, "pose");
    Tick t = 0;
    const auto observe = [&](const Pose2& truth) {
      const Pose2 est{g(truth.position) + Vec2{pose_rng.normal(0, 0.05), pose_rng.normal(0, 0.05)},
                      truth.heading_rad + pose_rng.normal(0, deg_to_rad(2.0))};
      grid.update(est, world.ir(truth, &rng, 0.1), t++);
    };
    // The robot drives up and down along the dividing wall 1.3 from it, weaving (+-0.4 rad) as a wall
    // follower does, then faces the door (its own pose known to 0.05 and 2 degrees).
    for (int k = 0; k <= 134; ++k) {
      const bool up = k <= 67;
      observe({{6.6, up ? 1.0 + 0.15 * k : 11.05 - 0.15 * (k - 67)},
               (up ? Pi / 2.0 : -Pi / 2.0) + 0.4 * std::sin(k * 0.5)});
    }
    // Seen from the side a door is ambiguous (its jambs sit in the cones, the doorway beyond them may look
    // occupied); from 1.0 in front of it, it is seen open.
    for (int k = 0; k < 20; ++k) observe({{6.9, 6.0}, 0.3 * std::sin(k * 0.6)});
    PathPlanner planner;
    planner.set_bounds(PlanBounds{g({0, 0}), g({20, 12})});  // the border is barely seen: keep the path in
    const Plan& plan = planner.plan(grid, g({4, 3}), g({14, 3}), t);
    ASSERT_EQ(plan.status, PlanStatus::Found) << plan.reason;
    std::printf("learned door map (seed %llu): %d occupied, path %.2f, through the door %s\n",
                static_cast<unsigned long long>(seed), grid.occupied_count(), plan.length,
                passes_door(plan) ? "yes" : "no");
    EXPECT_TRUE(passes_door(plan));
    for (std::size_t k = 1; k < plan.points.size(); ++k) {
      EXPECT_TRUE(world.segment_clear(plan.points[k - 1] - Offset, plan.points[k] - Offset, 0.3)) << k;
    }
  }
}

TEST(PathPlanner, Deterministic) {
  const World world = planner_testing::maze28x14();
  const OccupancyGrid grid = known_grid(world, {3, 3});
  PathPlanner a;
  PathPlanner b;
  const Plan pa = a.plan(grid, g({3, 3}), g({24.5, 10.5}), 0);
  const Plan pb = b.plan(grid, g({3, 3}), g({24.5, 10.5}), 0);
  ASSERT_EQ(pa.status, PlanStatus::Found);
  EXPECT_EQ(pa.points, pb.points);
  EXPECT_EQ(pa.expansions, pb.expansions);
  // Planning again with the same planner gives the same (scratch arrays are reused, not leaked into).
  const Plan pc = a.plan(grid, g({3, 3}), g({24.5, 10.5}), 0);
  EXPECT_EQ(pa.points, pc.points);
}

}  // namespace
}  // namespace tbots::navigation
