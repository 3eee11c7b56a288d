#include "tbots/core/sim_parameters.hpp"

#include <gtest/gtest.h>

namespace tbots {
namespace {

TEST(SimParameters, V22DefaultsAreValid) {
  const SimParameters p;
  EXPECT_TRUE(p.validate().ok());
  EXPECT_EQ(p.n_requests_per_cycle, 4);
  EXPECT_EQ(p.beacon_latency, 4);
  EXPECT_EQ(p.compass_latency, 4);
  EXPECT_TRUE(p.gps);
  EXPECT_DOUBLE_EQ(p.beacon_range, 5.0);
}

TEST(SimParameters, NegativeNoiseNamesTheAttribute) {
  SimParameters p;
  p.gps_lin_noise = -1.0;
  const auto s = p.validate();
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().where, "GPSLinNoise");
}

TEST(SimParameters, LossOutOfRange) {
  SimParameters p;
  p.message_loss = 1.5;
  EXPECT_FALSE(p.validate().ok());
}

}  // namespace
}  // namespace tbots
