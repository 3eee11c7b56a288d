#include "tbots/behaviour/ring.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "tbots/core/angles.hpp"

namespace tbots::behaviour {
namespace {

TEST(Ring, AloneStaysPut) {
  EXPECT_DOUBLE_EQ(ring_angle_step(0.5, {}, {}, RingConfig{}), 0.5);
}

TEST(Ring, TurnsAwayFromAWaitingTeammateOnTheNearerSide) {
  const RingConfig cfg;
  const std::vector<double> waiting{0.0};
  // Slightly counter-clockwise of the waiting robot: keeps turning counter-clockwise.
  EXPECT_GT(ring_angle_step(0.2, {}, waiting, cfg), 0.2);
  // Slightly clockwise: turns clockwise.
  EXPECT_LT(ring_angle_step(-0.2, {}, waiting, cfg), -0.2);
  // Far enough: no move.
  EXPECT_DOUBLE_EQ(ring_angle_step(2.0, {}, waiting, cfg), 2.0);
}

TEST(Ring, StepIsBounded) {
  RingConfig cfg;
  cfg.max_step_rad = 0.05;
  const std::vector<double> waiting{0.0};
  EXPECT_NEAR(ring_angle_step(0.01, {}, waiting, cfg), 0.06, 1e-12);
}

TEST(Ring, FollowersSpreadUntilSeparated) {
  RingConfig cfg;
  std::vector<double> a{0.0, 0.1, 0.2, 0.3};
  for (int cycle = 0; cycle < 400; ++cycle) {
    std::vector<double> next = a;
    for (std::size_t i = 0; i < a.size(); ++i) {
      std::vector<double> others;
      for (std::size_t j = 0; j < a.size(); ++j) {
        if (j != i) others.push_back(a[j]);
      }
      next[i] = ring_angle_step(a[i], others, {}, cfg);
    }
    a = next;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = i + 1; j < a.size(); ++j) {
      EXPECT_GE(std::abs(wrap_pi(a[i] - a[j])), cfg.min_separation_rad - 0.05) << i << " " << j;
    }
  }
}

TEST(Ring, ExactTieTurnsCounterClockwise) {
  const std::vector<double> waiting{1.0};
  EXPECT_GT(ring_angle_step(1.0, {}, waiting, RingConfig{}), 1.0);
}

TEST(Ring, SpotStaysWithinTheLeadOfTheRobot) {
  // Near enough: unchanged.
  EXPECT_DOUBLE_EQ(keep_spot_near(0.3, 0.0, 0.4), 0.3);
  // Ran ahead counter-clockwise / clockwise: pulled back to the lead on its own side.
  EXPECT_NEAR(keep_spot_near(1.5, 0.0, 0.4), 0.4, 1e-12);
  EXPECT_NEAR(keep_spot_near(-2.0, 0.0, 0.4), -0.4, 1e-12);
  // Across the +-pi seam: the shorter way decides the side.
  EXPECT_NEAR(keep_spot_near(-2.5, 3.0, 0.4), wrap_pi(3.4), 1e-12);
  EXPECT_DOUBLE_EQ(keep_spot_near(-2.9, 3.0, 0.4), -2.9);  // 0.38 ahead across the seam
}

}  // namespace
}  // namespace tbots::behaviour
