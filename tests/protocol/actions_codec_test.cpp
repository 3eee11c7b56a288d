#include <gtest/gtest.h>

#include <limits>

#include "tbots/protocol/codec.hpp"

namespace tbots::protocol {
namespace {

TEST(StripNuls, StopsAtTheFirstNul) {
  EXPECT_EQ(strip_nuls(std::string_view("<A/>\0", 5)), "<A/>");
  EXPECT_EQ(strip_nuls(std::string_view("<A/>\0<garbage", 13)), "<A/>");
  EXPECT_EQ(strip_nuls("<A/>"), "<A/>");
  EXPECT_EQ(strip_nuls(std::string_view("\0\0", 2)), "");
}

TEST(Say, HundredCharactersIsTheLimit) {
  EXPECT_TRUE(validate_say(std::string(100, 'a')).ok());
  EXPECT_FALSE(validate_say(std::string(101, 'a')).ok());
  EXPECT_TRUE(validate_say("").ok());
  EXPECT_TRUE(validate_say("<&>'\" are fine inside CDATA").ok());
}

TEST(Say, NonAsciiAndCdataEndAreRefused) {
  EXPECT_FALSE(validate_say("ol\xc3\xa1").ok());
  EXPECT_FALSE(validate_say("ol\xe1").ok());
  EXPECT_FALSE(validate_say("tab\there").ok());
  const Status s = validate_say("a]]>b");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().where, "Say");
}

TEST(EncodeActions, LibRobSockLayout) {
  Actions a;
  a.left_motor = 0.1;
  a.right_motor = 0.12;
  EXPECT_EQ(*encode_actions(a), R"(<Actions LeftMotor="0.1" RightMotor="0.12"/>)");
  a.visiting_led = true;
  a.sensor_requests = {"IRSensor0", "Beacon0"};
  a.say = "R3 at target";
  EXPECT_EQ(*encode_actions(a),
            R"(<Actions LeftMotor="0.1" RightMotor="0.12" VisitingLed="On"><SensorRequests IRSensor0="Yes" )"
            R"(Beacon0="Yes"/><Say><![CDATA[R3 at target]]></Say></Actions>)");
  EXPECT_EQ(*encode_actions(Actions{}), "<Actions/>");
}

TEST(EncodeActions, RefusesBadSayAndNames) {
  Actions a;
  a.say = std::string(101, 'x');
  auto r = encode_actions(a);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "Actions/Say");
  a.say = "bad ]]> text";
  EXPECT_FALSE(encode_actions(a).ok());
  a.say = "ol\xe1";
  EXPECT_FALSE(encode_actions(a).ok());
  a.say = std::string(100, 'x');
  EXPECT_TRUE(encode_actions(a).ok());
  Actions b;
  b.sensor_requests = {"IR Sensor"};
  EXPECT_FALSE(encode_actions(b).ok());
  Actions c;
  c.left_motor = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(encode_actions(c).ok());
}

TEST(ActionsRoundTrip, EncodeThenDecodeGivesTheSameActions) {
  Actions a;
  a.left_motor = -0.0785398;
  a.right_motor = 0.15;
  a.end_led = false;
  a.returning_led = true;
  a.visiting_led = false;
  a.sensor_requests = {"Ground", "Ground", "Compass", "IRSensor3"};
  a.say = std::string("<&>'\"") + std::string(95, 'y');
  const auto text = encode_actions(a);
  ASSERT_TRUE(text.ok()) << text.error().message();
  const auto back = decode_actions(*text);
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(back->left_motor, a.left_motor);
  EXPECT_EQ(back->right_motor, a.right_motor);
  EXPECT_EQ(back->end_led, a.end_led);
  EXPECT_EQ(back->returning_led, a.returning_led);
  EXPECT_EQ(back->visiting_led, a.visiting_led);
  EXPECT_EQ(back->sensor_requests, a.sensor_requests);
  EXPECT_EQ(back->say, a.say);
  EXPECT_EQ(*encode_actions(*back), *text);
}

TEST(DecodeActions, OfficialSemantics) {
  auto a = decode_actions(std::string(R"(<Actions LeftMotor="5" EndLed="yes" ReturningLed="On"/>)") + '\0');
  ASSERT_TRUE(a.ok()) << a.error().message();
  EXPECT_EQ(a->left_motor, 5.0);  // clamping is the simulator's job
  EXPECT_FALSE(a->right_motor.has_value());
  EXPECT_EQ(a->end_led, false);  // only exactly "On" is on
  EXPECT_EQ(a->returning_led, true);
  EXPECT_FALSE(a->visiting_led.has_value());

  a = decode_actions(
      R"(<Actions><SensorRequests IRSensor0="Yes" Compass="yes" GPS="No" Foo="Yes"/></Actions>)");
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->sensor_requests, (std::vector<SensorName>{"IRSensor0", "Foo"}));

  a = decode_actions("<Actions><Say>plain text</Say></Actions>\n");
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->say, "plain text");
  a = decode_actions("<Actions><Say> </Say></Actions>");
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->say, " ");  // whitespace is character data too
  a = decode_actions("<Actions/>");
  ASSERT_TRUE(a.ok());
  EXPECT_FALSE(a->say.has_value());
}

TEST(DecodeActions, BareSensorRequestsOrSayRootIsAccepted) {
  auto a = decode_actions(R"(<SensorRequests Ground="Yes"/>)");
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->sensor_requests, (std::vector<SensorName>{"Ground"}));
  a = decode_actions("<Say><![CDATA[hi]]></Say>");
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->say, "hi");
}

TEST(DecodeActions, NonNumericMotorIsAnErrorHere) {
  // The official simulator reads "abc" as 0 and applies it; our strict decoder refuses (documented).
  const auto a = decode_actions(R"(<Actions LeftMotor="abc" RightMotor="0.1"/>)");
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().where, "Actions@LeftMotor");
  EXPECT_EQ(a.error().what, "not a number: 'abc'");
}

TEST(DecodeActions, MalformedDatagramsAreErrors) {
  for (const std::string_view bad :
       {std::string_view("<Actions LeftMotor=\"0.1\" RightMotor=\"0.1\">"),
        std::string_view("<Actions LeftMotor=0.05/>"), std::string_view("this is not xml"),
        std::string_view(""), std::string_view("<Foo Bar=\"1\"/>"), std::string_view("<Actions/><Actions/>"),
        std::string_view("\xff\xfe\0\x01\x02", 5),
        std::string_view("<Actions><SensorRequests IRSensor0=\"Yes\"></Actions>"),
        std::string_view("<actions leftmotor=\"0.1\"/>"), std::string_view("<Actions><Foo/></Actions>"),
        std::string_view("<Actions>text</Actions>"),
        std::string_view("<Actions><Say><b/></Say></Actions>")}) {
    EXPECT_FALSE(decode_actions(bad).ok()) << bad;
  }
}

TEST(DecodeActions, CutAt1023BytesLikeTheOfficialBuffer) {
  Actions a;
  a.left_motor = 0.02;
  const std::string head = R"(<Actions LeftMotor="0.02"><Say><![CDATA[)";
  const std::string tail = "]]></Say></Actions>";
  const std::string fits = head + std::string(1023 - head.size() - tail.size(), 'Z') + tail;
  ASSERT_EQ(fits.size(), 1023U);
  EXPECT_TRUE(decode_actions(fits).ok());
  EXPECT_FALSE(decode_actions(head + std::string(1024 - head.size() - tail.size(), 'Z') + tail).ok());
}

}  // namespace
}  // namespace tbots::protocol
