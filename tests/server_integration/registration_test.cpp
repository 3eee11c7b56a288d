// Registration, Reply and refusals of our server against the official recordings (PROTOCOL.md 1.1-1.4).
#include <gtest/gtest.h>

#include "harness.hpp"

namespace tbots::server_test {
namespace {

sim::World leg1_world(SimParameters params = {}, std::uint64_t seed = 1) {
  Lab lab = load_lab_or_throw(leg1_lab_path());
  Grid grid = load_grid_or_throw(leg1_grid_path());
  params.lab = "Labs/CiberRTSS2008/CiberRTSS08_Leg1Lab.xml";
  params.grid = "Labs/CiberRTSS2008/CiberRTSS08_Leg1Grid.xml";
  params.n_beacons = static_cast<int>(lab.beacons.size());
  return sim::World(lab, grid, params, seed);
}

std::vector<test::RecordedDatagram> protocol_recording() {
  return test::read_jsonl((coop_recordings() / "protocol_RTSS08Leg1.jsonl").string());
}

TEST(ServerRegistration, OkFromANewPortThenRefusedForTakenSlotAndOutsideTheGrid) {
  TBOTS_REQUIRE_SHARED();
  const auto recording = protocol_recording();
  ASSERT_GE(recording.size(), 14U);
  // Line 1: rec1's registration (libRobSock InitRobot2 format); line 2: its Ok Reply.
  const std::string registration = recording[0].data;
  const std::string recorded_reply = recording[1].data;
  ASSERT_EQ(recording[1].dir, "sim->robot");
  ASSERT_NE(recorded_reply.find("Status=\"Ok\""), std::string::npos);

  // Default parameters (the recorded Reply's); the run ends when both robots have sent EndLed.
  auto config = test_config();
  config.autostart = 1;
  ServerRun run(leg1_world(), load_grid_or_throw(leg1_grid_path()), config);

  TestClient a;
  const auto reply = a.register_at(run.port(), registration);
  ASSERT_TRUE(reply);
  EXPECT_NE(reply->port, run.port()) << "the Reply must come from a new port";
  // Byte for byte the recorded Reply, Lab=/Grid= included (we gave the same relative paths), NUL included.
  EXPECT_EQ(reply->bytes, recorded_reply);
  EXPECT_EQ(without_paths(reply->bytes), without_paths(recorded_reply));

  auto first = a.receive();
  ASSERT_TRUE(first);
  EXPECT_EQ(first->port, reply->port) << "Measures come from the Reply's port";
  EXPECT_EQ(first->bytes.back(), '\0');

  TestClient taken;
  TestClient outside;
  taken.send_to(run.port(), robot_registration("refused1", 1));
  outside.send_to(run.port(), robot_registration("refused7", 7));
  a.send(with_nul("<Actions/>"));  // lets the next cycle run; it reads both registrations

  const std::string refused = std::string("<Reply Status=\"Refused\"></Reply>\n") + '\0';
  for (TestClient* c : {&taken, &outside}) {
    const auto r = c->receive();
    ASSERT_TRUE(r);
    EXPECT_EQ(r->bytes, refused);
    EXPECT_NE(r->port, run.port());
    EXPECT_NE(r->port, reply->port);
  }

  // Id 0: the first free slot (2), read in the next cycle.
  TestClient any;
  any.send_to(run.port(), robot_registration("rec3auto", 0));
  ASSERT_TRUE(a.receive_measures());
  a.send(with_nul("<Actions/>"));
  const auto any_reply = any.receive();
  ASSERT_TRUE(any_reply);
  EXPECT_NE(any_reply->bytes.find("Status=\"Ok\""), std::string::npos);
  any.set_peer_port(any_reply->port);
  EXPECT_GT(drive({&a, &any}, [](std::size_t, const std::string&) { return with_nul("<Actions EndLed=\"On\"/>"); },
                  100),
            0);
  const auto& summary = run.join();
  EXPECT_EQ(summary.reason, sim_server::EndReason::AllFinished);
  const auto& counters = run.server().counters();
  EXPECT_EQ(counters.refused_registrations, 2U);
  EXPECT_EQ(counters.robots_registered, 2U);
  EXPECT_TRUE(run.server().world().registered(2));
  EXPECT_EQ(run.server().world().status(2).name, "rec3auto");
}

TEST(ServerRegistration, BadRegistrationsGetNoReplyAndDelayTheQueueOnly) {
  TBOTS_REQUIRE_SHARED();
  // e_malformed: three bad registrations, then a good one without NUL, all from one socket.
  const auto recording = test::read_jsonl((cur_recordings() / "e_malformed.jsonl").string());
  std::vector<std::string> sent;
  for (const auto& d : recording) {
    if (d.dir != "robot->sim") continue;
    sent.push_back(d.data);
    if (sent.size() == 4) break;
  }
  ASSERT_EQ(sent.size(), 4U);
  ASSERT_EQ(sent[3], "<Robot Name=\"nul\" Id=\"1\"/>");

  SimParameters params;
  params.sim_time = 3;
  auto config = test_config();
  config.autostart = 1;
  ServerRun run(leg1_world(params), load_grid_or_throw(leg1_grid_path()), config);
  TestClient c;
  for (const std::string& s : sent) c.send_to(run.port(), s);
  const auto first = c.receive();
  ASSERT_TRUE(first);
  EXPECT_NE(first->bytes.find("<Reply Status=\"Ok\">"), std::string::npos) << "the first answer is the Ok";
  c.set_peer_port(first->port);
  for (int i = 0; i < 50; ++i) {
    auto m = c.receive_measures();
    ASSERT_TRUE(m);
    if (run_ended(*m)) break;
    c.send(with_nul("<Actions/>"));
  }
  run.join();
  EXPECT_EQ(run.server().counters().bad_registrations, 3U);
  EXPECT_EQ(run.server().counters().robots_registered, 1U);
}

TEST(ServerRegistration, AForeignPortIsIgnored) {
  TBOTS_REQUIRE_SHARED();
  SimParameters params;
  params.sim_time = 6;
  auto config = test_config();
  config.autostart = 1;
  ServerRun run(leg1_world(params), load_grid_or_throw(leg1_grid_path()), config);
  TestClient robot;
  ASSERT_TRUE(robot.register_at(run.port(), robot_registration("r", 1)));
  TestClient intruder;
  bool sent_foreign = false;
  for (int i = 0; i < 50; ++i) {
    auto m = robot.receive_measures();
    ASSERT_TRUE(m);
    if (run_ended(*m)) break;
    if (!sent_foreign && measures_time(*m) == 1) {
      // Full power from somebody else's socket, to the robot's own server port.
      intruder.send_to(robot.peer_port(), with_nul("<Actions LeftMotor=\"0.15\" RightMotor=\"0.15\"/>"));
      sent_foreign = true;
    }
    robot.send(with_nul("<Actions/>"));
  }
  run.join();
  EXPECT_TRUE(sent_foreign);
  EXPECT_EQ(run.server().counters().foreign_datagrams, 1U);
  const sim::RobotStatus s = run.server().world().status(1);
  EXPECT_EQ(s.pose.position.x, 3.4) << "the robot never got a motor command";
  EXPECT_EQ(s.pose.position.y, 7.0);
}

TEST(ServerGuards, IdleTimeoutEndsAServerWithoutClients) {
  Lab lab;
  Grid grid;
  grid.positions.push_back(GridPosition{Vec2{2, 2}, 0});
  auto config = test_config();
  config.idle_timeout = 50ms;
  ServerRun run(sim::World(lab, grid, SimParameters{}, 1), grid, config);
  const auto& summary = run.join();
  EXPECT_EQ(summary.reason, sim_server::EndReason::IdleTimeout);
  EXPECT_EQ(summary.cycles, 0U);
}

TEST(ServerPacing, RealtimeRunsWithoutAnswers) {
  TBOTS_REQUIRE_SHARED();
  SimParameters params;
  params.sim_time = 5;
  params.cycle_time = 5;
  auto config = test_config();
  config.pacing = sim_server::Pacing::Realtime;
  config.autostart = 1;
  config.linger = 1;
  ServerRun run(leg1_world(params), load_grid_or_throw(leg1_grid_path()), config);
  TestClient robot;
  ASSERT_TRUE(robot.register_at(run.port(), robot_registration("silent", 1)));
  long last_time = -1;
  int ended = 0;
  while (ended == 0) {
    auto m = robot.receive_measures();
    ASSERT_TRUE(m);
    EXPECT_GE(measures_time(*m), last_time);
    last_time = measures_time(*m);
    if (run_ended(*m)) ++ended;
  }
  const auto& summary = run.join();
  EXPECT_EQ(summary.reason, sim_server::EndReason::SimTime);
  EXPECT_EQ(last_time, 5);
  EXPECT_EQ(run.server().counters().sync_timeouts, 0U);
}

TEST(ServerPacing, SyncAnswersDoNotRunCyclesBeforeTheStart) {
  TBOTS_REQUIRE_SHARED();
  SimParameters params;
  params.sim_time = 3;
  params.cycle_time = 3'600'000;  // while nothing moves, the robot's answers wait this long for a cycle
  auto config = test_config();    // lock-step, no autostart: the viewer starts the run
  ServerRun run(leg1_world(params), load_grid_or_throw(leg1_grid_path()), config);
  TestClient robot;
  TestClient viewer;
  const std::string answer = with_nul("<Actions/>");
  ASSERT_TRUE(robot.register_at(run.port(), robot_registration("early", 1)));  // cycle 1 (Ready -> Stopped)
  ASSERT_TRUE(robot.receive_measures());
  robot.send(answer);  // answered, but the world is stopped: no cycle for it
  ASSERT_TRUE(viewer.register_at(run.port(), with_nul("<View/>")));  // cycle 2, started by the registration
  // Each viewer command starts one cycle (the Lab answer, one status line, the robot's Measures).
  constexpr int Requests = 20;
  for (int k = 0; k < Requests; ++k) {
    ASSERT_TRUE(robot.receive_measures());
    robot.send(answer);
    viewer.send(with_nul("<LabReq/>"));
    std::optional<Received> lab;
    while ((lab = viewer.receive()) && lab->bytes.rfind("<Lab ", 0) != 0) {
    }
    ASSERT_TRUE(lab) << "request " << k;
  }
  ASSERT_TRUE(robot.receive_measures());
  robot.send(answer);
  viewer.send(with_nul("<Start/>"));  // read by the next cycle (Stopped -> Running); from then on, lock-step
  const int cycles = drive({&robot}, [&](std::size_t, const std::string&) { return answer; });
  EXPECT_EQ(cycles, 5);  // the Start cycle, Time 1..3, then the first linger cycle shows the end
  const auto& summary = run.join();
  EXPECT_EQ(summary.reason, sim_server::EndReason::SimTime);
  // Had the answers started cycles, the robot would not have answered some before the next viewer command:
  // sync timeouts, and more cycles.
  EXPECT_EQ(run.server().counters().sync_timeouts, 0U);
  EXPECT_EQ(summary.cycles, 2U + Requests + 4U + 2U);  // registrations, requests, Start and Time 1..3, linger
}

}  // namespace
}  // namespace tbots::server_test
