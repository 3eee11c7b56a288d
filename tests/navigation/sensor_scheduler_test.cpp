#include "tbots/navigation/sensor_scheduler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

namespace tbots::navigation {
namespace {

std::map<std::string, int> count(SensorScheduler& s, const SensorNeeds& needs, int cycles,
                                 std::size_t budget) {
  std::map<std::string, int> c;
  for (int i = 0; i < cycles; ++i) {
    const auto names = s.choose(needs);
    EXPECT_LE(names.size(), budget);
    const std::set<std::string> unique(names.begin(), names.end());
    EXPECT_EQ(unique.size(), names.size()) << "a sensor requested twice wastes a request";
    for (const auto& n : names) ++c[n];
  }
  return c;
}

TEST(SensorScheduler, WireNames) {
  EXPECT_EQ(wire_name(Sensor::Ir0), "IRSensor0");
  EXPECT_EQ(wire_name(Sensor::Ir3), "IRSensor3");
  EXPECT_EQ(wire_name(Sensor::Beacon, 2), "Beacon2");
  EXPECT_EQ(wire_name(Sensor::Compass), "Compass");
  EXPECT_EQ(wire_name(Sensor::Ground), "Ground");
}

TEST(SensorScheduler, BoundaryFollowingGetsAllInfraredAndCompassRotatesIn) {
  SensorScheduler s;
  const auto c = count(s, {false, true, false, false, false}, 100, 4);
  std::printf("\n  following, budget 4, 100 cycles: IR0 %d IR1 %d IR2 %d IR3 %d Compass %d\n",
              c.at("IRSensor0"), c.at("IRSensor1"), c.at("IRSensor2"), c.at("IRSensor3"), c.at("Compass"));
  for (const char* ir : {"IRSensor0", "IRSensor1", "IRSensor2", "IRSensor3"}) EXPECT_GE(c.at(ir), 85) << ir;
  EXPECT_GE(c.at("Compass"), 8);  // background period 10
  EXPECT_EQ(c.count("Beacon0"), 0U);
  EXPECT_EQ(c.count("Ground"), 0U);
}

TEST(SensorScheduler, DrivingWithUncertainHeadingKeepsFrontAndCompass) {
  SensorScheduler s;
  const auto c = count(s, {true, false, false, false, true}, 120, 4);
  std::printf("  driving + heading uncertain, budget 4, 120 cycles: IR0 %d IR1 %d IR2 %d IR3 %d Compass %d\n",
              c.at("IRSensor0"), c.at("IRSensor1"), c.at("IRSensor2"), c.at("IRSensor3"), c.at("Compass"));
  EXPECT_GE(c.at("IRSensor0"), 100);
  EXPECT_GE(c.at("Compass"), 90);
  EXPECT_GE(c.at("IRSensor1"), 50);
  EXPECT_GE(c.at("IRSensor2"), 50);
  EXPECT_GE(c.at("IRSensor3"), 10);
}

TEST(SensorScheduler, SearchAndTargetNeedsAreServedUnderATightBudget) {
  SensorScheduler s({2});
  const auto c = count(s, {true, false, true, true, false}, 60, 2);
  std::printf("  driving + beacon + ground, budget 2, 60 cycles: IR0 %d Beacon0 %d Ground %d\n",
              c.at("IRSensor0"), c.at("Beacon0"), c.at("Ground"));
  EXPECT_GE(c.at("Beacon0"), 15);
  EXPECT_GE(c.at("Ground"), 15);
  EXPECT_GE(c.at("IRSensor0"), 20);
}

TEST(SensorScheduler, FairRotationWhenTheBudgetIsShort) {
  SensorScheduler s({2});
  const auto c = count(s, {false, true, false, false, false}, 60, 2);
  for (const char* ir : {"IRSensor0", "IRSensor1", "IRSensor2", "IRSensor3"}) {
    EXPECT_GE(c.at(ir), 25) << ir;
    EXPECT_LE(c.at(ir), 32) << ir;
  }
}

TEST(SensorScheduler, ZeroBudgetAndNoNeeds) {
  SensorScheduler none({0});
  EXPECT_TRUE(none.choose({true, true, true, true, true}).empty());
  SensorSchedulerConfig c;
  c.compass_background_period = 0;
  SensorScheduler idle(c);
  EXPECT_TRUE(idle.choose({}).empty());
}

TEST(SensorScheduler, Deterministic) {
  SensorScheduler a;
  SensorScheduler b;
  for (int i = 0; i < 50; ++i) {
    const SensorNeeds n{i % 3 == 0, i % 5 == 0, i % 2 == 0, i % 7 == 0, i % 4 == 0};
    EXPECT_EQ(a.choose(n), b.choose(n));
  }
}

TEST(SensorScheduler, ConfigValidation) {
  EXPECT_TRUE(SensorSchedulerConfig{}.validate().ok());
  EXPECT_FALSE(SensorSchedulerConfig{-1}.validate().ok());
  SensorSchedulerConfig c;
  c.beacon_period = -2;
  EXPECT_FALSE(c.validate().ok());
}

}  // namespace
}  // namespace tbots::navigation
