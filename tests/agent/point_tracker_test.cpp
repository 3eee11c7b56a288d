#include "tbots/agent/point_tracker.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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

TEST(PointTracker, PurePursuitDrivesTheArcThroughTheGoalWithTheOuterWheelAtTheCap) {
  PointTrackerConfig c;
  c.pursuit_min_distance = 0.5;
  // The goal (2, 0.5) from the origin heading east: the circle tangent to the heading through it has
  // curvature 2 y / (x^2 + y^2) = 1 / 4.25; the right (outer) wheel at the cap 0.15, the left at
  // 0.15 (1 - k / 2) / (1 + k / 2).
  const double k = 1.0 / 4.25;
  const auto arc = track_point({{0, 0}, 0.0}, {2.0, 0.5}, 0.15, {}, c);
  EXPECT_NEAR(arc.right, 0.15, 1e-12);
  EXPECT_NEAR(arc.left, 0.15 * (1.0 - k / 2.0) / (1.0 + k / 2.0), 1e-12);
  EXPECT_NEAR((arc.right - arc.left) / ((arc.right + arc.left) / 2.0), k, 1e-12);
  // The heading controller gives up more forward power for the same error (both wheels scaled to the cap).
  const auto heading = track_point({{0, 0}, 0.0}, {2.0, 0.5}, 0.15, {}, PointTrackerConfig{});
  EXPECT_LT(heading.left + heading.right, arc.left + arc.right);
  // Closer than the minimum distance the arc is the one through a goal that far (no spinning on the spot),
  // and mirrored to the right.
  const double error = std::atan2(-0.08, 0.3);
  const double k_near = 2.0 * std::sin(error) / 0.5;
  const auto near = track_point({{0, 0}, 0.0}, {0.3, -0.08}, 0.15, {}, c);
  const double v = std::min(0.15, 0.5 * std::hypot(0.3, 0.08)) / (1.0 + std::abs(k_near) / 2.0);
  EXPECT_NEAR((near.left + near.right) / 2.0, v, 1e-12);
  EXPECT_NEAR(near.right - near.left, v * k_near, 1e-12);
  // Beyond pursuit_max_error_rad (0.35) the heading controller steers: 0.5 rad off, the same command.
  const Vec2 off = unit(0.5) * 3.0;
  const auto beyond = track_point({{0, 0}, 0.0}, off, 0.15, {}, c);
  PointTrackerConfig no_pursuit = c;
  no_pursuit.pursuit_min_distance = 0.0;
  const auto controller = track_point({{0, 0}, 0.0}, off, 0.15, {}, no_pursuit);
  EXPECT_DOUBLE_EQ(beyond.left, controller.left);
  EXPECT_DOUBLE_EQ(beyond.right, controller.right);
  // Blocked in front, within the pursuit's range, it turns on the spot.
  navigation::IrReadings ir{};
  ir[0] = 5.0;
  const auto blocked = track_point({{0, 0}, 0.0}, {2.0, 0.5}, 0.15, ir, c);
  EXPECT_NEAR(blocked.left + blocked.right, 0.0, 1e-12);
  EXPECT_GT(blocked.right - blocked.left, 0.0);
  EXPECT_LE(std::max(std::abs(blocked.left), std::abs(blocked.right)), 0.15 + 1e-12);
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
