// The real tbot executable as a child process: exit codes against a closed port, bad options, and a
// fake simulator that replays the official end-of-run Measures (endsim_simtime40.jsonl, robot 1).
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <string>
#include <thread>

#include "integration/child_process.hpp"
#include "integration/fake_socket.hpp"
#include "integration/recording.hpp"

namespace tbots::testing {
namespace {

using namespace std::chrono_literals;

constexpr auto KillAfter = 60s;  // safety net for a hung child
constexpr auto Generous = 10s;   // a fake's wait for the child

/// A UDP port that nothing listens on: bound by the OS, then released.
std::uint16_t closed_port() {
  FakeSocket probe;
  return probe.port();
}

TEST(TbotProcess, ClosedPortExitsNonZeroWithAMessage) {
  const auto result = run_child(
      {TBOTS_TBOT_PATH, "--host", "127.0.0.1", "--port", std::to_string(closed_port()), "--timeout", "300"},
      KillAfter);
  ASSERT_TRUE(result.started);
  EXPECT_FALSE(result.killed);
  ASSERT_TRUE(result.exited);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.output.find("no reply"), std::string::npos) << result.output;
}

TEST(TbotProcess, BadOptionPrintsUsageAndExitsTwo) {
  const auto result = run_child({TBOTS_TBOT_PATH, "--speed", "9"}, KillAfter);
  ASSERT_TRUE(result.exited);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("usage: tbot"), std::string::npos) << result.output;
}

TEST(TbotProcess, UnreadableConfigExitsTwo) {
  const auto result = run_child({TBOTS_TBOT_PATH, "--config", "/nonexistent/tbot.cfg"}, KillAfter);
  ASSERT_TRUE(result.exited);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("/nonexistent/tbot.cfg"), std::string::npos) << result.output;
}

TEST(TbotProcess, RefusedRegistrationExitsOne) {
  FakeSocket receptionist;
  FakeSocket refused_port;
  std::thread fake([&] {
    if (auto registration = receptionist.receive(Generous)) {
      refused_port.send_to(registration->sender, std::string("<Reply Status=\"Refused\"></Reply>\n") + '\0');
    }
  });
  const auto result = run_child(
      {TBOTS_TBOT_PATH, "-host", "127.0.0.1:" + std::to_string(receptionist.port()), "-pos", "7"}, KillAfter);
  fake.join();
  ASSERT_TRUE(result.exited);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.output.find("refused"), std::string::npos) << result.output;
}

TEST(TbotProcess, ExitsZeroWhenTheRunHasEnded) {
  const auto path = coop_recording("endsim_simtime40.jsonl");
  if (!std::filesystem::exists(path))
    GTEST_SKIP() << "recording endsim_simtime40.jsonl not found under " TBOTS_SHARED_DIR;
  std::vector<std::string> from_sim;
  for (const auto& line : of_robot(read_recording(path), 1)) {
    if (line.dir == "sim->robot") from_sim.push_back(line.data);
  }
  ASSERT_GT(from_sim.size(), 30U);
  ASSERT_NE(from_sim[0].find("SimTime=\"40\""), std::string::npos);

  FakeSocket receptionist;
  FakeSocket robot_port;
  std::string registration_seen;
  int actions_seen = 0;
  bool actions_from_agent_port = true;
  std::thread fake([&] {
    auto registration = receptionist.receive(Generous);
    if (!registration) return;
    registration_seen = registration->bytes;
    const auto agent = registration->sender;
    robot_port.send_to(agent, from_sim[0]);  // the Reply, from the new port
    for (std::size_t i = 1; i < from_sim.size(); ++i) {
      robot_port.send_to(agent, from_sim[i]);
      auto action = robot_port.receive(Generous);
      if (!action || action->bytes == "stop") return;  // the child has exited
      actions_from_agent_port = actions_from_agent_port && action->sender == agent;
      ++actions_seen;
    }
  });
  const auto result = run_child({TBOTS_TBOT_PATH, "--port", std::to_string(receptionist.port()),
                                 "--end-cycles", "3", "--log-level", "info"},
                                KillAfter);
  // Wake the fake if it still waits for an action the child will never send.
  FakeSocket waker;
  waker.send_to(robot_port.endpoint(), "stop");
  fake.join();
  ASSERT_TRUE(result.exited) << result.output;
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("run ended at Time 40"), std::string::npos) << result.output;
  // The team's IR mounting (AgentConfig::ir_side_angle_deg, 45) named in full, as the official samples do.
  EXPECT_EQ(registration_seen,
            std::string("<Robot Name=\"tbot1\" Id=\"1\"><IRSensor Id=\"0\" Angle=\"0\"/>"
                        "<IRSensor Id=\"1\" Angle=\"45\"/><IRSensor Id=\"2\" Angle=\"-45\"/>"
                        "<IRSensor Id=\"3\" Angle=\"180\"/></Robot>") +
                '\0');
  EXPECT_TRUE(actions_from_agent_port);
  // Measures before the end + the one with Start On + 2 ended ones answered; the 3rd ended one stops tbot.
  std::size_t before_end = 0;
  for (std::size_t i = 1; i < from_sim.size(); ++i) {
    if (from_sim[i].find("Start=\"Off\" Stop=\"Off\"") != std::string::npos) break;
    ++before_end;
  }
  EXPECT_EQ(actions_seen, static_cast<int>(before_end) + 2);
  EXPECT_EQ(receptionist.drain(), 0);
}

}  // namespace
}  // namespace tbots::testing
