#include "tbots/sim_server/translate.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "tbots/protocol/codec.hpp"
#include "tbots/protocol/viewer.hpp"

namespace tbots::sim_server {
namespace {

TEST(SanitizeMotor, NonFiniteValuesBecomeSafe) {
  EXPECT_EQ(sanitize_motor(std::numeric_limits<double>::quiet_NaN()), 0.0);
  EXPECT_EQ(sanitize_motor(std::numeric_limits<double>::infinity()), sim::MaxMotorPower);
  EXPECT_EQ(sanitize_motor(-std::numeric_limits<double>::infinity()), -sim::MaxMotorPower);
  EXPECT_EQ(sanitize_motor(1e300), 1e300);  // finite: the world clamps it
  EXPECT_EQ(sanitize_motor(-0.07), -0.07);
}

TEST(ToRobotCommand, AbsentStaysAbsent) {
  const sim::RobotCommand c = to_robot_command(protocol::Actions{});
  EXPECT_FALSE(c.left);
  EXPECT_FALSE(c.right);
  EXPECT_FALSE(c.end_led);
  EXPECT_FALSE(c.returning_led);
  EXPECT_FALSE(c.visiting_led);
  EXPECT_TRUE(c.sensor_requests.empty());
  EXPECT_FALSE(c.say);
}

TEST(ToRobotCommand, EveryFieldIsCopied) {
  protocol::Actions a;
  a.left_motor = 0.1;
  a.right_motor = -0.12;
  a.end_led = false;
  a.returning_led = true;
  a.visiting_led = true;
  a.sensor_requests = {"IRSensor0", "Beacon0", "IRSensor0"};
  a.say = "hello";
  const sim::RobotCommand c = to_robot_command(a);
  EXPECT_EQ(c.left, 0.1);
  EXPECT_EQ(c.right, -0.12);
  EXPECT_EQ(c.end_led, false);
  EXPECT_EQ(c.returning_led, true);
  EXPECT_EQ(c.visiting_led, true);
  EXPECT_EQ(c.sensor_requests, (std::vector<std::string>{"IRSensor0", "Beacon0", "IRSensor0"}));
  EXPECT_EQ(c.say, "hello");
}

TEST(ToRobotCommand, NanMotorIsZeroAndInfinityIsFullPower) {
  protocol::Actions a;
  a.left_motor = std::numeric_limits<double>::quiet_NaN();
  a.right_motor = -std::numeric_limits<double>::infinity();
  const sim::RobotCommand c = to_robot_command(a);
  EXPECT_EQ(c.left, 0.0);
  EXPECT_EQ(c.right, -0.15);
}

TEST(ToMeasures, OfficialTextOfAStoppedFrame) {
  // The first Measures of the 2014 protocol recording (robot 1, nothing requested, before the start).
  sim::SensorFrame f;
  f.time = 0;
  f.collision = false;
  f.gps = Vec2{843.0, 401.0};
  f.buttons = sim::Buttons{false, true};
  EXPECT_EQ(protocol::encode_measures(to_measures(f)),
            "<Measures Time=\"0\">\n\t<Sensors Collision=\"No\">\n\t\t<GPS X=\"843\" Y=\"401\" />\n\t</Sensors>\n"
            "\t<Leds EndLed=\"Off\" ReturningLed=\"Off\" VisitingLed=\"Off\"/>\n"
            "\t<Buttons Start=\"Off\" Stop=\"On\"/>\n</Measures>\n");
}

TEST(ToMeasures, EveryElementIsTranslated) {
  sim::SensorFrame f;
  f.time = 412;
  f.collision = true;
  f.compass_deg = -87;
  f.ground = 1;
  f.ir = {0.6, std::nullopt, 0.4, -0.1};
  f.beacons = {sim::BeaconFrame{0, 34}, sim::BeaconFrame{1, std::nullopt}};
  f.gps = Vec2{851.3, 402.6};
  f.messages = {sim::HeardMessage{2, "at 12.5 6.0"}};
  f.score = sim::ScoreReport{200, 412, 3, 1, true, "01"};
  f.leds = sim::Leds{true, false, true};
  f.buttons = sim::Buttons{true, false};
  const protocol::Measures m = to_measures(f);
  EXPECT_EQ(m.time, 412);
  EXPECT_EQ(m.collision, true);
  EXPECT_EQ(m.compass_deg, -87.0);
  EXPECT_EQ(m.ground, 1);
  EXPECT_EQ(m.ir[0], 0.6);
  EXPECT_FALSE(m.ir[1]);
  EXPECT_EQ(m.ir[3], -0.1);
  ASSERT_EQ(m.beacons.size(), 2U);
  EXPECT_EQ(m.beacons[0].value_deg, 34.0);
  EXPECT_FALSE(m.beacons[1].value_deg);
  EXPECT_EQ(m.beacons[1].id, 1);
  ASSERT_TRUE(m.gps);
  EXPECT_EQ(m.gps->x, 851.3);
  EXPECT_FALSE(m.gps->dir_deg);
  ASSERT_EQ(m.messages.size(), 1U);
  EXPECT_EQ(m.messages[0].from, 2);
  EXPECT_EQ(m.messages[0].text, "at 12.5 6.0");
  ASSERT_TRUE(m.score);
  EXPECT_EQ(m.score->score, 200);
  EXPECT_EQ(m.score->returning_time, 3);
  EXPECT_TRUE(m.score->collision);
  EXPECT_EQ(m.score->visited_mask, "01");
  EXPECT_TRUE(m.leds.end);
  EXPECT_FALSE(m.leds.returning);
  EXPECT_TRUE(m.leds.visiting);
  EXPECT_TRUE(m.buttons.start);
  EXPECT_FALSE(m.buttons.stop);

  // And the text round-trips through the strict decoder.
  const auto decoded = protocol::decode_measures(protocol::encode_measures(m));
  ASSERT_TRUE(decoded.ok()) << decoded.error().message();
  EXPECT_EQ(decoded->compass_deg, -87.0);
  EXPECT_EQ(decoded->messages.at(0).text, "at 12.5 6.0");
}

TEST(ToViewerStatus, DegreesAndTheGivenState) {
  sim::RobotStatus s;
  s.name = "rec1";
  s.slot = 1;
  s.pose = sim::Pose{Vec2{7.731, 7.02}, Pi / 2.0};
  s.state = sim::RobotState::Finished;
  s.score = sim::ScoreReport{200, 57, 0, 0, false, "00"};
  const protocol::RobotStatus v = to_viewer_status(s, 57, sim::RobotState::Running);
  EXPECT_EQ(protocol::encode_robot_status(v),
            "<Robot Name=\"rec1\" Id=\"1\" Time=\"57\" Score=\"200\" ArrivalTime=\"57\" ReturningTime=\"0\" "
            "Collisions=\"0\" Collision=\"False\" VisitedMask=\"00\" State=\"Running\">\n"
            "\t<Position X=\"7.731\" Y=\"7.02\" Dir=\"90\"/>\n</Robot>\n");
}

TEST(InsideTarget, WholeBodyMargin) {
  Lab lab;
  lab.targets = {Target{Vec2{22, 7}, 2.0}, Target{Vec2{23, 7}, 2.0}};
  EXPECT_TRUE(inside_target(lab, 0, Vec2{23.5, 7}));   // exactly R - 0.5
  EXPECT_FALSE(inside_target(lab, 0, Vec2{23.51, 7}));
  EXPECT_FALSE(inside_target(lab, 2, Vec2{22, 7}));    // no such target
  EXPECT_EQ(true_ground(lab, Vec2{22.5, 7}), 1);       // both contain it: the highest index (official sensor)
  EXPECT_EQ(true_ground(lab, Vec2{21, 7}), 0);
  EXPECT_EQ(true_ground(lab, Vec2{10, 7}), -1);
}

}  // namespace
}  // namespace tbots::sim_server
