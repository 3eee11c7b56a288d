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
