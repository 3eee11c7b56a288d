#include <gtest/gtest.h>

#include "tbots/protocol/codec.hpp"

namespace tbots::protocol {
namespace {

// The V22 reply with the built-in defaults and no lab/grid file (PROTOCOL.md 1.4: 692 characters + NUL).
const char* const V22Reply =
    "<Reply Status=\"Ok\">\n"
    "\t<Parameters SimTime=\"1800\" CycleTime=\"50\"\n"
    "\t\tCompassNoise=\"2\" BeaconNoise=\"2\" ObstacleNoise=\"0.1\"\n"
    "\t\tMotorsNoise=\"1.5\" KeyTime=\"1350\"\n"
    "\t\tGPS=\"On\" GPSLinNoise=\"0.5\" GPSDirNoise=\"5\" \n"
    "\t\tScoreSensor=\"Off\" ShowActions=\"True\" NBeacons=\"1\" \n"
    "\t\tNRequestsPerCycle=\"4\" \n"
    "\t\tObstacleRequestable=\"On\" BeaconRequestable=\"On\" \n"
    "\t\tGroundRequestable=\"On\" CompassRequestable=\"On\"\n"
    "\t\tCollisionRequestable=\"Off\"\n"
    "\t\tObstacleLatency=\"0\" BeaconLatency=\"4\" \n"
    "\t\tGroundLatency=\"0\" CompassLatency=\"4\"\n"
    "\t\tCollisionLatency=\"0\"\n"
    "\t\tBeaconAperture=\"3.141593\"\n"
    "\t\tReturnTimePenalty=\"25\" ArrivalTimePenalty=\"100\" \n"
    "\t\tCollisionWallPenalty=\"2\" CollisionRobotPenalty=\"2\" \n"
    "\t\tTargetReward=\"100\" HomeReward=\"100\"\n"
    "/>\n"
    "</Reply>\n";

TEST(EncodeReply, V22DefaultsMatchTheOfficialLayout) {
  const std::string text = encode_reply(Reply{ReplyStatus::Ok, SimParameters{}});
  EXPECT_EQ(text, V22Reply);
  EXPECT_EQ(text.size(), 692U);
  EXPECT_EQ(encode_reply(Reply{ReplyStatus::Refused, std::nullopt}), "<Reply Status=\"Refused\"></Reply>\n");
}

TEST(EncodeReply, CurrentReleaseSwitchesAndFilesAddLines) {
  SimParameters p;
  p.beacon_sensor = false;
  p.compass_sensor = true;
  p.lab = "Labs/x.xml";
  const std::string text = encode_reply(Reply{ReplyStatus::Ok, p});
  EXPECT_NE(
      text.find("GPSDirNoise=\"5\" \n\t\tBeaconSensor=\"Off\" \n\t\tCompassSensor=\"On\" \n\t\tScoreSensor"),
      std::string::npos);
  EXPECT_NE(text.find("HomeReward=\"100\"\n\t\tLab=\"Labs/x.xml\"\n/>\n</Reply>\n"), std::string::npos);
  EXPECT_EQ(text.find("Grid="), std::string::npos);
}

TEST(DecodeReply, RoundTripsBothLayouts) {
  auto r = decode_reply(std::string(V22Reply) + '\0');
  ASSERT_TRUE(r.ok()) << r.error().message();
  ASSERT_EQ(r->status, ReplyStatus::Ok);
  ASSERT_TRUE(r->parameters.has_value());
  EXPECT_FALSE(r->parameters->beacon_sensor.has_value());
  EXPECT_EQ(r->parameters->n_requests_per_cycle, 4);
  EXPECT_EQ(encode_reply(*r), V22Reply);

  SimParameters p;
  p.beacon_sensor = true;
  p.compass_sensor = false;
  p.gps = false;
  p.collision_latency = 3;
  p.grid = "g.xml";
  const std::string text = encode_reply(Reply{ReplyStatus::Ok, p});
  r = decode_reply(text);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->parameters->beacon_sensor, true);
  EXPECT_EQ(r->parameters->compass_sensor, false);
  EXPECT_EQ(r->parameters->collision_latency, 3);
  EXPECT_EQ(r->parameters->grid, "g.xml");
  EXPECT_EQ(encode_reply(*r), text);
}

TEST(DecodeReply, FilePathsKeepTabsAndLineBreaks) {
  // measures_fuzz: Grid="files/g&#9;rid.xml" decoded to a tab, which the Reply wrote raw; the next reader
  // normalised it to a blank, so the path changed on the way.
  const auto r = decode_reply(
      "<Reply Status=\"Ok\"><Parameters SimTime=\"1800\" CycleTime=\"50\" CompassNoise=\"2\" "
      "BeaconNoise=\"2\" ObstacleNoise=\"0.1\" MotorsNoise=\"1.5\" KeyTime=\"1350\" GPS=\"On\" "
      "GPSLinNoise=\"0.5\" GPSDirNoise=\"5\" ScoreSensor=\"Off\" ShowActions=\"True\" NBeacons=\"1\" "
      "NRequestsPerCycle=\"4\" ObstacleRequestable=\"On\" BeaconRequestable=\"On\" GroundRequestable=\"On\" "
      "CompassRequestable=\"On\" CollisionRequestable=\"Off\" ObstacleLatency=\"0\" BeaconLatency=\"4\" "
      "GroundLatency=\"0\" CompassLatency=\"4\" CollisionLatency=\"0\" BeaconAperture=\"3.141593\" "
      "ReturnTimePenalty=\"25\" ArrivalTimePenalty=\"100\" CollisionWallPenalty=\"2\" "
      "CollisionRobotPenalty=\"2\" TargetReward=\"100\" HomeReward=\"100\" "
      "Grid=\"files/g&#9;rid.xml\"/></Reply>");
  ASSERT_TRUE(r.ok()) << r.error().message();
  ASSERT_EQ(r->parameters->grid, "files/g\trid.xml");
  SimParameters p = *r->parameters;
  p.lab = "a\nb\rc";
  const std::string text = encode_reply(Reply{ReplyStatus::Ok, p});
  EXPECT_NE(text.find("Lab=\"a&#10;b&#13;c\"\n\t\tGrid=\"files/g&#9;rid.xml\""), std::string::npos) << text;
  const auto again = decode_reply(text);
  ASSERT_TRUE(again.ok()) << again.error().message();
  EXPECT_EQ(again->parameters->lab, "a\nb\rc");
  EXPECT_EQ(again->parameters->grid, "files/g\trid.xml");
}

TEST(DecodeReply, Refused) {
  const auto r = decode_reply(std::string("<Reply Status=\"Refused\"></Reply>\n") + '\0');
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->status, ReplyStatus::Refused);
  EXPECT_FALSE(r->parameters.has_value());
}

