// Motor filter, kinematics and collisions, with numbers computed by hand (PROTOCOL.md 5).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/sim_fixtures.hpp"

namespace tbots::sim {
namespace {

using namespace testing;

World one_robot(Vec2 at, double dir_deg = 0.0, Lab lab = empty_lab()) {
  return World(std::move(lab), grid_of({{at, dir_deg}}), exact_parameters(), 1);
}

TEST(Motor, StepResponseIsHalfThreeQuartersSevenEighths) {
  World w = one_robot({5, 7});
  register_and_start(w, 1);
  ASSERT_EQ(w.state(), SimState::Running);
  ASSERT_EQ(w.time(), 0);
  w.set_command(1, drive(0.1, 0.1));
  const double expected_speed[] = {0.05, 0.075, 0.0875};
  double x = 5.0;
  for (const double v : expected_speed) {
    w.step();
    x += v;
    EXPECT_DOUBLE_EQ(w.status(1).pose.position.x, x);
  }
  EXPECT_EQ(w.time(), 3);
}

TEST(Motor, InputClampedOutputNotReclamped) {
  World w = one_robot({5, 7});
  register_and_start(w, 1);
  w.set_command(1, drive(0.3, 0.3));  // clamped to 0.15
  w.step();
  EXPECT_DOUBLE_EQ(w.status(1).pose.position.x, 5.0 + 0.075);
}

TEST(Kinematics, TranslationUsesOldHeadingThenTurns) {
  World w = one_robot({5, 7});
  register_and_start(w, 1);
  w.set_command(1, drive(0.05, 0.15));
  w.step();  // out L 0.025 R 0.075: v 0.05 along heading 0, then turn 0.05
  EXPECT_DOUBLE_EQ(w.status(1).pose.position.x, 5.05);
  EXPECT_DOUBLE_EQ(w.status(1).pose.position.y, 7.0);
  EXPECT_DOUBLE_EQ(w.status(1).pose.heading_rad, 0.05);
  w.step();  // out L 0.0375 R 0.1125: v 0.075 along heading 0.05, turn 0.075
  EXPECT_DOUBLE_EQ(w.status(1).pose.position.x, 5.05 + 0.075 * std::cos(0.05));
  EXPECT_DOUBLE_EQ(w.status(1).pose.position.y, 7.0 + 0.075 * std::sin(0.05));
  EXPECT_DOUBLE_EQ(w.status(1).pose.heading_rad, 0.125);
}

TEST(Kinematics, SpinInPlaceAndSingleWrap) {
  World w = one_robot({5, 7});
  register_and_start(w, 1);
  w.teleport(1, Pose{{5, 7}, 3.1});
  w.set_command(1, drive(-0.1, 0.1));
  w.step();  // rot = 0.05 - (-0.05) = 0.1 -> 3.2 > pi -> 3.2 - 2 pi
  EXPECT_DOUBLE_EQ(w.status(1).pose.position.x, 5.0);
  EXPECT_DOUBLE_EQ(w.status(1).pose.position.y, 7.0);
  EXPECT_DOUBLE_EQ(w.status(1).pose.heading_rad, 3.1 + 0.1 - 2 * Pi);
}

TEST(Collision, WallCancelsTranslationKeepsRotationCountsOncePerEpisode) {
  World w = one_robot({27.4, 7});  // 0.6 from the border x = 28
  register_and_start(w, 1);
  w.set_command(1, drive(0.1, 0.15));
  w.step();  // v 0.0625, rot 0.025: next x 27.4625 (0.5375 from the border): moves
  EXPECT_DOUBLE_EQ(w.status(1).pose.position.x, 27.4625);
  EXPECT_FALSE(*w.frame(1)->collision);
  w.step();  // v 0.09375 -> next x > 27.5: collision, stays, turns by 0.0375
  EXPECT_DOUBLE_EQ(w.status(1).pose.position.x, 27.4625);
  EXPECT_DOUBLE_EQ(w.status(1).pose.position.y, 7.0);
  EXPECT_DOUBLE_EQ(w.status(1).pose.heading_rad, 0.025 + 0.0375);
  EXPECT_TRUE(*w.frame(1)->collision);
  EXPECT_EQ(w.collisions(1), 1);
  ASSERT_EQ(w.events().size(), 1U);
  EXPECT_EQ(w.events()[0].kind, EventKind::CollisionStarted);
  EXPECT_TRUE(w.events()[0].wall);
  for (int i = 0; i < 5; ++i) w.step();  // keeps pushing: the same episode
  EXPECT_EQ(w.collisions(1), 1);
  EXPECT_EQ(w.status(1).score.score, 2);  // no targets: initial 100*(0-1)+100 = 0, + 2 per wall episode
}

TEST(Collision, NewEpisodeAfterBackingOff) {
  World w = one_robot({27.4, 7});
  register_and_start(w, 1);
  w.set_command(1, drive(0.15, 0.15));
  for (int i = 0; i < 3; ++i) w.step();
  EXPECT_EQ(w.collisions(1), 1);
  w.set_command(1, drive(-0.15, -0.15));
  for (int i = 0; i < 10; ++i) w.step();
  EXPECT_FALSE(*w.frame(1)->collision);
  w.set_command(1, drive(0.15, 0.15));
  for (int i = 0; i < 30; ++i) w.step();
  EXPECT_TRUE(*w.frame(1)->collision);
  EXPECT_EQ(w.collisions(1), 2);
}

World two_robots(GridPosition a, GridPosition b) {
  return World(empty_lab(), grid_of({a, b}), exact_parameters(), 1);
}

TEST(Collision, RobotRobotOnlyTheOneMovingTowardsIsBlamed) {
  World w = two_robots({{10, 7}, 0.0}, {{11.1, 7}, 0.0});
  register_and_start(w, 2);
  w.set_command(1, drive(0.15, 0.15));
  w.step();  // next 10.075: centres 1.025 apart
  EXPECT_DOUBLE_EQ(w.status(1).pose.position.x, 10.075);
  w.step();  // next 10.1875: 0.9125 < 1 -> robot 1 flagged, robot 2 (not moving) not
  EXPECT_DOUBLE_EQ(w.status(1).pose.position.x, 10.075);
  EXPECT_TRUE(*w.frame(1)->collision);
  EXPECT_FALSE(*w.frame(2)->collision);
  EXPECT_EQ(w.collisions(1), 1);
  EXPECT_EQ(w.collisions(2), 0);
  ASSERT_EQ(w.events().size(), 1U);
  EXPECT_TRUE(w.events()[0].robot);
  EXPECT_FALSE(w.events()[0].wall);
}

TEST(Collision, RobotRobotReversingTowardsIsBlamed) {
  // Robot 1 faces west (pi) and reverses east towards robot 2: alpha = |0 - pi| = pi, v < 0 -> blamed.
  World w = two_robots({{10, 7}, 180.0}, {{11.1, 7}, 0.0});
  register_and_start(w, 2);
  w.set_command(1, drive(-0.15, -0.15));
  w.step();
  w.step();
  EXPECT_TRUE(*w.frame(1)->collision);
  EXPECT_FALSE(*w.frame(2)->collision);
  EXPECT_NEAR(w.status(1).pose.position.x, 10.075, 1e-12);
}

TEST(Collision, RobotMovingAwayIsNotBlamed) {
  // Robot 1 drives west, away from robot 2 right behind it (next centres 0.875 apart).
  World w = two_robots({{10, 7}, 180.0}, {{10.8, 7}, 0.0});
  register_and_start(w, 2);
  w.set_command(1, drive(0.15, 0.15));
  w.step();
  EXPECT_FALSE(*w.frame(1)->collision);
  EXPECT_LT(w.status(1).pose.position.x, 10.0);
}

TEST(Collision, StoppedAndFinishedRobotsDoNotMove) {
  World w = one_robot({5, 7});
  register_all(w, 1);
  w.set_command(1, drive(0.15, 0.15));
  for (int i = 0; i < 3; ++i) w.step();  // never started
  EXPECT_EQ(w.status(1).state, RobotState::Stopped);
  EXPECT_DOUBLE_EQ(w.status(1).pose.position.x, 5.0);
  w.start();
  w.step();
  w.step();
  EXPECT_GT(w.status(1).pose.position.x, 5.0);
  RobotCommand end;
  end.end_led = true;
  w.set_command(1, end);
  w.step();
  EXPECT_EQ(w.status(1).state, RobotState::Finished);
  const double x = w.status(1).pose.position.x;
  w.step();
  w.step();
  EXPECT_DOUBLE_EQ(w.status(1).pose.position.x, x);
}

}  // namespace
}  // namespace tbots::sim
