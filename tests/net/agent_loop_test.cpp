// The agent loop over a MemoryLink with a scripted simulator: registration outcomes, per-cycle rules
// (newest Measures, malformed skipped, Say dropped on encode error), silence and the end of the run.
#include "tbots/agent_loop/agent_loop.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <vector>

#include "tbots/agent/placeholder_brain.hpp"
#include "tbots/net/memory_link.hpp"
#include "tbots/protocol/codec.hpp"

namespace tbots::agent_loop {
namespace {

using namespace std::chrono_literals;
using net::AddressedDatagram;
using net::MemoryPeer;

constexpr std::uint16_t Receptionist = 6000;
constexpr std::uint16_t RobotPort = 41000;

std::string with_nul(std::string text) {
  text.push_back('\0');
  return text;
}

std::string ok_reply(int sim_time = 1800) {
  protocol::Reply reply;
  reply.status = protocol::ReplyStatus::Ok;
  reply.parameters = SimParameters{};
  reply.parameters->sim_time = sim_time;
  return with_nul(protocol::encode_reply(reply));
}

std::string refused_reply() {
  protocol::Reply reply;
  reply.status = protocol::ReplyStatus::Refused;
  return with_nul(protocol::encode_reply(reply));
}

std::string measures(Tick time, bool start = true, bool stop = false) {
  protocol::Measures m;
  m.time = time;
  m.collision = false;
  m.buttons.start = start;
  m.buttons.stop = stop;
  return with_nul(protocol::encode_measures(m));
}

AgentLoopConfig config_for_test() {
  AgentLoopConfig config;
  config.server = net::ServerAddress{"sim", Receptionist};
  config.registration.name = "t1";
  config.registration.id = 1;
  config.timeout = 1000ms;
  config.retry = 250ms;
  return config;
}

/// A brain that remembers the Times it saw and can be told to say something.
class RecordingBrain final : public agent::Brain {
 public:
  void start(const SimParameters& parameters) override { started_with = parameters; }
  protocol::Actions step(const protocol::Measures& m) override {
    times.push_back(m.time);
    protocol::Actions actions;
    actions.left_motor = 0.05;
    actions.right_motor = -0.05;
    actions.say = say;
    return actions;
  }
  void between_cycles() override {}
  [[nodiscard]] agent::IrMountingDeg ir_mounting_deg() const override { return mounting; }
  agent::IrMountingDeg mounting = agent::OfficialIrMountingDeg;
  std::optional<SimParameters> started_with;
  std::vector<Tick> times;
  std::optional<std::string> say;
};

/// Simulator script: Ok from RobotPort + Measures 1; then one Measures per Actions, Time 2, 3, ...
struct ScriptedSimulator {
  int stop_after = 1000;  ///< Actions answered before going silent
  int answered = 0;
  Tick next_time = 1;
  std::vector<AddressedDatagram> actions;