TEST(DecodeReply, StrictErrorsNameTheAttribute) {
  std::string missing = V22Reply;
  missing.erase(missing.find("KeyTime=\"1350\""), 14);
  auto r = decode_reply(missing);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "Reply/Parameters@KeyTime");
  EXPECT_EQ(r.error().what, "missing attribute");

  std::string bad = V22Reply;
  bad.replace(bad.find("\"0.1\""), 5, "\"abc\"");
  r = decode_reply(bad);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "Reply/Parameters@ObstacleNoise");
  EXPECT_EQ(r.error().what, "not a number: 'abc'");

  std::string flag = V22Reply;
  flag.replace(flag.find("GPS=\"On\""), 8, "GPS=\"Yes\"");
  r = decode_reply(flag);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "Reply/Parameters@GPS");

  std::string range = V22Reply;
  range.replace(range.find("BeaconLatency=\"4\""), 17, "BeaconLatency=\"-4\"");
  r = decode_reply(range);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "Reply/Parameters@BeaconLatency");

  EXPECT_FALSE(decode_reply("<Reply Status=\"Ok\"></Reply>").ok());
  EXPECT_FALSE(decode_reply("<Reply Status=\"Maybe\"></Reply>").ok());
  EXPECT_FALSE(decode_reply("<Measures Time=\"0\"/>").ok());
}

TEST(DecodeReply, UnknownAttributesAreTolerated) {
  std::string extra = V22Reply;
  extra.replace(extra.find("SimTime="), 8, "Future=\"1\" SimTime=");
  EXPECT_TRUE(decode_reply(extra).ok());
}

}  // namespace
}  // namespace tbots::protocol
