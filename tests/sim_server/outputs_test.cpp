#include "sim_server/outputs.hpp"

#include <gtest/gtest.h>

namespace tbots::sim_server::detail {
namespace {

sim::RobotStatus rec1_at_time_1() {
  sim::RobotStatus s;
  s.name = "rec1";
  s.slot = 1;
  s.pose = sim::Pose{Vec2{3.4, 7.0}, 0.0};
  s.state = sim::RobotState::Running;
  s.score = sim::ScoreReport{100, 1, 0, 0, false, "0"};
  return s;
}

sim::SensorFrame full_frame_time_1() {
  sim::SensorFrame f;
  f.time = 1;
  f.compass_deg = -2;
  f.collision = false;
  f.ground = -1;
  f.ir = {0.3, 0.8, 0.5, 0.4};
  f.beacons = {sim::BeaconFrame{0, std::nullopt}};
  f.gps = Vec2{843.3, 401.5};
  f.messages = {sim::HeardMessage{1, "not in the log"}};
  return f;
}

TEST(LogRecord, MatchesTheOfficialLogOfTheProtocolRecording) {
  // <LogInfo Time="1"> of official-2014-coop/protocol_RTSS08Leg1_simulation.log, robot rec1.
  const sim::SensorFrame frame = full_frame_time_1();
  LogRobot r;
  r.status = rec1_at_time_1();
  r.action = ActionRecord{0.1, 0.1, std::nullopt, std::nullopt, std::nullopt};
  r.frame = &frame;
  const std::string text = log_record(1, {r}, sim::Buttons{true, false});
  EXPECT_EQ(text,
            "<LogInfo Time=\"1\">\n"
            "\t<Robot Name=\"rec1\" Id=\"1\" State=\"Running\">\n"
            "\t\t<Pos X=\"3.4\" Y=\"7\" Dir=\"0\"/>\n"
            "\t\t<Scores Score=\"100\" ArrivalTime=\"1\" ReturningTime=\"0\" Collisions=\"0\" Collision=\"False\" "
            "VisitedMask=\"0\"/>\n"
            "\t\t<Action LeftMotor=\"0.1\" RightMotor=\"0.1\" />\n"
            "<Measures Time=\"1\">\n"
            "\t<Sensors Compass=\"-2\" Collision=\"No\" Ground=\"-1\">\n"
            "\t\t<IRSensor Id=\"0\" Value=\"0.3\"/>\n"
            "\t\t<IRSensor Id=\"1\" Value=\"0.8\"/>\n"
            "\t\t<IRSensor Id=\"2\" Value=\"0.5\"/>\n"
            "\t\t<IRSensor Id=\"3\" Value=\"0.4\"/>\n"
            "\t\t<BeaconSensor Id=\"0\" Value=\"NotVisible\"/>\n"
            "\t\t<GPS X=\"843.3\" Y=\"401.5\" />\n"
            "\t</Sensors>\n"
            "\t<Leds EndLed=\"Off\" ReturningLed=\"Off\" VisitingLed=\"Off\"/>\n"
            "\t<Buttons Start=\"On\" Stop=\"Off\"/>\n"
            "</Measures>\n"
            "\t</Robot>\n"
            "</LogInfo>\n");
}

TEST(LogRecord, ActionElementOnlyForMotorsEndLedOrReturningLed) {
  LogRobot r;
  r.status = rec1_at_time_1();
  r.action = ActionRecord{std::nullopt, std::nullopt, std::nullopt, std::nullopt, true};
  EXPECT_EQ(log_record(1, {r}, sim::Buttons{}).find("<Action"), std::string::npos);
  r.action = ActionRecord{0.0, 0.0, true, std::nullopt, true};
  EXPECT_NE(log_record(1, {r}, sim::Buttons{}).find(
                "\t\t<Action LeftMotor=\"0\" RightMotor=\"0\" EndLed=\"On\" VisitingLed=\"On\" />\n"),
            std::string::npos);
}

TEST(LogHeader, TakesTheParametersElementOfTheReply) {
  const std::string reply =
      "<Reply Status=\"Ok\">\n\t<Parameters SimTime=\"1800\" CycleTime=\"50\"\n\t\tKeyTime=\"1350\"\n/>\n</Reply>\n";
  EXPECT_EQ(log_header("Sun Dec 13 20:04:35 2026", reply, "<Lab Name=\"x\">\n</Lab>\n", "<Grid>\n</Grid>\n"),
            "<Log Date=\"Sun Dec 13 20:04:35 2026\" >\n"
            "<Parameters SimTime=\"1800\" CycleTime=\"50\"\n\t\tKeyTime=\"1350\"\n/>\n"
            "<Lab Name=\"x\">\n</Lab>\n<Grid>\n</Grid>\n");
}

TEST(LogDate, HasTheCtimeShape) {
  const std::string d = log_date_now();
  // "Sun Dec 13 20:04:35 2026": 24 characters, colons at 13 and 16.
  ASSERT_EQ(d.size(), 24U) << d;
  EXPECT_EQ(d[13], ':');
  EXPECT_EQ(d[16], ':');
}

TEST(TraceLine, KeysAreStable) {
  TraceRobot r;
  r.status = rec1_at_time_1();
  r.status.leds = sim::Leds{false, true, false};
  r.said = "hi \"you\"";
  r.ground = 0;
  sim::Event collision;
  collision.kind = sim::EventKind::CollisionStarted;
  collision.slot = 1;
  collision.wall = true;
  sim::Event state;
  state.kind = sim::EventKind::StateChanged;
  state.slot = 1;
  state.from = sim::RobotState::Running;
  state.to = sim::RobotState::Waiting;
  const std::string line = trace_line(9, 7, sim::SimState::Running, {r}, {collision, state},
                                      {ServerEvent{"MalformedAction", 1, "Actions: bad"}});
  EXPECT_EQ(line,
            "{\"cycle\":9,\"time\":7,\"sim_state\":\"Running\",\"robots\":[{\"slot\":1,\"name\":\"rec1\",\"x\":3.4,"
            "\"y\":7,\"dir_deg\":0,\"state\":\"Running\",\"leds\":{\"end\":false,\"returning\":true,"
            "\"visiting\":false},\"collision\":false,\"collisions\":0,\"score\":100,\"said\":\"hi \\\"you\\\"\","
            "\"ground\":0}],\"events\":[{\"kind\":\"CollisionStarted\",\"slot\":1,\"wall\":true,\"robot\":false},"
            "{\"kind\":\"StateChanged\",\"slot\":1,\"from\":\"Running\",\"to\":\"Waiting\"},"
            "{\"kind\":\"MalformedAction\",\"slot\":1,\"text\":\"Actions: bad\"}]}\n");
}

TEST(FormatG, LikePrintf) {
  EXPECT_EQ(format_g(3.45034), "3.45034");
  EXPECT_EQ(format_g(-0.0344936), "-0.0344936");
  EXPECT_EQ(format_g(1000000.0), "1e+06");
  EXPECT_EQ(format_g(0.15), "0.15");
}

}  // namespace
}  // namespace tbots::sim_server::detail
