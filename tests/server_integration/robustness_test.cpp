// Hostile or silent clients: absurd motor values never break the world, a silent robot stops being waited
// for after sync_patience timeouts, and odd registrations are refused cleanly.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "harness.hpp"

namespace tbots::server_test {
namespace {

sim::World leg1(SimParameters params, std::uint64_t seed = 2) {
  return sim::World(load_lab_or_throw(leg1_lab_path()), load_grid_or_throw(leg1_grid_path()), params, seed);
}

TEST(ServerRobustness, HugeAndNonFiniteMotorsNeverBreakTheWorld) {
  TBOTS_REQUIRE_SHARED();
  SimParameters params;
  params.sim_time = 12;
  auto config = test_config();
  config.autostart = 1;
  ServerRun run(leg1(params), load_grid_or_throw(leg1_grid_path()), config);
  TestClient robot;
  ASSERT_TRUE(robot.register_at(run.port(), robot_registration("wild", 1)));
  const std::vector<std::string> answers{
      "<Actions LeftMotor=\"1e308\" RightMotor=\"-1e308\"/>",  // huge: clamped to +-0.15
      "<Actions LeftMotor=\"1e999\" RightMotor=\"0\"/>",       // overflows to infinity or is refused
      "<Actions LeftMotor=\"nan\" RightMotor=\"NaN\"/>",       // not a number: refused
      "<Actions LeftMotor=\"inf\" RightMotor=\"-inf\"/>",      // refused
      "<Actions LeftMotor=\"-0\" RightMotor=\"0x10\"/>",       // hexadecimal: refused
      "<Actions LeftMotor=\"0.15\" RightMotor=\"0.15\"/>",
  };
  std::size_t k = 0;
  const int cycles = drive({&robot}, [&](std::size_t, const std::string& m) {
    EXPECT_EQ(m.find("nan"), std::string::npos) << m;
    EXPECT_EQ(m.find("inf"), std::string::npos) << m;
    return with_nul(answers[k++ % answers.size()]);
  });
  EXPECT_GT(cycles, 12);
  run.join();
  const sim::RobotStatus s = run.server().world().status(1);
  EXPECT_TRUE(std::isfinite(s.pose.position.x));
  EXPECT_TRUE(std::isfinite(s.pose.position.y));
  EXPECT_TRUE(std::isfinite(s.pose.heading_rad));
  EXPECT_GE(run.server().counters().malformed_actions, 3U);  // nan, inf, 0x10 at least
}

/// 20 cycles in lock-step for two robots on Leg1; a robot is no longer waited for after two 40 ms timeouts.
std::unique_ptr<ServerRun> patient_run() {
  SimParameters params;
  params.sim_time = 20;
  auto config = test_config();
  config.autostart = 2;
  config.sync_timeout = std::chrono::milliseconds(40);
  config.sync_patience = 2;
  return std::make_unique<ServerRun>(leg1(params), load_grid_or_throw(leg1_grid_path()), config);
}

TEST(ServerRobustness, ASilentRobotIsNoLongerWaitedForAfterThePatience) {
  TBOTS_REQUIRE_SHARED();
  const auto patient = patient_run();
  ServerRun& run = *patient;
  TestClient talker;
  TestClient silent;
  ASSERT_TRUE(talker.register_at(run.port(), robot_registration("talker", 1)));
  silent.send_to(run.port(), robot_registration("silent", 2));
  ASSERT_TRUE(talker.receive_measures());
  talker.send(with_nul("<Actions/>"));
  ASSERT_TRUE(silent.receive());  // its Reply; it never says anything again
  EXPECT_GT(drive({&talker}, [](std::size_t, const std::string&) { return with_nul("<Actions/>"); }), 20);
  const auto& summary = run.join();
  EXPECT_EQ(summary.reason, sim_server::EndReason::SimTime);
  EXPECT_EQ(run.server().counters().sync_timeouts, 2U);
}

TEST(ServerRobustness, ARobotGivenUpOnIsWaitedForAgainOnceItAnswers) {
  // Silent for two timeouts (given up on), then three answers, then silent again: only if those answers
  // count does the lock-step wait for it again, and time out twice more.
  TBOTS_REQUIRE_SHARED();
  const auto patient = patient_run();
  ServerRun& run = *patient;
  TestClient flaky;
  TestClient talker;
  ASSERT_TRUE(flaky.register_at(run.port(), robot_registration("flaky", 1)));
  ASSERT_TRUE(talker.register_at(run.port(), robot_registration("talker", 2)));
  const auto time_of = [](const std::string& measures) {
    const std::size_t at = measures.find("Time=\"") + 6;
    return std::stoi(measures.substr(at, measures.find('"', at) - at));
  };
  // The flaky robot is first: its answer is queued before the talker's, which the simulator waits for.
  const int cycles = drive({&flaky, &talker}, [&](std::size_t i, const std::string& m) {
    const int t = time_of(m);
    return i == 1 || (t >= 6 && t <= 8) ? with_nul("<Actions/>") : std::string();
  });
  EXPECT_GT(cycles, 20);
  run.join();
  EXPECT_EQ(run.server().counters().sync_timeouts, 4U);
}

TEST(ServerRobustness, RobotBeaconAndPanelRegistrations) {
  TBOTS_REQUIRE_SHARED();
  SimParameters params;
  params.sim_time = 4;
  auto config = test_config();
  config.autostart = 1;
  ServerRun run(leg1(params), load_grid_or_throw(leg1_grid_path()), config);
  TestClient robot;
  ASSERT_TRUE(robot.register_at(run.port(), robot_registration("r", 1)));
  TestClient beacon;
  TestClient panel;
  beacon.send_to(run.port(), with_nul("<RobotBeacon Name=\"b\" Id=\"2\" Height=\"2\"></RobotBeacon>"));
  panel.send_to(run.port(), with_nul("<Panel/>"));
  ASSERT_TRUE(robot.receive_measures());
  robot.send(with_nul("<Actions/>"));
  const auto refused = beacon.receive();
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->bytes, std::string("<Reply Status=\"Refused\"></Reply>\n") + '\0');
  const auto panel_reply = panel.receive();
  ASSERT_TRUE(panel_reply);
  EXPECT_NE(panel_reply->bytes.find("<Reply Status=\"Ok\">"), std::string::npos);
  panel.set_peer_port(panel_reply->port);
  panel.send(with_nul("<Start/>"));  // panel commands are ignored, as in the official simulator
  EXPECT_GT(drive({&robot}, [](std::size_t, const std::string&) { return with_nul("<Actions/>"); }), 4);
  run.join();
  EXPECT_EQ(run.server().counters().refused_registrations, 1U);
  EXPECT_FALSE(run.server().world().registered(2));
}

}  // namespace
}  // namespace tbots::server_test
