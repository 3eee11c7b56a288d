#include "tbots/agent/point_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tbots::agent {
namespace {

// Exact kinematics of the simulator without noise (PROTOCOL.md 5.2, 5.3).
struct Unicycle {
  navigation::Pose2 pose;
  double out_l = 0.0;
  double out_r = 0.0;
  void step(navigation::MotorCommand c) {
    out_l = 0.5 * c.left + 0.5 * out_l;
    out_r = 0.5 * c.right + 0.5 * out_r;
    const double v = (out_l + out_r) / 2.0;
    pose.position += unit(pose.heading_rad) * v;
    pose.heading_rad = wrap_pi(pose.heading_rad + out_r - out_l);
  }
};

TEST(PointTracker, ReachesASpotAndStaysWithinTolerance) {
  Unicycle u{{{0, 0}, 2.0}};
  const Vec2 goal{1.2, -0.7};
  for (int i = 0; i < 300; ++i) u.step(track_point(u.pose, goal, 0.06, {}));
  EXPECT_LT(distance(u.pose.position, goal), 0.15);
}

TEST(PointTracker, PowersNeverExceedTheCap) {
  const auto c = track_point({{0, 0}, 0.0}, {10, 3}, 0.06, {});
  EXPECT_LE(std::abs(c.left), 0.06 + 1e-12);
  EXPECT_LE(std::abs(c.right), 0.06 + 1e-12);
}

TEST(PointTracker, HeadingErrorsWithinTheDeadbandAreLeftAlone) {
  PointTrackerConfig c;
  c.heading_deadband_rad = 0.06;
  // The goal 0.05 rad to the left, 5 ahead: no turn, straight on at the cap.
  const auto small = track_point({{0, 0}, 0.0}, unit(0.05) * 5.0, 0.15, {}, c);
  EXPECT_DOUBLE_EQ(small.left, small.right);
  EXPECT_NEAR(small.left, 0.15 * std::cos(0.05), 1e-12);
  // 0.3 rad, 0.2 away (forward 0.5 * 0.2, times cos 0.3; a cap of 0.5 does not scale it): the turn is the
  // gain times what exceeds the deadband, 0.6 * 0.24; without the deadband, times the whole error.
  const auto large = track_point({{0, 0}, 0.0}, unit(0.3) * 0.2, 0.5, {}, c);
  EXPECT_NEAR(large.right - large.left, 0.6 * (0.3 - 0.06), 1e-12);
  EXPECT_NEAR((large.right + large.left) / 2.0, 0.1 * std::cos(0.3), 1e-12);
  const auto plain = track_point({{0, 0}, 0.0}, unit(0.3) * 0.2, 0.5, {}, PointTrackerConfig{});
  EXPECT_NEAR(plain.right - plain.left, 0.6 * 0.3, 1e-12);
  // The same to the right.
  const auto mirrored = track_point({{0, 0}, 0.0}, unit(-0.3) * 0.2, 0.5, {}, c);
  EXPECT_NEAR(mirrored.right - mirrored.left, -0.6 * (0.3 - 0.06), 1e-12);
}

TEST(PointTracker, StopsForwardMotionWhenSomethingIsInFront) {
  navigation::IrReadings ir{};
  ir[0] = 5.0;
  const auto c = track_point({{0, 0}, 0.0}, {3, 0}, 0.06, ir);
  EXPECT_NEAR(c.left + c.right, 0.0, 1e-12);
}

TEST(PointTracker, BacksUpToASpotJustBehind) {
  const auto c = track_point({{0, 0}, 0.0}, {-0.4, 0}, 0.06, {});
  EXPECT_LT(c.left + c.right, 0.0);
}

}  // namespace
}  // namespace tbots::agent
