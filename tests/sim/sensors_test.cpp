// IR, beacon, compass, ground, GPS, latency FIFOs and sensor requests (PROTOCOL.md 6).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/sim_fixtures.hpp"

namespace tbots::sim {
namespace {

using namespace testing;

// Builds a world, registers the robots and runs one (stopped) step: sensors update while stopped.
World sensed(Lab lab, std::vector<GridPosition> grid, SimParameters p = exact_parameters()) {
  World w(std::move(lab), grid_of(std::move(grid)), p, 1);
  register_all(w, w.slot_count());
  w.step();
  return w;
}

TEST(IrSensor, WallFaceAtHalfAndOne) {
  EXPECT_DOUBLE_EQ(*sensed(empty_lab(), {{{27.0, 7}, 0}}).frame(1)->ir[0], 2.0);  // sensor at 27.5, d 0.5
  EXPECT_DOUBLE_EQ(*sensed(empty_lab(), {{{26.5, 7}, 0}}).frame(1)->ir[0], 1.0);  // d 1
  // The rear sensor (180 deg) at (26, 7): its +-30 deg rays reach y = 0 / 14 at 7 / sin 30 = 14 -> 0.07 ->
  // 0.1.
  EXPECT_DOUBLE_EQ(*sensed(empty_lab(), {{{26.5, 7}, 0}}).frame(1)->ir[3], 0.1);
}

TEST(IrSensor, ConeRaysAtThirtyDegrees) {
  // Heading north at (10, 12.5): sensor 0 at (10, 13), the border y = 14 is 1 ahead -> 1.0. Sensor 1 (60 deg
  // left = 150 deg) at (10 - 0.433, 12.75): its -30 deg ray points at 120 deg and meets y = 14
  // at 1.25/sin(120).
  World w = sensed(empty_lab(), {{{10, 12.5}, 90}});
  EXPECT_DOUBLE_EQ(*w.frame(1)->ir[0], 1.0);
  const double d = 1.25 / std::sin(deg_to_rad(120));
  EXPECT_DOUBLE_EQ(*w.frame(1)->ir[1], std::floor(10.0 / d + 0.5) / 10.0);
}

TEST(IrSensor, WallCornerInsideTheCone) {
  // The thin wall 12..12.2 * 7.3..7.5 is missed by all three rays from (10.5, 7) but its corner (12, 7.3) is
  // 11.3 deg off the axis: d = sqrt(1.5^2 + 0.3^2) = 1.5297 -> 0.654 -> 0.7 (without it: 1/14 -> 0.1).
  Lab lab = empty_lab();
  lab.walls.push_back(rect(12, 7.3, 12.2, 7.5));
  EXPECT_DOUBLE_EQ(*sensed(lab, {{{10, 7}, 0}}).frame(1)->ir[0], 0.7);
  EXPECT_DOUBLE_EQ(*sensed(empty_lab(), {{{10, 7}, 0}}).frame(1)->ir[0], 0.1);
}

TEST(IrSensor, AnotherRobotCentreInsideTheCone) {
  // Sensor 0 of robot 1 at (10.5, 7); robot 2 centre 2.5 ahead: d = 2.5 - 0.5 = 2 -> 0.5.
  World w = sensed(empty_lab(), {{{10, 7}, 0}, {{13, 7}, 0}});
  EXPECT_DOUBLE_EQ(*w.frame(1)->ir[0], 0.5);
}

TEST(IrSensor, AnotherRobotOnlyPartlyInsideTheCone) {
  // Robot 2 centre at D = 1.5 from the sensor, 40 deg off its axis: margin asin(0.5/1.5) = 19.47 deg, so the
  // body is seen but not the centre: psi = 10 deg, d = 1.5 cos psi - sqrt(0.25 - (1.5 sin psi)^2) = 1.0504
  // -> 0.952 -> 1.0.
  const Vec2 sensor{10.5, 7};
  const double a = deg_to_rad(40);
  const Vec2 other{sensor.x + 1.5 * std::cos(a), sensor.y + 1.5 * std::sin(a)};
  World w = sensed(empty_lab(), {{{10, 7}, 0}, {other, 0}});
  EXPECT_DOUBLE_EQ(*w.frame(1)->ir[0], 1.0);
  // At 51 deg (beyond 30 + 19.47) it is not seen: the border decides (1/14 -> 0.1).
  const double b = deg_to_rad(51);
  World w2 =
      sensed(empty_lab(), {{{10, 7}, 0}, {{sensor.x + 1.5 * std::cos(b), sensor.y + 1.5 * std::sin(b)}, 0}});
  EXPECT_DOUBLE_EQ(*w2.frame(1)->ir[0], 0.1);
}

Lab beacon_lab(double wall_height) {
  Lab lab = empty_lab();
  lab.beacons.push_back(Beacon{{20, 7}, 2.0});
  if (wall_height > 0) lab.walls.push_back(rect(17.9, 6, 18.1, 8, wall_height));
  return lab;
}

TEST(BeaconSensor, HiddenByWallOfEqualHeightSeenOverLowerWall) {
  const auto value = [](const World& w) { return w.frame(1)->beacons.at(0).value_deg; };
  EXPECT_FALSE(value(sensed(beacon_lab(2.0), {{{16, 7}, 0}})).has_value());
  EXPECT_FALSE(value(sensed(beacon_lab(3.0), {{{16, 7}, 0}})).has_value());
  EXPECT_EQ(value(sensed(beacon_lab(1.0), {{{16, 7}, 0}})), 0);
  EXPECT_EQ(value(sensed(beacon_lab(0.0), {{{16, 7}, 90}})), -90);  // beacon to the right
}

TEST(BeaconSensor, RangeLimitFive) {
  const auto value = [](const World& w) { return w.frame(1)->beacons.at(0).value_deg; };
  EXPECT_FALSE(value(sensed(beacon_lab(0.0), {{{14.99, 7}, 0}})).has_value());  // 5.01
  EXPECT_EQ(value(sensed(beacon_lab(0.0), {{{15.01, 7}, 0}})), 0);              // 4.99
  EXPECT_EQ(value(sensed(beacon_lab(0.0), {{{15.0, 7}, 0}})), 0);               // exactly 5: visible
  SimParameters unlimited = exact_parameters();
  unlimited.beacon_range = 1e10;  // CUR
  EXPECT_EQ(value(sensed(beacon_lab(0.0), {{{10, 7}, 0}}, unlimited)), 0);
}

TEST(BeaconSensor, ApertureOnTheNoisyAngle) {
  SimParameters p = exact_parameters();
  p.beacon_aperture = Pi / 2;  // +-90 deg
  const auto value = [&p](double dir) {
    return sensed(beacon_lab(0.0), {{{16, 7}, dir}}, p).frame(1)->beacons.at(0).value_deg;
  };
  EXPECT_EQ(value(90), -90);  // exactly on the limit: seen
  EXPECT_FALSE(value(91).has_value());
  EXPECT_EQ(value(-45), 45);
}

TEST(Compass, RoundedDegreesOfTheHeading) {
  EXPECT_EQ(*sensed(empty_lab(), {{{5, 7}, 37.4}}).frame(1)->compass_deg, 37);
  EXPECT_EQ(*sensed(empty_lab(), {{{5, 7}, -37.6}}).frame(1)->compass_deg, -38);  // floor(x + 0.5)
  EXPECT_EQ(*sensed(empty_lab(), {{{5, 7}, 270}}).frame(1)->compass_deg, -90);    // wrapped once
}

TEST(GroundSensor, WholeBodyInside) {
  Lab lab = empty_lab();
  lab.targets.push_back(Target{{20, 7}, 2.0});
  EXPECT_EQ(*sensed(lab, {{{18.5, 7}, 0}}).frame(1)->ground, 0);          // exactly Radius - 0.5
  EXPECT_EQ(*sensed(lab, {{{18.5 - 1e-9, 7}, 0}}).frame(1)->ground, -1);  // just beyond
  lab.targets.push_back(Target{{19, 7}, 2.0});                            // overlapping second target
  EXPECT_EQ(*sensed(lab, {{{19.5, 7}, 0}}).frame(1)->ground, 1);          // the highest index
}

TEST(Gps, FixedOffsetRoundedToATenth) {
  WorldOptions o;
  o.gps_offset = OfficialGpsOffset;
  World w(empty_lab(), grid_of({{{3.4, 7}, 0}}), exact_parameters(), 1, o);
  register_all(w, 1);
  w.step();
  ASSERT_TRUE(w.frame(1)->gps.has_value());
  EXPECT_DOUBLE_EQ(w.frame(1)->gps->x, 843.6);  // as the official noise-free recording at Time 0
  EXPECT_DOUBLE_EQ(w.frame(1)->gps->y, 401.4);
}

TEST(Gps, SeededOffsetIsRunWide) {
  World w(empty_lab(), grid_of({{{3, 7}, 0}, {{5, 9}, 0}}), exact_parameters(), 77);
  register_all(w, 2);
  w.step();
  const Vec2 off = w.gps_offset();
  EXPECT_GE(off.x, 0.0);
  EXPECT_LT(off.x, 1000.0);
  EXPECT_NEAR(w.frame(1)->gps->x - 3.0, off.x, 0.05 + 1e-9);
  EXPECT_NEAR(w.frame(2)->gps->y - 9.0, off.y, 0.05 + 1e-9);
  World other(empty_lab(), grid_of({{{3, 7}, 0}}), exact_parameters(), 78);
  EXPECT_NE(other.gps_offset().x, off.x);
}

TEST(Latency, CompassFourCyclesOldWithEmptyDefaults) {
  Lab lab = empty_lab();
  lab.beacons.push_back(Beacon{{8, 7}, 0.0});
  lab.targets.push_back(Target{{5, 7}, 2.0});
  SimParameters p = exact_parameters();
  p.compass_latency = 4;
  p.beacon_latency = 4;
  p.ground_latency = 4;
  World w(lab, grid_of({{{5, 7}, 90}}), p, 1);
  register_all(w, 1);
  for (int i = 1; i <= 4; ++i) {
    w.step();
    EXPECT_EQ(*w.frame(1)->compass_deg, 0) << i;  // empty FIFO slot
    EXPECT_FALSE(w.frame(1)->beacons.at(0).value_deg.has_value()) << i;
    EXPECT_EQ(*w.frame(1)->ground, -1) << i;
  }
  w.step();
  EXPECT_EQ(*w.frame(1)->compass_deg, 90);
  EXPECT_EQ(w.frame(1)->beacons.at(0).value_deg, -90);
  EXPECT_EQ(*w.frame(1)->ground, 0);

  // Spinning: the compass always shows the true heading of 4 steps earlier.
  w.start();
  w.step();
  w.set_command(1, drive(-0.05, 0.05));
  std::vector<double> headings;
  for (int k = 0; k < 30; ++k) {
    w.step();
    headings.push_back(w.status(1).pose.heading_rad);
    if (headings.size() > 4) {
      const double old = headings[headings.size() - 5];
      EXPECT_EQ(*w.frame(1)->compass_deg, static_cast<int>(std::floor(rad_to_deg(old) + 0.5))) << k;
    }
  }
}

TEST(Requests, LimitDuplicatesUnknownAndGps) {
  SimParameters p = exact_parameters();
  p.obstacle_requestable = p.beacon_requestable = p.ground_requestable = p.compass_requestable = true;
  Lab lab = empty_lab();
  lab.beacons.push_back(Beacon{{8, 7}, 0.0});
  World w(lab, grid_of({{{5, 7}, 0}}), p, 1);
  register_all(w, 1);
  const auto request = [&w](std::vector<std::string> names) {
    RobotCommand c;
    c.sensor_requests = std::move(names);
    w.set_command(1, c);
    w.step();
    return *w.frame(1);
  };
  const auto count = [&w](EventKind kind) {
    return std::count_if(w.events().begin(), w.events().end(),
                         [kind](const Event& e) { return e.kind == kind; });
  };

  SensorFrame f = request({});
  EXPECT_FALSE(f.compass_deg || f.ground || f.ir[0]);
  EXPECT_TRUE(f.beacons.empty());
  EXPECT_TRUE(f.collision.has_value());  // not requestable
  EXPECT_TRUE(f.gps.has_value());        // never requestable

  f = request({"IRSensor0", "IRSensor1", "IRSensor2", "IRSensor3", "Compass"});  // the 5th is refused
  EXPECT_TRUE(f.ir[0] && f.ir[1] && f.ir[2] && f.ir[3]);
  EXPECT_FALSE(f.compass_deg.has_value());
  EXPECT_EQ(count(EventKind::RequestRefused), 1);

  f = request({"IRSensor0", "IRSensor0", "Compass", "Ground", "Beacon0"});  // duplicate counts twice
  EXPECT_TRUE(f.ir[0] && f.compass_deg && f.ground);
  EXPECT_TRUE(f.beacons.empty());
  EXPECT_EQ(count(EventKind::RequestRefused), 1);

  f = request({"Foo", "IRSensor0", "IRSensor1", "IRSensor2", "Beacon0"});  // unknown not counted
  EXPECT_TRUE(f.ir[0] && f.ir[1] && f.ir[2]);
  ASSERT_EQ(f.beacons.size(), 1U);
  EXPECT_EQ(f.beacons[0].value_deg, 0);
  EXPECT_EQ(count(EventKind::UnknownSensor), 1);
  EXPECT_EQ(count(EventKind::RequestRefused), 0);

  f = request({"GPS", "IRSensor0", "IRSensor1", "IRSensor2", "Compass"});  // GPS counts
  EXPECT_FALSE(f.compass_deg.has_value());
  EXPECT_EQ(count(EventKind::RequestRefused), 1);

  // Requests accumulate over the datagrams of one cycle and only last for that cycle.
  RobotCommand a;
  a.sensor_requests = {"Compass"};
  RobotCommand b;
  b.sensor_requests = {"Ground"};
  w.set_command(1, a);
  w.set_command(1, b);
  w.step();
  EXPECT_TRUE(w.frame(1)->compass_deg && w.frame(1)->ground);
  w.step();
  EXPECT_FALSE(w.frame(1)->compass_deg || w.frame(1)->ground);
}

}  // namespace
}  // namespace tbots::sim
