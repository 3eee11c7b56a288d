#include "tbots/oracle/oracle.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tbots/core/angles.hpp"
#include "tbots/core/mirror.hpp"
#include "tbots/protocol/lab_files.hpp"

namespace tbots::oracle {
namespace {

Lab empty_lab(double w, double h) {
  Lab lab;
  lab.width = w;
  lab.height = h;
  return lab;
}

Wall box(double x0, double y0, double x1, double y1, double height = 3.0) {
  return Wall{height, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

TEST(Oracle, OpenRoomIsTheStraightLineToTheDiscEdge) {
  const Lab lab = empty_lab(10, 10);
  const RobotBound b = robot_lower_bound(lab, {1, 5}, 0.0, Target{{8, 5}, 2.0});
  ASSERT_TRUE(b.reachable);
  EXPECT_NEAR(b.path_length, 7.0 - 1.5, 1e-9);
  EXPECT_NEAR(b.initial_turn_rad, 0.0, 1e-9);
  EXPECT_EQ(b.cycles, 37);  // ceil(5.5 / 0.15) = ceil(36.67)
}

TEST(Oracle, FacingAwayAddsTheTurnInPlace) {
  const Lab lab = empty_lab(10, 10);
  const RobotBound b = robot_lower_bound(lab, {1, 5}, Pi, Target{{8, 5}, 2.0});
  ASSERT_TRUE(b.reachable);
  EXPECT_NEAR(b.initial_turn_rad, Pi, 1e-9);
  EXPECT_EQ(b.cycles, 48);  // ceil(36.67 + pi / 0.3 = 47.14)
}

TEST(Oracle, StartInsideTheTargetCostsNothing) {
  const RobotBound b = robot_lower_bound(empty_lab(10, 10), {8, 5.5}, 0.0, Target{{8, 5}, 2.0});
  ASSERT_TRUE(b.reachable);
  EXPECT_EQ(b.cycles, 0);
}

TEST(Oracle, OverAWallTopMatchesTheTangentArcPath) {
  // A thin wall from the bottom border up to y = 7: the path goes over it, wrapping both top corners.
  Lab lab = empty_lab(10, 10);
  lab.walls.push_back(box(4.9, 0, 5.1, 7));
  const Vec2 p{2, 2};
  const Vec2 g{8, 2};
  const Vec2 a{4.9, 7};
  const double r = 0.5;
  const double d = distance(p, a);
  const double tangent = std::sqrt(d * d - r * r);
  const double arc = angle_of(a - p) + std::asin(r / d);  // heading at the tangent point, down to 0 at the top
  const double exact = 2.0 * tangent + 2.0 * r * arc + 0.2 - 1.5;
  const RobotBound b = robot_lower_bound(lab, p, angle_of(a - p), Target{g, 2.0});
  ASSERT_TRUE(b.reachable);
  EXPECT_NEAR(b.path_length, exact, 0.03);
  EXPECT_GE(b.path.size(), 4U);
}

TEST(Oracle, EnclosedTargetIsUnreachable) {
  Lab lab = empty_lab(20, 10);
  lab.walls.push_back(box(10, 2, 10.5, 8));
  lab.walls.push_back(box(15.5, 2, 16, 8));
  lab.walls.push_back(box(10, 1.5, 16, 2));
  lab.walls.push_back(box(10, 8, 16, 8.5));
  const RobotBound b = robot_lower_bound(lab, {2, 5}, 0.0, Target{{13, 5}, 2.0});
  EXPECT_FALSE(b.reachable);
}

TEST(Oracle, GapNarrowerThanTheRobotBlocks) {
  Lab lab = empty_lab(20, 10);
  lab.walls.push_back(box(10, 0, 10.5, 4.6));
  lab.walls.push_back(box(10, 5.5, 10.5, 10));  // gap 0.9 < 1.0
  EXPECT_FALSE(robot_lower_bound(lab, {2, 5}, 0.0, Target{{16, 5}, 2.0}).reachable);
  lab.walls.back() = box(10, 5.7, 10.5, 10);  // gap 1.1
  EXPECT_TRUE(robot_lower_bound(lab, {2, 5}, 0.0, Target{{16, 5}, 2.0}).reachable);
}

TEST(Oracle, TeamBoundIsTheSlowestRobot) {
  Lab lab = empty_lab(20, 10);
  lab.targets.push_back(Target{{16, 5}, 2.0});
  Grid grid;
  grid.positions = {{{10, 5}, 0.0}, {{2, 5}, 0.0}, {{2, 5}, 180.0}};
  const TeamBound t = team_lower_bound(lab, grid);
  ASSERT_EQ(t.robots.size(), 3U);
  ASSERT_TRUE(t.team_cycles.has_value());
  EXPECT_EQ(*t.team_cycles, t.robots[2].cycles);
  EXPECT_GT(t.robots[2].cycles, t.robots[1].cycles);
  EXPECT_EQ(team_lower_bound(lab, grid, 1).robots.size(), 1U);
}

TEST(Oracle, AMirroredMazeHasTheSameBound) {
  // The project's default maze about each axis and both: the same walls, so the same distances. (The
  // corner discretisation is not mirror-symmetric, hence a small tolerance on the lengths.)
  const auto lab = protocol::load_lab(std::string(TBOTS_CONFIG_DIR) + "/labs/tbots-default-lab.xml");
  const auto grid = protocol::load_grid(std::string(TBOTS_CONFIG_DIR) + "/labs/tbots-default-grid.xml");
  ASSERT_TRUE(lab.ok() && grid.ok());
  const TeamBound original = team_lower_bound(*lab, *grid);
  ASSERT_TRUE(original.team_cycles.has_value());
  for (const MirrorAxes axes : {MirrorAxes{true, false}, MirrorAxes{false, true}, MirrorAxes{true, true}}) {
    const TeamBound m = team_lower_bound(mirrored(*lab, axes), mirrored(*grid, *lab, axes));
    ASSERT_EQ(m.robots.size(), original.robots.size());
    ASSERT_TRUE(m.team_cycles.has_value());
    EXPECT_NEAR(static_cast<double>(*m.team_cycles), static_cast<double>(*original.team_cycles), 1.0);
    for (std::size_t k = 0; k < m.robots.size(); ++k) {
      EXPECT_NEAR(m.robots[k].path_length, original.robots[k].path_length, 0.02) << "robot " << k + 1;
      EXPECT_NEAR(m.robots[k].initial_turn_rad, original.robots[k].initial_turn_rad, 1e-9)
          << "robot " << k + 1;
    }
  }
}

TEST(Oracle, TheWalledInStressMazeHasNoWayIn) {
  // config/labs/tbots-walled-in-lab.xml: the default maze with the target room closed, so that the speed
  // bar's matches run all 1800 cycles. No robot may have a way in, else the stress case is not one.
  const auto lab = protocol::load_lab(std::string(TBOTS_CONFIG_DIR) + "/labs/tbots-walled-in-lab.xml");
  const auto grid = protocol::load_grid(std::string(TBOTS_CONFIG_DIR) + "/labs/tbots-default-grid.xml");
  ASSERT_TRUE(lab.ok()) << lab.error().message();
  ASSERT_TRUE(grid.ok()) << grid.error().message();
  EXPECT_EQ(lab->walls.size(), 10U);
  const TeamBound bound = team_lower_bound(*lab, *grid);
  ASSERT_EQ(bound.robots.size(), 5U);
  EXPECT_FALSE(bound.team_cycles.has_value());
  for (std::size_t k = 0; k < bound.robots.size(); ++k) EXPECT_FALSE(bound.robots[k].reachable) << k + 1;
}

}  // namespace
}  // namespace tbots::oracle
