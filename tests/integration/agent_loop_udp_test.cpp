// run_agent over a real UdpLink against a scripted fake simulator on another thread. The fake replays the
// Reply and every Measures of robot 1 of the official recording protocol_RTSS08Leg1.jsonl, from a NEW port as
// the official simulator does. Every wait is bounded; no sleeps.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <future>
#include <thread>
#include <vector>

#include "integration/fake_socket.hpp"
#include "integration/recording.hpp"
#include "tbots/agent/placeholder_brain.hpp"
#include "tbots/agent_loop/agent_loop.hpp"
#include "tbots/net/udp_link.hpp"
#include "tbots/protocol/codec.hpp"

namespace tbots::agent_loop {
namespace {

using namespace std::chrono_literals;
using testing::FakeSocket;

constexpr auto Generous = 10s;  // bound for a fake's wait; never reached when the code is right

/// Delegates to the placeholder brain and remembers every Time it was stepped with.
class TimeRecordingBrain final : public agent::Brain {
 public:
  void start(const SimParameters& parameters) override {
    started = true;
    inner_->start(parameters);
  }
  protocol::Actions step(const protocol::Measures& measures) override {
    times.push_back(measures.time);
    if (on_step) on_step(times.size());
    return inner_->step(measures);
  }
  void between_cycles() override { inner_->between_cycles(); }
  [[nodiscard]] agent::IrMountingDeg ir_mounting_deg() const override { return inner_->ir_mounting_deg(); }
  bool started = false;
  std::vector<Tick> times;
  std::function<void(std::size_t step)> on_step;  ///< called in step k (1, 2, ...) before it returns

