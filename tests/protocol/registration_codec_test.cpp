#include <gtest/gtest.h>

#include "tbots/protocol/codec.hpp"

namespace tbots::protocol {
namespace {

TEST(EncodeRegistration, LibRobSockLayouts) {
  Registration r;
  r.name = "R1";
  r.id = 1;
  EXPECT_EQ(*encode_registration(r), R"(<Robot Name="R1" Id="1"></Robot>)");
  r.ir_angles = {{0, 0.0}, {1, 60.0}, {2, -60.0}, {3, 180.0}};
  EXPECT_EQ(*encode_registration(r),
            R"(<Robot Name="R1" Id="1"><IRSensor Id="0" Angle="0"/><IRSensor Id="1" Angle="60"/>)"
            R"(<IRSensor Id="2" Angle="-60"/><IRSensor Id="3" Angle="180"/></Robot>)");
  EXPECT_EQ(*encode_registration(Registration{ClientKind::View, "", 0, {}, std::nullopt}), "<View/>");
  EXPECT_EQ(*encode_registration(Registration{ClientKind::Panel, "", 0, {}, std::nullopt}), "<Panel/>");
  Registration b{ClientKind::RobotBeacon, "B", 2, {}, 1.5};
  EXPECT_EQ(*encode_registration(b), R"(<RobotBeacon Name="B" Id="2" Height="1.5"></RobotBeacon>)");
}

TEST(EncodeRegistration, RefusesBadInput) {
  Registration r;
  r.name = "";
  EXPECT_FALSE(encode_registration(r).ok());
  r.name = "a\"b";
  EXPECT_FALSE(encode_registration(r).ok());
  r.name = "ok";
  r.ir_angles = {{4, 0.0}};
  EXPECT_FALSE(encode_registration(r).ok());
  r.ir_angles.clear();
  r.id = -1;
  EXPECT_FALSE(encode_registration(r).ok());
}

TEST(RegistrationRoundTrip, RobotWithAngles) {
  Registration r;
  r.name = "coop3";
  r.id = 3;
  r.ir_angles = {{0, 0.0}, {1, 45.5}, {3, -170.0}};
  const auto back = decode_registration(*encode_registration(r) + '\0');
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(back->kind, ClientKind::Robot);
  EXPECT_EQ(back->name, "coop3");
  EXPECT_EQ(back->id, 3);
  ASSERT_EQ(back->ir_angles.size(), 3U);
  EXPECT_EQ(back->ir_angles[1].id, 1);
  EXPECT_EQ(back->ir_angles[1].angle_deg, 45.5);
  EXPECT_EQ(back->ir_angles[2].angle_deg, -170.0);
}

TEST(DecodeRegistration, Kinds) {
  auto r = decode_registration(std::string("<View/>\n") + '\0');
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->kind, ClientKind::View);
  r = decode_registration("<Panel/>");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->kind, ClientKind::Panel);
  r = decode_registration(R"(<Robot Id="3" Name="rec3" />)");  // pClient style, no NUL
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->name, "rec3");
  EXPECT_EQ(r->id, 3);
  r = decode_registration(R"(<Robot Name="auto"/>)");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->id, 0);  // first free slot
  r = decode_registration(R"(<RobotBeacon Name="b" Id="1" Height="2"/>)");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->kind, ClientKind::RobotBeacon);
  EXPECT_EQ(r->beacon_height, 2.0);
}

TEST(DecodeRegistration, StrictErrors) {
  struct Case {
    const char* text;
    const char* where;
  };
  for (const Case& c :
       {Case{R"(<Robot Id="1"/>)", "Robot@Name"}, Case{R"(<Robot Name="x" Id="-2"/>)", "Robot@Id"},
        Case{R"(<Robot Name="x" Id="one"/>)", "Robot@Id"},
        Case{R"(<Robot Name="x"><IRSensor Id="4" Angle="0"/></Robot>)", "Robot/IRSensor@Id"},
        Case{R"(<Robot Name="x"><IRSensor Id="1"/></Robot>)", "Robot/IRSensor@Angle"},
        Case{R"(<Robot Name="x"><Sonar/></Robot>)", "Robot/Sonar"},
        Case{R"(<RobotBeacon Name="x"><IRSensor Id="0" Angle="0"/></RobotBeacon>)", "RobotBeacon/IRSensor"},
        Case{R"(<Hello/>)", "Hello"}, Case{R"(<Actions LeftMotor="0"/>)", "Actions"}}) {
    const auto r = decode_registration(c.text);
    ASSERT_FALSE(r.ok()) << c.text;
    EXPECT_EQ(r.error().where, c.where) << c.text;
  }
  EXPECT_FALSE(decode_registration(R"(<Robot Name="badreg" Id="1")").ok());
  EXPECT_FALSE(decode_registration("garbage").ok());
  EXPECT_FALSE(decode_registration("").ok());
}

}  // namespace
}  // namespace tbots::protocol
