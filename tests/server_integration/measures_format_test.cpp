// Our Measures against the official ones: the recorded robot 1 of the 2014 protocol recording is replayed
// (its Actions, in order, one group per Measures) and every Measures we send back must have the same elements
// and attributes in the same order as the recorded Measures at the same point, with %g numbers.
#include <gtest/gtest.h>

#include "harness.hpp"

namespace tbots::server_test {
namespace {

struct Step {
  std::vector<std::string> actions;  ///< what robot 1 sent after the previous Measures (may be empty)
  std::string measures;              ///< the Measures it then received
};

/// Robot 1's life after its registration: the first Measures, then (actions, next Measures) pairs.
std::pair<std::string, std::vector<Step>> robot1_steps(const std::vector<test::RecordedDatagram>& recording) {
  std::string first;
  std::vector<Step> steps;
  std::vector<std::string> group;
  for (const auto& d : recording) {
    if (d.robot != 1) continue;
    if (d.dir == "robot->sim" && d.data.rfind("<Robot", 0) != 0) group.push_back(d.data);
    if (d.dir == "sim->robot" && d.data.rfind("<Measures", 0) == 0) {
      if (first.empty()) {
        first = d.data;
      } else {
        steps.push_back(Step{group, d.data});
      }
      group.clear();
    }
  }
  return {first, steps};
}

TEST(ServerMeasures, TheStructureCheckerSeesElementsAttributesAndNumberForms) {
  const std::string m = "<Measures Time=\"3\">\n\t<Sensors Collision=\"No\" Compass=\"-87\">\n"
                        "\t\t<Message From=\"2\"><![CDATA[<Fake X=\"1\"/>]]></Message>\n\t</Sensors>\n</Measures>\n";
  EXPECT_EQ(structure(m), (std::vector<std::string>{"Measures(Time,)", "Sensors(Collision,Compass,)", "Message(From,)"}));
  EXPECT_EQ(structure(m, {"Message"}), (std::vector<std::string>{"Measures(Time,)", "Sensors(Collision,Compass,)"}));
  EXPECT_TRUE(non_g_numbers(m).empty());
  EXPECT_EQ(non_g_numbers("<GPS X=\"843.80\" Y=\"1e+02\" Z=\"0.1\"/>"), (std::vector<std::string>{"843.80", "1e+02"}));
}

TEST(ServerMeasures, SameStructureAsTheRecordedMeasuresForTheSameActions) {
  TBOTS_REQUIRE_SHARED();
  const auto recording = test::read_jsonl((coop_recordings() / "protocol_RTSS08Leg1.jsonl").string());
  const auto [first, steps] = robot1_steps(recording);
  ASSERT_FALSE(first.empty());
  ASSERT_GT(steps.size(), 120U);

  Lab lab = load_lab_or_throw(leg1_lab_path());
  Grid grid = load_grid_or_throw(leg1_grid_path());
  auto config = test_config();
  config.autostart = 1;
  ServerRun run(sim::World(lab, grid, SimParameters{}, 7), grid, config);

  // Robot 1 often sends several datagrams per cycle. In lock-step the cycle starts as soon as every robot's
  // first datagram is in, so a second robot acts as a gate: it answers only after robot 1 has sent its whole
  // group, which is then certainly queued (loopback delivery is synchronous).
  TestClient gate;
  TestClient robot;
  ASSERT_TRUE(gate.register_at(run.port(), robot_registration("gate", 5)));
  robot.send_to(run.port(), recording[0].data);
  ASSERT_TRUE(gate.receive_measures());
  gate.send(with_nul("<Actions/>"));
  const auto reply = robot.receive();
  ASSERT_TRUE(reply);
  robot.set_peer_port(reply->port);
  auto ours = robot.receive_measures();
  ASSERT_TRUE(ours);
  const std::vector<std::string> skip{"Message"};  // what is heard depends on the other recorded robots
  EXPECT_EQ(structure(*ours, skip), structure(first, skip));

  std::size_t compared = 0;
  std::size_t with_ir = 0;
  for (const Step& step : steps) {
    if (step.actions.empty()) {
      robot.send(with_nul("<Actions/>"));  // the lock-step needs an answer; it changes nothing
    } else {
      for (const std::string& a : step.actions) robot.send(a);
    }
    ASSERT_TRUE(gate.receive_measures());
    gate.send(with_nul("<Actions/>"));
    ours = robot.receive_measures();
    ASSERT_TRUE(ours) << "no Measures after step " << compared;
    ASSERT_FALSE(run_ended(*ours));
    ASSERT_EQ(structure(*ours, skip), structure(step.measures, skip))
        << "step " << compared << "\nours:\n" << *ours << "\nrecorded:\n" << step.measures;
    EXPECT_TRUE(non_g_numbers(*ours).empty()) << *ours;
    EXPECT_TRUE(non_g_numbers(step.measures).empty()) << step.measures;
    EXPECT_EQ(ours->back(), '\0');
    with_ir += ours->find("<IRSensor") != std::string::npos ? 1 : 0;
    ++compared;
  }
  // Robot 1 finished itself (VisitingLed outside the target); the gate finishes too, which ends the run.
  ASSERT_TRUE(gate.receive_measures());
  gate.send(with_nul("<Actions EndLed=\"On\"/>"));
  robot.send(with_nul("<Actions/>"));
  EXPECT_GT(drive({&gate, &robot}, [](std::size_t, const std::string&) { return with_nul("<Actions/>"); }, 50), 0);
  EXPECT_EQ(compared, steps.size());
  EXPECT_GT(with_ir, 50U);
  run.join();
  const auto& counters = run.server().counters();
  EXPECT_EQ(counters.malformed_actions, 0U);
  EXPECT_EQ(counters.dropped_says, 1U);  // the 101-character Say of t=25
  EXPECT_EQ(run.server().world().status(1).state, sim::RobotState::Finished);
}

}  // namespace
}  // namespace tbots::server_test