 private:
  std::unique_ptr<agent::Brain> inner_ = agent::make_placeholder_brain();
};

TEST(AgentLoopUdp, ReplaysRecordingRobot1ThroughTheLoop) {
  const auto path = testing::coop_recording("protocol_RTSS08Leg1.jsonl");
  if (!std::filesystem::exists(path))
    GTEST_SKIP() << "recording protocol_RTSS08Leg1.jsonl not found under " TBOTS_SHARED_DIR;
  std::string reply;
  std::vector<std::string> measures;
  for (const auto& line : testing::of_robot(testing::read_recording(path), 1)) {
    if (line.dir != "sim->robot") continue;
    if (line.data.starts_with("<Reply")) {
      reply = line.data;
    } else {
      measures.push_back(line.data);
    }
  }
  ASSERT_FALSE(reply.empty());
  ASSERT_GT(measures.size(), 100U);

  net::UdpLink link("127.0.0.1");
  FakeSocket receptionist;
  FakeSocket robot_port;  // the NEW port: Reply, Measures and Actions all use it
  FakeSocket intruder;
  constexpr std::size_t IntrudeAt = 25;  // after this many actions, a third socket sends a Measures
  constexpr std::size_t TripleAt = 30;   // the answer to this many actions is three Measures queued at once
  const std::size_t expected_actions = measures.size() - 2;
  std::size_t next = 0;
  std::vector<std::string> actions;
  std::vector<FakeSocket::Endpoint> action_senders;
  FakeSocket::Endpoint agent;
  Tick newest_of_triple = -1;
  int registrations = 0;
  std::promise<void> agent_in_step;  // the agent is inside step TripleAt
  std::promise<void> triple_sent;

  TimeRecordingBrain brain;
  // The three are sent while the agent is inside its step, before it sends Actions #TripleAt and looks for
  // the answer: they are all queued when it looks.
  brain.on_step = [&](std::size_t step) {
    if (step != TripleAt) return;
    agent_in_step.set_value();
    (void)triple_sent.get_future().wait_for(Generous);
  };
  std::thread fake([&] {
    auto registration = receptionist.receive(Generous);
    if (!registration) return;
    ++registrations;
    agent = registration->sender;
    robot_port.send_to(agent, reply);
    robot_port.send_to(agent, measures[next++]);
    while (actions.size() < expected_actions) {
      if (actions.size() == TripleAt - 1) {
        if (agent_in_step.get_future().wait_for(Generous) != std::future_status::ready) return;
        for (int i = 0; i < 3 && next < measures.size(); ++i) robot_port.send_to(agent, measures[next++]);
        newest_of_triple = protocol::decode_measures(measures[next - 1])->time;
        triple_sent.set_value();
      }
      auto action = robot_port.receive(Generous);
      if (!action) return;
      actions.push_back(action->bytes);
      action_senders.push_back(action->sender);
      if (actions.size() == IntrudeAt) intruder.send_to(agent, measures.back());
      if (actions.size() != TripleAt && next < measures.size()) robot_port.send_to(agent, measures[next++]);
    }
  });

  AgentLoopConfig config;
  config.server = net::ServerAddress{"127.0.0.1", receptionist.port()};
  config.registration.name = "rec1";
  config.registration.id = 1;
  config.timeout = 10s;  // never reached: the cycle budget ends the run
  config.retry = 5s;
  config.max_cycles = static_cast<std::int64_t>(expected_actions);
  const auto outcome = run_agent(link, brain, config);
  fake.join();

  EXPECT_EQ(outcome.status, LoopStatus::CycleBudgetSpent) << outcome.message;
  EXPECT_TRUE(brain.started);
  ASSERT_TRUE(outcome.parameters);
  EXPECT_EQ(outcome.parameters->lab,
            std::optional<std::string>("Labs/CiberRTSS2008/CiberRTSS08_Leg1Lab.xml"));
  EXPECT_EQ(registrations, 1);
  EXPECT_EQ(receptionist.drain(), 0) << "a second registration, or Actions at the registration port";
  for (const auto& sender : action_senders) EXPECT_EQ(sender, agent);
  EXPECT_EQ(outcome.counters.cycles, measures.size() - 2);
  EXPECT_EQ(outcome.counters.malformed, 0U);
  EXPECT_EQ(outcome.counters.stale_dropped, 2U);
  EXPECT_EQ(outcome.counters.foreign_ignored, 1U);
  EXPECT_EQ(outcome.counters.datagrams_received, measures.size());
  ASSERT_GT(brain.times.size(), static_cast<std::size_t>(TripleAt));
  EXPECT_EQ(brain.times[TripleAt], newest_of_triple);  // acted on the newest of the three
  EXPECT_EQ(actions.size(), expected_actions);
  for (const auto& bytes : actions) {
    auto decoded = protocol::decode_actions(bytes);
    ASSERT_TRUE(decoded.ok()) << decoded.error().message();
    EXPECT_EQ(decoded->left_motor, std::optional<double>(0.0));
    EXPECT_EQ(decoded->right_motor, std::optional<double>(0.0));
    EXPECT_EQ(decoded->sensor_requests.size(), 4U);
  }
}

TEST(AgentLoopUdp, SilentSimulatorEndsTheLoopWithNoReply) {
  net::UdpLink link("127.0.0.1");
  FakeSocket receptionist;  // never answers
  TimeRecordingBrain brain;
  AgentLoopConfig config;
  config.server = net::ServerAddress{"127.0.0.1", receptionist.port()};
  config.registration.name = "quiet";
  config.registration.id = 1;
  config.timeout = 300ms;
  config.retry = 100ms;
  const auto outcome = run_agent(link, brain, config);
  EXPECT_EQ(outcome.status, LoopStatus::NoReply);
  EXPECT_EQ(outcome.exit_code(), 1);
  EXPECT_EQ(receptionist.drain(), 3);
  EXPECT_FALSE(brain.started);
}

TEST(AgentLoopUdp, MeasuresStoppingEndsTheLoopWithSimulatorSilent) {
  net::UdpLink link("127.0.0.1");
  FakeSocket receptionist;
  FakeSocket robot_port;
  protocol::Reply ok;
  ok.status = protocol::ReplyStatus::Ok;
  ok.parameters = SimParameters{};
  protocol::Measures m;
  m.time = 0;
  m.buttons.stop = true;
  const std::string measures_text = protocol::encode_measures(m) + '\0';
  std::thread fake([&] {
    auto registration = receptionist.receive(Generous);
    if (!registration) return;
    robot_port.send_to(registration->sender, protocol::encode_reply(ok) + '\0');
    robot_port.send_to(registration->sender, measures_text);
    // Two answers, then silence: the agent steps three times.
    for (int answered = 1; answered <= 3; ++answered) {
      auto action = robot_port.receive(Generous);
      if (!action) return;
      if (answered < 3) robot_port.send_to(action->sender, measures_text);
    }
  });
  TimeRecordingBrain brain;
  AgentLoopConfig config;
  config.server = net::ServerAddress{"127.0.0.1", receptionist.port()};
  config.registration.name = "r";
  config.registration.id = 1;
  config.timeout = 1000ms;
  config.retry = 1000ms;
  const auto outcome = run_agent(link, brain, config);
  fake.join();
  EXPECT_EQ(outcome.status, LoopStatus::SimulatorSilent);
  EXPECT_EQ(outcome.message, "simulator silent for 1000 ms");
  EXPECT_EQ(brain.times.size(), 3U);
}

}  // namespace
}  // namespace tbots::agent_loop
