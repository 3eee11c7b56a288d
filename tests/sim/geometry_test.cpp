#include <gtest/gtest.h>

#include "sim/sim_fixtures.hpp"
#include "tbots/sim/lab_geometry.hpp"

namespace tbots::sim {
namespace {

using testing::empty_lab;
using testing::rect;

TEST(LabGeometry, EdgeDistanceIncludesBorderAndWalls) {
  Lab lab = empty_lab();
  lab.walls.push_back(rect(10, 5, 11, 9));
  const LabGeometry g(lab);
  EXPECT_DOUBLE_EQ(g.edge_distance({27.4, 7}), 28.0 - 27.4);  // border
  EXPECT_DOUBLE_EQ(g.edge_distance({9.4, 7}), 0.6);           // face x = 10
  EXPECT_DOUBLE_EQ(g.edge_distance({9, 4}), std::sqrt(2.0));  // corner (10, 5)
  // Edge distance, not "inside": the centre of the wall is 0.5 from its faces x = 10 and x = 11.
  EXPECT_DOUBLE_EQ(g.edge_distance({10.5, 7}), 0.5);
}

TEST(LabGeometry, RayHitsFirstFaceOfAnyHeightOrAtLeastMinHeight) {
  Lab lab = empty_lab();
  lab.walls.push_back(rect(10, 5, 11, 9, 1.0));
  lab.walls.push_back(rect(15, 5, 16, 9, 3.0));
  const LabGeometry g(lab);
  EXPECT_DOUBLE_EQ(*g.ray_distance({8, 7}, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(*g.ray_distance({8, 7}, 0.0, 2.0), 7.0);   // the low wall is skipped
  EXPECT_DOUBLE_EQ(*g.ray_distance({8, 7}, 0.0, 3.0), 7.0);   // equal height counts
  EXPECT_DOUBLE_EQ(*g.ray_distance({8, 7}, 0.0, 4.0), 20.0);  // only the border (height 4)
  EXPECT_FALSE(g.ray_distance({8, 7}, 0.0, 4.5).has_value());
  EXPECT_DOUBLE_EQ(*g.ray_distance({8, 7}, Pi), 8.0);
  EXPECT_DOUBLE_EQ(*g.ray_distance({8, 7}, 3.0 * Pi), 8.0);  // normalised
}

TEST(LabGeometry, CornerDistanceOnlyInsideTheCone) {
  Lab lab = empty_lab();
  lab.walls.push_back(rect(12, 7.3, 12.2, 7.5));
  const LabGeometry g(lab);
  const auto d = g.corner_distance({10.5, 7}, 0.0, Pi / 6);
  ASSERT_TRUE(d.has_value());
  EXPECT_DOUBLE_EQ(*d, std::sqrt(1.5 * 1.5 + 0.3 * 0.3));
  EXPECT_FALSE(g.corner_distance({10.5, 7}, Pi / 2, Pi / 6).has_value());
}

TEST(LabGeometry, DirectionToSameXIsPlusOrMinusHalfPi) {
  EXPECT_DOUBLE_EQ(direction_to({1, 1}, {1, 3}), Pi / 2);
  EXPECT_DOUBLE_EQ(direction_to({1, 1}, {1, 0}), -Pi / 2);
  EXPECT_DOUBLE_EQ(direction_to({1, 1}, {1, 1}), -Pi / 2);
  EXPECT_DOUBLE_EQ(direction_to({0, 0}, {-1, 0}), Pi);
}

TEST(LabGeometry, PathDistanceStraightAndAroundAWall) {
  Lab lab = empty_lab();
  lab.walls.push_back(rect(10, 0, 11, 10));
  const LabGeometry g(lab);
  EXPECT_DOUBLE_EQ(*g.path_distance({2, 12}, {8, 12}), 6.0);
  const auto around = g.path_distance({5, 5}, {16, 5});
  ASSERT_TRUE(around.has_value());
  // Must go over the wall top (y = 10) with clearance: longer than the detour through (10, 10.5), (11, 10.5).
  const double lower_bound =
      distance(Vec2{5, 5}, Vec2{10, 10.5}) + 1.0 + distance(Vec2{11, 10.5}, Vec2{16, 5});
  EXPECT_GT(*around, lower_bound);
  EXPECT_LT(*around, lower_bound + 1.0);
}

}  // namespace
}  // namespace tbots::sim