  void install(MemoryPeer& peer) {
    peer.set_responder([this](MemoryPeer& sim, const AddressedDatagram& sent) {
      if (sent.port == Receptionist) {
        sim.send_to_agent(RobotPort, ok_reply());
        sim.send_to_agent(RobotPort, measures(next_time++));
        return;
      }
      actions.push_back(sent);
      if (answered++ < stop_after) sim.send_to_agent(RobotPort, measures(next_time++));
    });
  }
};

TEST(AgentLoop, PlaceholderBrainActionsGoToTheReplyPortNulTerminated) {
  auto pair = net::make_memory_link_pair();
  ScriptedSimulator sim;
  sim.install(*pair.simulator);
  auto brain = agent::make_placeholder_brain();
  auto config = config_for_test();
  config.max_cycles = 5;
  const auto outcome = run_agent(*pair.agent, *brain, config);
  EXPECT_EQ(outcome.status, LoopStatus::CycleBudgetSpent) << outcome.message;
  EXPECT_EQ(outcome.exit_code(), 0);
  EXPECT_EQ(outcome.counters.cycles, 5U);
  ASSERT_EQ(sim.actions.size(), 5U);
  for (const auto& sent : sim.actions) {
    EXPECT_EQ(sent.port, RobotPort);
    ASSERT_FALSE(sent.bytes.empty());
    EXPECT_EQ(sent.bytes.back(), '\0');
    auto actions = protocol::decode_actions(sent.bytes);
    ASSERT_TRUE(actions.ok()) << actions.error().message();
    EXPECT_EQ(actions->left_motor, std::optional<double>(0.0));
    EXPECT_EQ(actions->right_motor, std::optional<double>(0.0));
    EXPECT_EQ(actions->sensor_requests,
              (std::vector<protocol::SensorName>{"IRSensor0", "IRSensor1", "IRSensor2", "IRSensor3"}));
    EXPECT_FALSE(actions->say);
  }
  ASSERT_TRUE(outcome.parameters);
  EXPECT_EQ(outcome.parameters->sim_time, 1800);
}

TEST(AgentLoop, RegistrationIsTheEncodedRobotElement) {
  auto pair = net::make_memory_link_pair();
  auto brain = agent::make_placeholder_brain();
  const auto outcome = run_agent(*pair.agent, *brain, config_for_test());
  EXPECT_EQ(outcome.status, LoopStatus::NoReply);
  auto first = pair.simulator->take_from_agent();
  ASSERT_TRUE(first);
  EXPECT_EQ(first->port, Receptionist);
  auto registration = protocol::decode_registration(first->bytes);
  ASSERT_TRUE(registration.ok()) << registration.error().message();
  EXPECT_EQ(registration->name, "t1");
  EXPECT_EQ(registration->id, 1);
}

TEST(AgentLoop, RegistrationNamesTheBrainsIrMountingUnlessItIsTheOfficialOne) {
  for (const agent::IrMountingDeg& mounting :
       {agent::IrMountingDeg{0.0, 45.0, -45.0, 180.0}, agent::OfficialIrMountingDeg}) {
    auto pair = net::make_memory_link_pair();
    RecordingBrain brain;
    brain.mounting = mounting;
    auto config = config_for_test();
    config.registration.ir_angles = {protocol::IrAngle{1, 90.0}};  // replaced: the brain decides
    run_agent(*pair.agent, brain, config);
    auto first = pair.simulator->take_from_agent();
    ASSERT_TRUE(first);
    auto registration = protocol::decode_registration(first->bytes);
    ASSERT_TRUE(registration.ok()) << registration.error().message();
    if (mounting == agent::OfficialIrMountingDeg) {
      EXPECT_TRUE(registration->ir_angles.empty());  // the plain <Robot/> of the official samples
      continue;
    }
    ASSERT_EQ(registration->ir_angles.size(), 4U);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(registration->ir_angles[i].id, static_cast<int>(i));
      EXPECT_DOUBLE_EQ(registration->ir_angles[i].angle_deg, mounting[i]);
    }
  }
}

TEST(AgentLoop, SilentSimulatorAtRegistrationIsNoReplyAfterRetries) {
  auto pair = net::make_memory_link_pair();
  auto brain = agent::make_placeholder_brain();
  const auto outcome = run_agent(*pair.agent, *brain, config_for_test());
  EXPECT_EQ(outcome.status, LoopStatus::NoReply);
  EXPECT_EQ(outcome.exit_code(), 1);
  EXPECT_NE(outcome.message.find("no reply from sim:6000 within 1000 ms"), std::string::npos)
      << outcome.message;
  EXPECT_EQ(pair.simulator->pending_from_agent(), 4U);  // 1000 ms / 250 ms
}

TEST(AgentLoop, RefusedRegistrationIsAnError) {
  auto pair = net::make_memory_link_pair();
  pair.simulator->set_responder(
      [](MemoryPeer& sim, const AddressedDatagram&) { sim.send_to_agent(RobotPort, refused_reply()); });
  RecordingBrain brain;
  const auto outcome = run_agent(*pair.agent, brain, config_for_test());
  EXPECT_EQ(outcome.status, LoopStatus::Refused);
  EXPECT_EQ(outcome.exit_code(), 1);
  EXPECT_NE(outcome.message.find("refused"), std::string::npos);
  EXPECT_FALSE(brain.started_with);
}

TEST(AgentLoop, BrainStartsWithTheReplyParameters) {
  auto pair = net::make_memory_link_pair();
  ScriptedSimulator sim;
  sim.install(*pair.simulator);
  RecordingBrain brain;
  auto config = config_for_test();
  config.max_cycles = 1;
  const auto outcome = run_agent(*pair.agent, brain, config);
  ASSERT_TRUE(brain.started_with);
  EXPECT_EQ(brain.started_with->n_requests_per_cycle, SimParameters{}.n_requests_per_cycle);
  EXPECT_EQ(outcome.counters.cycles, 1U);
}

TEST(AgentLoop, MalformedDatagramsOlderThanAGoodOneAreDroppedAsStale) {
  auto pair = net::make_memory_link_pair();
  int answered = 0;
  pair.simulator->set_responder([&](MemoryPeer& sim, const AddressedDatagram& sent) {
    if (sent.port == Receptionist) {
      sim.send_to_agent(RobotPort, ok_reply());
      sim.send_to_agent(RobotPort, "<Measures Time=\"x\"/>");
      sim.send_to_agent(RobotPort, measures(1));
      return;
    }
    ++answered;
    if (answered == 1) sim.send_to_agent(RobotPort, with_nul("<Garbage"));
    if (answered == 1) sim.send_to_agent(RobotPort, with_nul("<Measures Time=\"2\">"));
    if (answered <= 2) sim.send_to_agent(RobotPort, measures(answered + 1));
  });
  RecordingBrain brain;
  const auto outcome = run_agent(*pair.agent, brain, config_for_test());
  EXPECT_EQ(outcome.status, LoopStatus::SimulatorSilent);
  EXPECT_EQ(brain.times, (std::vector<Tick>{1, 2, 3}));
  EXPECT_EQ(outcome.counters.malformed, 0U);  // every malformed one was older than a good one
  EXPECT_EQ(outcome.counters.stale_dropped, 3U);
}

TEST(AgentLoop, AMalformedNewestDatagramIsCountedNotFatal) {
  auto pair = net::make_memory_link_pair();
  int answered = 0;
  pair.simulator->set_responder([&](MemoryPeer& sim, const AddressedDatagram& sent) {
    if (sent.port == Receptionist) {
      sim.send_to_agent(RobotPort, ok_reply());
      sim.send_to_agent(RobotPort, measures(1));
      return;
    }
    ++answered;
    if (answered == 1) sim.send_to_agent(RobotPort, with_nul("<Measures Time=\"oops\"/>"));
  });
  RecordingBrain brain;
  std::ostringstream log_text;
  auto config = config_for_test();
  config.log = LogSink{LogLevel::Warn, &log_text};
  const auto outcome = run_agent(*pair.agent, brain, config);
  EXPECT_EQ(outcome.status, LoopStatus::SimulatorSilent);
  EXPECT_EQ(brain.times, (std::vector<Tick>{1}));
  // Skipped, then the loop waited for more (and found silence), rather than failing on it.
  EXPECT_EQ(outcome.counters.malformed, 1U);
  EXPECT_EQ(outcome.counters.stale_dropped, 0U);
  EXPECT_NE(log_text.str().find("malformed"), std::string::npos);
}

TEST(AgentLoop, ActsOnTheNewestOfThreeQueuedMeasures) {
  auto pair = net::make_memory_link_pair();
  pair.simulator->set_responder([](MemoryPeer& sim, const AddressedDatagram& sent) {
    if (sent.port != Receptionist) return;
    sim.send_to_agent(RobotPort, ok_reply());
    for (Tick t = 1; t <= 3; ++t) sim.send_to_agent(RobotPort, measures(t));
  });
  RecordingBrain brain;
  const auto outcome = run_agent(*pair.agent, brain, config_for_test());
  EXPECT_EQ(brain.times, (std::vector<Tick>{3}));
  EXPECT_EQ(outcome.counters.stale_dropped, 2U);
  EXPECT_EQ(outcome.counters.datagrams_received, 3U);
}

TEST(AgentLoop, SimulatorSilenceEndsTheLoopWithAnError) {
  auto pair = net::make_memory_link_pair();
  ScriptedSimulator sim;
  sim.stop_after = 3;
  sim.install(*pair.simulator);
  RecordingBrain brain;
  const auto outcome = run_agent(*pair.agent, brain, config_for_test());
  EXPECT_EQ(outcome.status, LoopStatus::SimulatorSilent);
  EXPECT_EQ(outcome.exit_code(), 1);
  EXPECT_EQ(outcome.message, "simulator silent for 1000 ms");
  EXPECT_EQ(brain.times, (std::vector<Tick>{1, 2, 3, 4}));
}

TEST(AgentLoop, ForeignDatagramsAreCounted) {
  auto pair = net::make_memory_link_pair();
  ScriptedSimulator sim;
  sim.stop_after = 2;
  sim.install(*pair.simulator);
  pair.simulator->send_to_agent(50001, measures(99));  // queued before the reply: ignored at registration
  RecordingBrain brain;
  const auto outcome = run_agent(*pair.agent, brain, config_for_test());
  EXPECT_EQ(outcome.counters.foreign_ignored, 1U);
  EXPECT_EQ(brain.times, (std::vector<Tick>{1, 2, 3}));
}

TEST(AgentLoop, BadSayIsDroppedAndTheMotorsStillSent) {
  auto pair = net::make_memory_link_pair();
  ScriptedSimulator sim;
  sim.install(*pair.simulator);
  RecordingBrain brain;
  brain.say = std::string(101, 'a');  // over the 100-character limit
  auto config = config_for_test();
  config.max_cycles = 2;
  const auto outcome = run_agent(*pair.agent, brain, config);
  EXPECT_EQ(outcome.counters.say_dropped, 2U);
  ASSERT_EQ(sim.actions.size(), 2U);
  auto actions = protocol::decode_actions(sim.actions[0].bytes);
  ASSERT_TRUE(actions.ok()) << actions.error().message();
  EXPECT_EQ(actions->left_motor, std::optional<double>(0.05));
  EXPECT_EQ(actions->right_motor, std::optional<double>(-0.05));
  EXPECT_FALSE(actions->say);
}

TEST(AgentLoop, RunEndedPatternEndsCleanlyAfterNCycles) {
  auto pair = net::make_memory_link_pair();
  Tick answered = 0;
  pair.simulator->set_responder([&](MemoryPeer& sim, const AddressedDatagram& sent) {
    if (sent.port == Receptionist) {
      sim.send_to_agent(RobotPort, ok_reply(40));
      sim.send_to_agent(RobotPort, measures(39));
      return;
    }
    ++answered;
    // The official end: Time=SimTime first with Start On, then repeated with both Buttons Off.
    if (answered == 1) {
      sim.send_to_agent(RobotPort, measures(40, true, false));
    } else if (answered == 3) {
      sim.send_to_agent(RobotPort, measures(40, false, true));  // paused, not ended: resets the count
    } else {
      sim.send_to_agent(RobotPort, measures(40, false, false));
    }
  });
  RecordingBrain brain;
  auto config = config_for_test();
  config.ended_cycles = 3;
  const auto outcome = run_agent(*pair.agent, brain, config);
  EXPECT_EQ(outcome.status, LoopStatus::RunEnded) << outcome.message;
  EXPECT_EQ(outcome.exit_code(), 0);
  // 39, 40 (Start On), 40 ended, 40 paused, 40 ended, 40 ended, then the 3rd ended one stops the loop.
  EXPECT_EQ(brain.times.size(), 6U);
  EXPECT_EQ(answered, 6);
}

TEST(AgentLoop, RunHasEndedMeansBothButtonsOff) {
  SimParameters timed;
  timed.sim_time = 40;
  protocol::Measures m;
  m.time = 40;
  EXPECT_TRUE(run_has_ended(m, timed));
  m.buttons.start = true;  // running
  EXPECT_FALSE(run_has_ended(m, timed));
  m.buttons.start = false;
  m.buttons.stop = true;  // before the start, or paused
  EXPECT_FALSE(run_has_ended(m, timed));
  m.buttons.stop = false;
  m.time = 39;  // tbots-sim ends a run early when every robot has finished
  EXPECT_TRUE(run_has_ended(m, timed));
}

TEST(AgentLoop, InvalidConfigIsExitTwo) {
  auto pair = net::make_memory_link_pair();
  RecordingBrain brain;
  auto config = config_for_test();
  config.ended_cycles = 0;
  EXPECT_EQ(run_agent(*pair.agent, brain, config).exit_code(), 2);
  config = config_for_test();
  config.retry = 2000ms;
  EXPECT_EQ(run_agent(*pair.agent, brain, config).exit_code(), 2);
  EXPECT_EQ(pair.simulator->pending_from_agent(), 0U);
}

/// Records the order of its calls, and the simulator records when Actions arrive, in the same list.
class OrderBrain final : public agent::Brain {
 public:
  explicit OrderBrain(std::vector<std::string>& events) : events_(events) {}
  void start(const SimParameters&) override {}
  protocol::Actions step(const protocol::Measures& m) override {
    events_.push_back("step " + std::to_string(m.time));
    return protocol::Actions{};
  }
  void between_cycles() override { events_.push_back("between"); }
  [[nodiscard]] agent::IrMountingDeg ir_mounting_deg() const override { return agent::OfficialIrMountingDeg; }

 private:
  std::vector<std::string>& events_;
};

TEST(AgentLoop, BetweenCyclesRunsAfterTheActionsAreSent) {
  auto pair = net::make_memory_link_pair();
  std::vector<std::string> events;
  Tick next_time = 1;
  pair.simulator->set_responder([&](MemoryPeer& sim, const AddressedDatagram& sent) {
    if (sent.port == Receptionist) {
      sim.send_to_agent(RobotPort, ok_reply());
    } else {
      events.push_back("actions");
    }
    sim.send_to_agent(RobotPort, measures(next_time++));
  });
  OrderBrain brain(events);
  auto config = config_for_test();
  config.max_cycles = 3;
  const auto outcome = run_agent(*pair.agent, brain, config);
  EXPECT_EQ(outcome.status, LoopStatus::CycleBudgetSpent) << outcome.message;
  EXPECT_EQ(events, (std::vector<std::string>{"step 1", "actions", "between", "step 2", "actions", "between",
                                              "step 3", "actions", "between"}));
}

}  // namespace
}  // namespace tbots::agent_loop
