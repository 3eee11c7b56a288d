#include "tbots/core/sim_parameters.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(NetworkFaults, OffByDefaultAndValid) {
  const SimParameters p;
  EXPECT_FALSE(p.network_faults.any());
  EXPECT_TRUE(p.network_faults.validate().ok());
}

TEST(NetworkFaults, RangesNameTheAttribute) {
  struct Case {
    NetworkFaults faults;
    const char* where;
  };
  const auto with = [](auto field, auto value) {
    NetworkFaults f;
    f.*field = value;
    return f;
  };
  for (const Case& c : {
           Case{with(&NetworkFaults::measures_loss, 1.01), "MeasuresLoss"},
           Case{with(&NetworkFaults::measures_duplicate, -0.1), "MeasuresDuplicate"},
           Case{with(&NetworkFaults::actions_loss, std::nan("")), "ActionsLoss"},
           Case{with(&NetworkFaults::actions_duplicate, 2.0), "ActionsDuplicate"},
           Case{with(&NetworkFaults::actions_delay, -1), "ActionsDelay"},
           Case{with(&NetworkFaults::actions_delay, NetworkFaults::MaxActionsDelay + 1), "ActionsDelay"},
       }) {
    const Status s = c.faults.validate();
    ASSERT_FALSE(s.ok()) << c.where;
    EXPECT_EQ(s.error().where, c.where);
    SimParameters p;
    p.network_faults = c.faults;
    ASSERT_FALSE(p.validate().ok());
    EXPECT_EQ(p.validate().error().where, c.where);
  }
  NetworkFaults edges;
  edges.measures_loss = 1.0;
  edges.actions_duplicate = 0.0;
  edges.actions_delay = NetworkFaults::MaxActionsDelay;
  EXPECT_TRUE(edges.validate().ok());
  EXPECT_TRUE(edges.any());
}

}  // namespace
}  // namespace tbots
