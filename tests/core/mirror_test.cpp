#include "tbots/core/mirror.hpp"

#include <gtest/gtest.h>

namespace tbots {
namespace {

double signed_area(const std::vector<Vec2>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 u = p[i];
    const Vec2 v = p[(i + 1) % p.size()];
    a += u.x * v.y - v.x * u.y;
  }
  return a / 2.0;
}

Lab small_lab() {
  Lab lab;
  lab.width = 28.0;
  lab.height = 14.0;
  lab.beacons = {Beacon{{20.0, 3.0}, 2.0}};
  lab.targets = {Target{{20.0, 3.0}, 2.0}, Target{{2.0, 7.0}, 1.5}};
  lab.walls = {Wall{1.0, {{10.0, 1.0}, {12.0, 1.0}, {11.0, 4.0}}}};  // counter-clockwise, as loaded
  return lab;
}

TEST(MirrorAxes, ParsesXYAndBothAndNothingElse) {
  ASSERT_TRUE(parse_mirror_axes("x"));
  EXPECT_TRUE(parse_mirror_axes("x")->x);
  EXPECT_FALSE(parse_mirror_axes("x")->y);
  EXPECT_FALSE(parse_mirror_axes("y")->x);
  EXPECT_TRUE(parse_mirror_axes("y")->y);
  EXPECT_TRUE(parse_mirror_axes("xy")->x && parse_mirror_axes("xy")->y);
  for (const char* bad : {"", "z", "yx", "xx", "X", "x "}) EXPECT_FALSE(parse_mirror_axes(bad)) << bad;
}

TEST(MirrorLab, XMirrorMovesEverythingAcrossTheVerticalCentreLineAndKeepsWallsCounterClockwise) {
  const Lab m = mirrored(small_lab(), {true, false});
  EXPECT_EQ(m.beacons[0].position, (Vec2{8.0, 3.0}));
  EXPECT_DOUBLE_EQ(m.beacons[0].height, 2.0);
  EXPECT_EQ(m.targets[0].position, (Vec2{8.0, 3.0}));
  EXPECT_EQ(m.targets[1].position, (Vec2{26.0, 7.0}));
  EXPECT_DOUBLE_EQ(m.targets[1].radius, 1.5);
  ASSERT_EQ(m.walls.size(), 1U);
  EXPECT_EQ(m.walls[0].corners, (std::vector<Vec2>{{17.0, 4.0}, {16.0, 1.0}, {18.0, 1.0}}));
  EXPECT_GT(signed_area(m.walls[0].corners), 0.0);
  EXPECT_DOUBLE_EQ(m.walls[0].height, 1.0);
}

TEST(MirrorLab, YMirrorAndBothAxes) {
  const Lab y = mirrored(small_lab(), {false, true});
  EXPECT_EQ(y.beacons[0].position, (Vec2{20.0, 11.0}));
  EXPECT_EQ(y.walls[0].corners, (std::vector<Vec2>{{11.0, 10.0}, {12.0, 13.0}, {10.0, 13.0}}));
  EXPECT_GT(signed_area(y.walls[0].corners), 0.0);
  const Lab xy = mirrored(small_lab(), {true, true});  // a half turn: the corner order stays
  EXPECT_EQ(xy.targets[0].position, (Vec2{8.0, 11.0}));
  EXPECT_EQ(xy.walls[0].corners, (std::vector<Vec2>{{18.0, 13.0}, {16.0, 13.0}, {17.0, 10.0}}));
  EXPECT_GT(signed_area(xy.walls[0].corners), 0.0);
  const Lab twice = mirrored(mirrored(small_lab(), {true, false}), {true, false});
  EXPECT_EQ(twice.walls[0].corners, small_lab().walls[0].corners);
}

TEST(MirrorGrid, PositionsAndHeadingsFaceTheMirroredWay) {
  const Grid grid{{{{3.0, 7.0}, 0.0}, {{2.0, 4.0}, -90.0}, {{4.0, 10.0}, 30.0}, {{1.0, 1.0}, -180.0}}};
  const Lab lab = small_lab();
  const Grid x = mirrored(grid, lab, {true, false});
  EXPECT_EQ(x.positions[0].position, (Vec2{25.0, 7.0}));
  EXPECT_DOUBLE_EQ(x.positions[0].dir_deg, -180.0);  // east becomes west
  EXPECT_DOUBLE_EQ(x.positions[1].dir_deg, -90.0);   // south stays south
  EXPECT_DOUBLE_EQ(x.positions[2].dir_deg, 150.0);
  EXPECT_DOUBLE_EQ(x.positions[3].dir_deg, 0.0);
  const Grid y = mirrored(grid, lab, {false, true});
  EXPECT_EQ(y.positions[1].position, (Vec2{2.0, 10.0}));
  EXPECT_DOUBLE_EQ(y.positions[1].dir_deg, 90.0);  // south becomes north
  EXPECT_DOUBLE_EQ(y.positions[2].dir_deg, -30.0);
  EXPECT_DOUBLE_EQ(y.positions[3].dir_deg, -180.0);
  const Grid xy = mirrored(grid, lab, {true, true});
  EXPECT_EQ(xy.positions[2].position, (Vec2{24.0, 4.0}));
  EXPECT_DOUBLE_EQ(xy.positions[2].dir_deg, -150.0);
  EXPECT_DOUBLE_EQ(xy.positions[0].dir_deg, -180.0);
}

}  // namespace
}  // namespace tbots
