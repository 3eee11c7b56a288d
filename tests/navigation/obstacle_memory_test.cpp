#include "tbots/navigation/obstacle_memory.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "navigation/test_world.hpp"

namespace tbots::navigation {
namespace {

IrReadings only(int sensor, double value) {
  IrReadings ir{};
  ir[static_cast<std::size_t>(sensor)] = value;
  return ir;
}

TEST(ObstacleMemory, PlacesPointOnSensorAxisInGpsFrame) {
  ObstacleMemory m;
  m.add_readings({{100, 50}, Pi / 2}, only(0, 2.5), 1);  // facing +y, obstacle 0.4 from the sensor
  ASSERT_EQ(m.points().size(), 1U);
  EXPECT_NEAR(m.points()[0].position.x, 100.0, 1e-12);
  EXPECT_NEAR(m.points()[0].position.y, 50.9, 1e-12);  // 0.5 perimeter + 0.4
  m.add_readings({{100, 50}, 0.0}, only(1, 2.0), 2);   // sensor 1 at +60 degrees, d = 0.5
  ASSERT_EQ(m.points().size(), 2U);
  EXPECT_NEAR(m.points()[1].position.x, 100.0 + std::cos(Pi / 3), 1e-12);
  EXPECT_NEAR(m.points()[1].position.y, 50.0 + std::sin(Pi / 3), 1e-12);
}

TEST(ObstacleMemory, ATeammatesReadingExpiresSoonerThanAWall) {
  ObstacleMemoryConfig c;
  c.max_age = 100;
  c.teammate_max_age = 10;
  ObstacleMemory m(c);
  IrReadings ir{};
  ir[0] = 2.5;  // a wall 0.4 ahead
  ir[3] = 2.0;  // a teammate 0.5 behind
  std::array<bool, NumIr> teammate{};
  teammate[3] = true;
  m.add_readings({{0, 0}, 0.0}, ir, 1, teammate);
  ASSERT_EQ(m.points().size(), 2U);
  m.expire(11);
  EXPECT_EQ(m.points().size(), 2U);
  m.expire(12);
  ASSERT_EQ(m.points().size(), 1U);
  EXPECT_NEAR(m.points()[0].position.x, 0.9, 1e-12);  // the wall stays
  EXPECT_EQ(m.points()[0].sensor, 0);
  m.expire(101);
  EXPECT_EQ(m.points().size(), 1U);
  m.expire(102);
  EXPECT_TRUE(m.points().empty());
  // A wall reading that merges into a teammate's point makes it a wall point (and the other way round).
  m.add_readings({{0, 0}, 0.0}, only(0, 2.5), 200, teammate = {true, false, false, false});
  m.add_readings({{0, 0}, 0.0}, only(0, 2.5), 201);
  m.expire(250);
  EXPECT_EQ(m.points().size(), 1U);
}

TEST(ObstacleMemory, LowAndNegativeValuesPlaceNothing) {
  ObstacleMemory m;
  for (const double v : {2.0, 1.0, 0.5, 0.2, 0.0, -0.1}) m.add_readings({{0, 0}, 0.0}, only(0, v), 1);
  for (const double v : {0.8, 0.5, 0.2, 0.0, -0.1}) m.add_readings({{0, 0}, 0.0}, only(1, v), 1);
  EXPECT_TRUE(m.points().empty());
  m.add_readings({{0, 0}, 0.0}, only(0, 1000.0), 1);  // clipped at max_value 20 -> d = 0.05
  ASSERT_EQ(m.points().size(), 1U);
  EXPECT_NEAR(m.points()[0].position.x, 0.55, 1e-12);
}

TEST(ObstacleMemory, PointsExpireAndRepeatedReadingsMerge) {
  ObstacleMemoryConfig c;
  c.max_age = 10;
  ObstacleMemory m(c);
  for (Tick t = 0; t < 5; ++t) m.add_readings({{0, 0}, 0.0}, only(0, 2.5), t);
  EXPECT_EQ(m.points().size(), 1U);
  EXPECT_EQ(m.points()[0].seen, 4);
  m.expire(14);
  EXPECT_EQ(m.points().size(), 1U);
  m.expire(15);
  EXPECT_TRUE(m.points().empty());
}

TEST(ObstacleMemory, NewReadingClearsAPointThatMovedAway) {
  ObstacleMemory m;
  m.add_readings({{0, 0}, 0.0}, only(0, 2.5), 1);  // another robot 0.4 ahead
  ASSERT_EQ(m.points().size(), 1U);
  m.add_readings({{0, 0}, 0.0}, only(0, 0.3), 2);  // now nothing within ~2: the old point must go
  EXPECT_TRUE(m.points().empty());
  m.add_readings({{0, 0}, 0.0}, only(1, 2.0), 3);  // left sensor: 0.5
  m.add_readings({{0, 0}, 0.0}, only(1, 1.8), 4);  // slightly farther: within the noise margin, kept
  ASSERT_FALSE(m.points().empty());
  EXPECT_EQ(
      std::count_if(m.points().begin(), m.points().end(), [](const ObstaclePoint& p) { return p.seen >= 3; }),
      static_cast<long>(m.points().size()));
  m.add_readings({{0, 0}, Pi / 2}, only(0, 0.3), 5);  // looking elsewhere clears nothing
  EXPECT_FALSE(m.points().empty());
  m.add_readings({{0, 0}, 0.0}, only(1, 0.3), 6);  // the left cone is empty now
  EXPECT_TRUE(m.points().empty());
}

TEST(ObstacleMemory, PointsInsideTheRobotBodyAreDropped) {
  ObstacleMemory m;
  m.add_readings({{0, 0}, 0.0}, only(0, 2.5), 1);  // point at (0.9, 0)
  ASSERT_EQ(m.points().size(), 1U);
  m.add_readings({{0.6, 0}, 0.0}, IrReadings{}, 2);  // the centre is now 0.3 from it: impossible
  EXPECT_TRUE(m.points().empty());
}

TEST(ObstacleMemory, CapacityDropsOldest) {
  ObstacleMemoryConfig c;
  c.max_points = 3;
  c.clear_free_space = false;
  ObstacleMemory m(c);
  for (int i = 0; i < 5; ++i) m.add_readings({{0, static_cast<double>(i)}, 0.0}, only(0, 2.5), i);
  ASSERT_EQ(m.points().size(), 3U);
  EXPECT_EQ(m.points()[0].seen, 2);
}

TEST(ObstacleMemory, FreeDirectionQueries) {
  ObstacleMemory m;
  m.add_readings({{0, 0}, Pi}, only(3, 1.0), 1);  // back sensor at 180 degrees: point at (1.5, 0)
  EXPECT_NEAR(m.free_distance({0, 0}, 0.0, 5.0, 0.5), 1.0, 1e-9);
  EXPECT_FALSE(m.is_free({0, 0}, 0.0, 3.0, 0.5));
  EXPECT_TRUE(m.is_free({0, 0}, 0.0, 0.9, 0.5));
  EXPECT_TRUE(m.is_free({0, 0}, Pi / 2, 5.0, 0.5));
  EXPECT_TRUE(m.is_free({0, 0}, Pi, 5.0, 0.5));  // opposite side
  // Passing beside it: lateral offset 0.6 > clearance 0.5.
  EXPECT_TRUE(m.is_free({0, 0}, std::asin(0.51 / 1.5), 5.0, 0.5));
  EXPECT_FALSE(m.is_free({0, 0}, std::asin(0.49 / 1.5), 5.0, 0.5));
  const auto n = m.nearest({0, 0});
  ASSERT_TRUE(n.has_value());
  EXPECT_NEAR(n->position.x, 1.5, 1e-9);
  EXPECT_FALSE(m.nearest({0, 0}, 1.4).has_value());
  EXPECT_EQ(m.points_within({0, 0}, 1.6).size(), 1U);
  EXPECT_TRUE(m.points_within({0, 0}, 1.4).empty());
}

TEST(ObstacleMemory, FrontReadingGoesToTheConeEdgeOfTheCloserSide) {
  ObstacleMemoryConfig c;
  c.front_edge_placement = true;
  ObstacleMemory m(c);
  IrReadings ir{};
  ir[0] = 2.5;  // d = 0.4
  ir[1] = 1.5;  // left closer than right
  ir[2] = 0.3;
  m.add_readings({{0, 0}, 0.0}, ir, 1);
  bool found = false;
  for (const ObstaclePoint& p : m.points()) {
    if (p.sensor != 0) continue;
    found = true;
    EXPECT_NEAR(p.position.x, 0.5 + 0.4 * std::cos(Pi / 6), 1e-12);
    EXPECT_NEAR(p.position.y, 0.4 * std::sin(Pi / 6), 1e-12);
  }
  EXPECT_TRUE(found);
  m.clear();
  ir[2] = 1.5;  // both sides alike: a wall ahead, on the axis
  m.add_readings({{0, 0}, 0.0}, ir, 2);
  for (const ObstaclePoint& p : m.points()) {
    if (p.sensor == 0) {
      EXPECT_NEAR(p.position.y, 0.0, 1e-12);
    }
  }
}

TEST(ObstacleMemory, ArcModePlacesThreePoints) {
  ObstacleMemoryConfig c;
  c.arc_points = 3;
  ObstacleMemory m(c);
  m.add_readings({{0, 0}, 0.0}, only(0, 2.5), 1);
  EXPECT_EQ(m.points().size(), 3U);
}

TEST(ObstacleMemory, WallSeenWhileDrivingAlongItStaysOutsideTheRobotPath) {
  // Drive along a wall at y = 1 (centre at y = 0): every stored point must lie on or in front of the wall
  // (axis placement is conservative, at most a little inside), and the path along x stays free.
  using testing::TestWorld;
  std::vector<testing::Segment> walls =
      testing::block(-10, -8, 40, 8);  // far border (the simulator's always exists)
  walls.push_back({{-5, 1}, {20, 1}});
  TestWorld world(walls, {{0, 0}, 0.0}, testing::WorldConfig{}, 1);
  ObstacleMemory m;
  for (Tick t = 0; t < 60; ++t) {
    world.step({0.1, 0.1});
    IrReadings ir{};
    for (int i = 0; i < NumIr; ++i) ir[static_cast<std::size_t>(i)] = world.ir_value(i);
    m.add_readings(world.truth(), ir, t);
  }
  ASSERT_FALSE(m.points().empty());
  for (const ObstaclePoint& p : m.points()) {
    EXPECT_LE(p.position.y, 1.0 + 1e-9);
    EXPECT_GT(p.position.y, 0.55);
  }
  EXPECT_TRUE(m.is_free(world.truth().position, 0.0, 3.0, 0.5));
  EXPECT_FALSE(m.is_free(world.truth().position, Pi / 2, 3.0, 0.5));
}

TEST(ObstacleMemory, ConfigValidation) {
  ObstacleMemoryConfig c;
  EXPECT_TRUE(c.validate().ok());
  c.arc_points = 2;
  EXPECT_FALSE(c.validate().ok());
  c = {};
  c.min_value[2] = 0.0;
  EXPECT_FALSE(c.validate().ok());
}

}  // namespace
}  // namespace tbots::navigation
