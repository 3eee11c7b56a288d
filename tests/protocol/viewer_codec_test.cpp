#include <gtest/gtest.h>

#include "tbots/protocol/viewer.hpp"

namespace tbots::protocol {
namespace {

TEST(ViewerCommands, DecodeEveryKind) {
  struct Case {
    std::string text;
    ViewerCommandKind kind;
    int id;
  };
  for (const Case& c :
       {Case{std::string("<Start/>") + '\0', ViewerCommandKind::Start, 0},
        Case{"<Stop/>", ViewerCommandKind::Stop, 0}, Case{"<LabReq/>", ViewerCommandKind::LabRequest, 0},
        Case{"<GridReq/>\n", ViewerCommandKind::GridRequest, 0},
        Case{R"(<Robot Id="3" Removed="Yes"/>)", ViewerCommandKind::RemoveRobot, 3}}) {
    const auto r = decode_viewer_command(c.text);
    ASSERT_TRUE(r.ok()) << c.text << ": " << r.error().message();
    EXPECT_EQ(r->kind, c.kind);
    EXPECT_EQ(r->robot_id, c.id);
    EXPECT_EQ(decode_viewer_command(encode_viewer_command(*r))->kind, c.kind);
  }
}

TEST(ViewerCommands, Errors) {
  EXPECT_FALSE(decode_viewer_command(R"(<Robot Id="3"/>)").ok());
  EXPECT_FALSE(decode_viewer_command(R"(<Robot Id="x" Removed="Yes"/>)").ok());
  EXPECT_FALSE(decode_viewer_command(R"(<Robot Id="3" Removed="No"/>)").ok());
  EXPECT_FALSE(decode_viewer_command("<Restart/>").ok());
  EXPECT_FALSE(decode_viewer_command("<Start><x/></Start>").ok());
  EXPECT_FALSE(decode_viewer_command("Start").ok());
  // The official 64-byte buffer cuts longer commands, which then do not parse.
  EXPECT_FALSE(decode_viewer_command("<Start" + std::string(60, ' ') + "/>").ok());
  EXPECT_TRUE(decode_viewer_command("<Start" + std::string(55, ' ') + "/>").ok());
}

TEST(RobotStatus, OfficialLayoutAndRoundTrip) {
  const RobotStatus s{.name = "R1",
                      .id = 1,
                      .time = 57,
                      .score = 200,
                      .arrival_time = 57,
                      .returning_time = 0,
                      .collisions = 0,
                      .collision = false,
                      .visited_mask = "00",
                      .state = "Running",
                      .x = 7.731,
                      .y = 7.02,
                      .dir_deg = 3.14};
  const std::string text = encode_robot_status(s);
  EXPECT_EQ(text,
            "<Robot Name=\"R1\" Id=\"1\" Time=\"57\" Score=\"200\" ArrivalTime=\"57\" ReturningTime=\"0\" "
            "Collisions=\"0\" Collision=\"False\" VisitedMask=\"00\" State=\"Running\">\n"
            "\t<Position X=\"7.731\" Y=\"7.02\" Dir=\"3.14\"/>\n</Robot>\n");
  const auto back = decode_robot_status(text + '\0');
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(back->name, "R1");
  EXPECT_EQ(back->dir_deg, 3.14);
  EXPECT_EQ(encode_robot_status(*back), text);
}

TEST(RobotStatus, StrictDecode) {
  const auto r = decode_robot_status(
      "<Robot Name=\"a\" Id=\"1\" Time=\"1\" Score=\"0\" ArrivalTime=\"0\" ReturningTime=\"0\" "
      "Collisions=\"0\" "
      "Collision=\"No\" VisitedMask=\"0\" State=\"Running\"><Position X=\"1\" Y=\"2\" Dir=\"3\"/></Robot>");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "Robot@Collision");
  EXPECT_FALSE(decode_robot_status(
                   "<Robot Name=\"a\" Id=\"1\" Time=\"1\" Score=\"0\" ArrivalTime=\"0\" ReturningTime=\"0\" "
                   "Collisions=\"0\" Collision=\"True\" VisitedMask=\"0\" State=\"Running\"></Robot>")
                   .ok());
}

TEST(LabXml, WallsBeaconsTargetsInOfficialOrder) {
  Lab lab;
  lab.name = "two rooms";
  lab.width = 28;
  lab.height = 14;
  lab.beacons.push_back(Beacon{{24, 7}, 2});
  lab.targets.push_back(Target{{24, 7}, 2});
  lab.targets.push_back(Target{{4, 7}, 1.5});
  lab.walls.push_back(Wall{3, {{14, 0}, {14.5, 0}, {14.5, 9}, {14, 9}}});
  EXPECT_EQ(encode_lab(lab),
            "<Lab Name=\"two rooms\" Height=\"14\" Width=\"28\">\n"
            "\t<Beacon X=\"24\" Y=\"7\" Height=\"2\"/>\n"
            "\t<Target X=\"24\" Y=\"7\" Radius=\"2\"/>\n"
            "\t<Target X=\"4\" Y=\"7\" Radius=\"1.5\"/>\n"
            "\t<Wall Height=\"3\">\n"
            "\t\t<Corner X=\"14\" Y=\"0\"/>\n\t\t<Corner X=\"14.5\" Y=\"0\"/>\n"
            "\t\t<Corner X=\"14.5\" Y=\"9\"/>\n\t\t<Corner X=\"14\" Y=\"9\"/>\n"
            "\t</Wall>\n"
            "</Lab>\n");
}

TEST(GridXml, Positions) {
  Grid g;
  g.positions.push_back(GridPosition{{4.5, 11.5}, 0});
  g.positions.push_back(GridPosition{{2.5, 10}, -180});
  EXPECT_EQ(encode_grid(g),
            "<Grid>\n\t<Position X=\"4.5\" Y=\"11.5\" Dir=\"0\"/>\n\t<Position X=\"2.5\" Y=\"10\" "
            "Dir=\"-180\"/>\n</Grid>\n");
}

}  // namespace
}  // namespace tbots::protocol
