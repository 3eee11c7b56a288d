// Say -> Message through the server (PROTOCOL.md 7), the request limit (6.7), and our Say filter: a text
// that would corrupt other robots' Measures ("]]>", non-ASCII) is dropped (docs/simulator.md).
#include <gtest/gtest.h>

#include "harness.hpp"
#include "tbots/protocol/codec.hpp"

namespace tbots::server_test {
namespace {

// Robots 1 and 2 three units apart, robot 3 twenty units away (beyond the 8.0 range).
Grid say_grid() {
  Grid g;
  g.positions = {GridPosition{Vec2{3.4, 7}, 0}, GridPosition{Vec2{3.5, 4}, -180}, GridPosition{Vec2{23.5, 7}, 0}};
  return g;
}

std::string say(const std::string& text) {
  return with_nul("<Actions LeftMotor=\"0\" RightMotor=\"0\"><Say><![CDATA[" + text + "]]></Say></Actions>");
}

TEST(ServerSay, LengthLimitRangeSelfHearingAndTheCorruptionFilter) {
  TBOTS_REQUIRE_SHARED();
  const std::string hundred(100, 'x');
  const std::string hundred_one = std::string(100, 'y') + "z";
  const std::string requests5 = with_nul(
      "<Actions><SensorRequests IRSensor0=\"Yes\" IRSensor1=\"Yes\" IRSensor2=\"Yes\" IRSensor3=\"Yes\" "
      "Beacon0=\"Yes\"/></Actions>");

  SimParameters params;
  params.sim_time = 30;
  auto config = test_config();
  config.autostart = 3;
  const Grid grid = say_grid();
  ServerRun run(sim::World(load_lab_or_throw(leg1_lab_path()), grid, params, 3), grid, config);

  TestClient r1, r2, r3;
  ASSERT_TRUE(register_for_autostart(
      {&r1, &r2, &r3}, run.port(),
      {robot_registration("s1", 1), robot_registration("s2", 2), robot_registration("s3", 3)}));

  // Robot 1's script: what it says in answer to its k-th Measures of the loop; the expectations hold for the
  // Measures of the following cycle, for all three robots.
  const std::vector<std::string> script{
      "",                // 0: nothing
      say(hundred_one),  // 1: 101 characters: dropped, nobody hears
      say(hundred),      // 2: exactly 100: robots 1 and 2 hear it, robot 3 (far) does not
      // 3: "a]]>b" (escaped on the wire) would end the CDATA of every listener's Message: dropped
      with_nul("<Actions><Say>a]]&gt;b</Say></Actions>"),
      say("ol\xc3\xa1"),  // 4: non-ASCII: dropped
      requests5,         // 5: five requests, four answered
      say("bye"),        // 6: short, heard by 1 and 2
  };
  int cycle = 0;
  int checked = 0;
  const int cycles = drive(
      {&r1, &r2, &r3},
      [&](std::size_t i, const std::string& m) -> std::string {
        // Every Measures must stay well-formed, whatever robot 1 said.
        const auto decoded = protocol::decode_measures(m);
        EXPECT_TRUE(decoded.ok()) << (decoded.ok() ? "" : decoded.error().message()) << "\n" << m;
        if (i == 0) ++cycle;
        const int previous = cycle - 1;  // what robot 1 sent in the previous cycle
        if (previous >= 1 && previous < static_cast<int>(script.size())) {
          const bool near = i != 2;
          switch (previous) {
            case 1:
            case 3:
            case 4:
              EXPECT_EQ(m.find("<Message"), std::string::npos) << "cycle " << cycle << " robot " << i + 1 << "\n" << m;
              break;
            case 2:
              EXPECT_EQ(m.find("<Message From=\"1\"><![CDATA[" + hundred + "]]></Message>") != std::string::npos, near)
                  << "robot " << i + 1 << "\n" << m;
              break;
            case 5:
              if (i == 0) {
                EXPECT_EQ(count_of(m, "<IRSensor "), 4) << m;
                EXPECT_EQ(count_of(m, "<BeaconSensor "), 0) << m;
              }
              break;
            case 6:
              EXPECT_EQ(m.find("<Message From=\"1\"><![CDATA[bye]]></Message>") != std::string::npos, near) << m;
              break;
            default: break;
          }
          ++checked;
        }
        if (i == 0 && cycle < static_cast<int>(script.size()) && !script[static_cast<std::size_t>(cycle)].empty()) {
          return script[static_cast<std::size_t>(cycle)];
        }
        return with_nul("<Actions/>");
      },
      200);
  EXPECT_GT(cycles, 10);
  EXPECT_EQ(checked, 3 * static_cast<int>(script.size() - 1));
  run.join();
  EXPECT_EQ(run.server().counters().dropped_says, 3U);  // 101 characters, "]]>", non-ASCII
  EXPECT_EQ(run.server().counters().malformed_actions, 0U);
}

}  // namespace
}  // namespace tbots::server_test
