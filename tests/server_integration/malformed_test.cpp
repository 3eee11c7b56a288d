// The malformed-datagram recording (official-2022/e_malformed.jsonl) replayed against our server: its
// robot->sim datagrams are sent in order, one recorded group per cycle, and the true poses our viewer socket
// receives must equal those of a reference World that was given only the datagrams that should be accepted.
// So a rejected datagram changes nothing and an accepted one acts, cycle for cycle.
#include <gtest/gtest.h>

#include "harness.hpp"
#include "tbots/protocol/codec.hpp"
#include "tbots/protocol/viewer.hpp"
#include "tbots/sim_server/translate.hpp"

namespace tbots::server_test {
namespace {

// The datagrams of the recording that our server must reject (README of official-2022, (e)). All but
// LeftMotor="abc" are rejected by the official simulator too; that one it reads as 0, ours drops it
// (a non-numeric field is an error, never a silent 0; docs/simulator.md).
bool expected_rejected(const std::string& d) {
  return d == std::string("<Actions LeftMotor=\"0.1\" RightMotor=\"0.1\">") + '\0' ||  // unclosed
         d.rfind("<Actions LeftMotor=0.05", 0) == 0 ||                                // unquoted attribute
         d.rfind("this is not xml", 0) == 0 ||                                        //
         d.empty() ||                                                                 // empty datagram
         d.rfind("<Foo", 0) == 0 ||                                                   // unknown element
         d.rfind("<Actions LeftMotor=\"abc\"", 0) == 0 ||                             // not a number (ours)
         d.find("/><Actions/>") != std::string::npos ||                               // two root elements
         d.rfind("\xff\xfe", 0) == 0 ||                                               // binary
         d.size() > 1023 ||                                                           // cut at 1023 bytes
         d.rfind("<Actions><SensorRequests IRSensor0=\"Yes\"></Actions>", 0) == 0 ||  // mismatched tags
         d.rfind("<actions", 0) == 0;                                                 // lower case
}

TEST(ServerMalformed, RejectedDatagramsChangeNothingAcceptedOnesAct) {
  TBOTS_REQUIRE_SHARED();
  const auto recording = test::read_jsonl((cur_recordings() / "e_malformed.jsonl").string());
  // Groups of robot->sim datagrams after the registration, each sent after one Measures.
  std::vector<std::vector<std::string>> groups;
  bool registered = false;
  bool new_group = true;
  for (const auto& d : recording) {
    if (d.dir == "sim->robot" && d.data.rfind("<Reply Status=\"Ok\"", 0) == 0) registered = true;
    if (!registered) continue;
    if (d.dir == "sim->robot" && d.data.rfind("<Measures", 0) == 0) new_group = true;
    if (d.dir == "robot->sim") {
      if (new_group) groups.emplace_back();
      groups.back().push_back(d.data);
      new_group = false;
    }
  }
  ASSERT_GE(groups.size(), 30U);
  int rejected_in_recording = 0;
  for (const auto& g : groups) {
    for (const auto& d : g) rejected_in_recording += expected_rejected(d) ? 1 : 0;
  }
  ASSERT_EQ(rejected_in_recording, 11);

  // The recording's parameters (ScoreSensor On, GPS On) with motor noise 0, so poses are exact.
  SimParameters params;
  params.score_sensor = true;
  params.motors_noise = 0.0;
  const Lab lab = load_lab_or_throw(leg1_lab_path());
  const Grid grid = load_grid_or_throw(cur_recordings() / "files" / "grid_e.xml");
  auto config = test_config();
  config.autostart = 1;
  ServerRun run(sim::World(lab, grid, params, 5), grid, config);

  sim::World reference(lab, grid, params, 5);

  // Robot 1 registers as in the recording (no NUL). A second robot at slot 2, far up the same column, is a
  // gate: it answers only after robot 1 has sent its whole group, so a group of two datagrams is certainly
  // read in one cycle (in lock-step a cycle starts once every robot's first datagram is in). The reference
  // world has it too.
  TestClient robot;
  TestClient gate;
  TestClient viewer;
  ASSERT_TRUE(robot.register_at(run.port(), "<Robot Name=\"nul\" Id=\"1\"/>"));
  ASSERT_TRUE(reference.register_robot("nul", 1).ok());
  reference.step();  // Ready -> Stopped
  gate.send_to(run.port(), robot_registration("gate", 2));
  viewer.send_to(run.port(), with_nul("<View/>"));
  ASSERT_TRUE(robot.receive_measures());
  robot.send(with_nul("<Actions/>"));
  const auto gate_reply = gate.receive();
  ASSERT_TRUE(gate_reply);
  gate.set_peer_port(gate_reply->port);
  const auto viewer_reply = viewer.receive();
  ASSERT_TRUE(viewer_reply);
  viewer.set_peer_port(viewer_reply->port);
  ASSERT_TRUE(reference.register_robot("gate", 2).ok());
  reference.start();  // autostart, in the cycle that registered the gate
  reference.step();   // -> Running, Time 0

  std::string m = robot.receive_measures().value_or("");
  ASSERT_TRUE(gate.receive_measures());
  ASSERT_EQ(measures_time(m), 0);
  ASSERT_NE(m.find("<Buttons Start=\"On\""), std::string::npos) << m;

  int compared = 0;
  bool finished_seen = false;
  for (const auto& group : groups) {
    for (const std::string& d : group) robot.send(d);
    gate.send(with_nul("<Actions/>"));
    for (const std::string& d : group) {
      if (expected_rejected(d)) continue;
      auto actions = protocol::decode_actions(d);
      ASSERT_TRUE(actions.ok()) << "should be accepted: " << d << ": " << actions.error().message();
      reference.set_command(1, sim_server::to_robot_command(*actions));
    }
    reference.step();
    m = robot.receive_measures().value_or("");
    ASSERT_FALSE(m.empty());
    ASSERT_TRUE(gate.receive_measures());
    ASSERT_FALSE(run_ended(m));
    ASSERT_EQ(measures_time(m), reference.time());
    // Robot 1's viewer line of the same time: the true pose.
    std::optional<protocol::RobotStatus> line;
    while (!line || line->id != 1 || line->time < reference.time()) {
      auto v = viewer.receive();
      ASSERT_TRUE(v);
      auto decoded = protocol::decode_robot_status(v->bytes);
      ASSERT_TRUE(decoded.ok()) << decoded.error().message();
      line = *decoded;
    }
    const sim::RobotStatus ref = reference.status(1);
    const std::string ours = protocol::encode_robot_status(*line);
    const std::string expected =
        protocol::encode_robot_status(sim_server::to_viewer_status(ref, reference.time(), ref.state));
    EXPECT_EQ(ours.substr(ours.find("<Position")), expected.substr(expected.find("<Position")))
        << "time " << reference.time() << " after the group starting " << group.front().substr(0, 60);
    finished_seen = finished_seen || ref.state == sim::RobotState::Finished;
    ++compared;
  }
  EXPECT_TRUE(finished_seen) << "the EndLed datagram finishes the robot";
  EXPECT_GT(compared, 30);
  // Robot 1 is Finished; once the gate finishes too, the run ends by itself.
  robot.send(with_nul("<Actions/>"));
  gate.send(with_nul("<Actions EndLed=\"On\"/>"));
  EXPECT_GT(drive({&robot, &gate}, [](std::size_t, const std::string&) { return with_nul("<Actions/>"); }, 20), 0);
  const auto& summary = run.join();
  EXPECT_EQ(summary.reason, sim_server::EndReason::AllFinished);
  EXPECT_EQ(run.server().counters().malformed_actions, 11U);
  EXPECT_EQ(run.server().world().status(1).state, sim::RobotState::Finished);
}

}  // namespace
}  // namespace tbots::server_test
