// Network fault injection (Parameters network_faults, docs/simulator.md) over real UDP: each fault happens at
// about its configured rate with a fixed seed, acts as documented, and the lock-step server neither stalls on
// lost Measures nor waits for Actions it already received.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <memory>
#include <thread>

#include "harness.hpp"
#include "tbots/agent/placeholder_brain.hpp"
#include "tbots/agent_loop/agent_loop.hpp"
#include "tbots/net/udp_link.hpp"
#include "tbots/protocol/codec.hpp"

namespace tbots::server_test {
namespace {

/// One scripted robot and what it saw.
struct Robot {
  TestClient client;
  int datagrams = 0;  ///< Measures datagrams received, copies included
  int copies = 0;     ///< datagrams identical to the one before: the second copy of a duplicated Measures
  int answers = 0;    ///< Actions datagrams sent
  int malformed = 0;  ///< datagrams that did not decode as Measures
  bool time_went_back = false;
  long last_time = -1;
  std::string last;
};

using Robots = std::vector<std::unique_ptr<Robot>>;

Robots make_robots(int n) {
  Robots robots;
  for (int i = 0; i < n; ++i) robots.push_back(std::make_unique<Robot>());
  return robots;
}

sim::World leg1(SimParameters params, std::uint64_t seed) {
  return sim::World(load_lab_or_throw(leg1_lab_path()), load_grid_or_throw(leg1_grid_path()), params, seed);
}

/// Lock-step, autostart with every robot; the fault streams get the same seed as the world.
sim_server::SimServerConfig fault_config(int robots, std::uint64_t seed) {
  auto config = test_config();
  config.autostart = robots;
  config.seed = seed;
  return config;
}

/// Registers every robot (slots 1..n) before the server runs, so all registrations are read in its first
/// cycle and the number of cycles, hence of fault draws, does not depend on timing. Then starts it and reads
/// the Replies.
bool register_all(ServerRun& run, Robots& robots) {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    robots[i]->client.send_to(run.port(),
                              robot_registration("f" + std::to_string(i + 1), static_cast<int>(i + 1)));
  }
  run.start();
  for (auto& r : robots) {
    const auto reply = r->client.receive();
    if (!reply || reply->bytes.find("Status=\"Ok\"") == std::string::npos) return false;
    r->client.set_peer_port(reply->port);
  }
  return true;
}

/// Answers every Measures once with answer(robot index, measures) (not the second copy of a duplicated one,
/// not the end-of-run ones, nothing from Time >= sim_time on: those answers would arrive after the end and
/// be dropped uncounted), until run() has returned. Each wait is bounded; false if the server fell silent.
template <typename Answer>
bool answer_until_done(ServerRun& run, Robots& robots, long sim_time, Answer answer) {
  for (;;) {
    std::vector<pollfd> fds;
    for (auto& r : robots) fds.push_back(pollfd{r->client.native_handle(), POLLIN, 0});
    fds.push_back(pollfd{run.done_fd(), POLLIN, 0});
    if (::poll(fds.data(), fds.size(), static_cast<int>(ReceiveTimeout.count())) <= 0) return false;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      if ((fds[i].revents & POLLIN) == 0) continue;
      Robot& r = *robots[i];
      auto got = r.client.receive(std::chrono::milliseconds(0));
      if (!got) continue;
      ++r.datagrams;
      if (got->bytes == r.last) {
        ++r.copies;
        continue;
      }
      r.last = got->bytes;
      if (!protocol::decode_measures(got->bytes).ok()) {
        ++r.malformed;
        continue;
      }
      const long t = measures_time(got->bytes);
      r.time_went_back = r.time_went_back || t < r.last_time;
      r.last_time = t;
      if (run_ended(got->bytes) || t >= sim_time) continue;
      r.client.send(answer(i, got->bytes));
      ++r.answers;
    }
    if ((fds.back().revents & POLLIN) != 0) return true;
  }
}

std::string empty_actions(std::size_t, const std::string&) {
  return with_nul("<Actions/>");
}

int total(const Robots& robots, int Robot::*field) {
  int n = 0;
  for (const auto& r : robots) n += (*r).*field;
  return n;
}

void expect_well_formed_and_ordered(const Robots& robots) {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    EXPECT_EQ(robots[i]->malformed, 0) << "robot " << i + 1;
    EXPECT_FALSE(robots[i]->time_went_back) << "robot " << i + 1;
  }
}

double ratio(std::uint64_t part, std::uint64_t whole) {
  return whole == 0 ? 0.0 : static_cast<double>(part) / static_cast<double>(whole);
}

/// What one scripted match under faults gave.
struct FaultRun {
  bool completed = false;  ///< registered, and answered until run() returned
  sim_server::RunSummary summary;
  sim_server::ServerCounters counters;
  Robots robots;
  [[nodiscard]] std::uint64_t answers() const {
    return static_cast<std::uint64_t>(total(robots, &Robot::answers));
  }
};

/// A whole lock-step match of n scripted robots on Leg1; world and fault streams seeded with `seed`.
template <typename Answer>
FaultRun run_faulted(const SimParameters& params, int n, std::uint64_t seed, Answer answer,
                     sim_server::SimServerConfig config) {
  FaultRun out;
  out.robots = make_robots(n);
  ServerRun run(leg1(params, seed), load_grid_or_throw(leg1_grid_path()), config, ServerRun::Start::Later);
  out.completed =
      register_all(run, out.robots) && answer_until_done(run, out.robots, params.sim_time, answer);
  out.summary = run.join();
  out.counters = run.server().counters();
  return out;
}

template <typename Answer>
FaultRun run_faulted(const SimParameters& params, int n, std::uint64_t seed, Answer answer) {
  return run_faulted(params, n, seed, answer, fault_config(n, seed));
}

/// The match reached SimTime, the lock-step never timed out, every Measures seen was sound.
void expect_a_clean_run(const FaultRun& r) {
  EXPECT_TRUE(r.completed);
  EXPECT_EQ(r.summary.reason, sim_server::EndReason::SimTime);
  EXPECT_EQ(r.counters.sync_timeouts, 0U);
  expect_well_formed_and_ordered(r.robots);
}

/// Default parameters with this SimTime and these faults.
SimParameters faulted(int sim_time, const NetworkFaults& faults) {
  SimParameters params;
  params.sim_time = sim_time;
  params.network_faults = faults;
  return params;
}

TEST(ServerFaults, LostMeasuresAreNotWaitedFor) {
  TBOTS_REQUIRE_SHARED();
  const FaultRun r = run_faulted(faulted(300, {.measures_loss = 0.2}), 3, 21, empty_actions);
  // A robot whose Measures was lost is not waited for (no sync timeout); nothing else is faulted.
  expect_a_clean_run(r);
  const auto& c = r.counters;
  const std::uint64_t draws = c.measures_sent + c.dropped_measures;
  EXPECT_EQ(draws, 3 * c.cycles);  // every robot had a frame every cycle
  EXPECT_NEAR(ratio(c.dropped_measures, draws), 0.2, 0.04) << c.dropped_measures << " of " << draws;
  EXPECT_EQ(c.duplicated_measures, 0U);
  EXPECT_LE(static_cast<std::uint64_t>(total(r.robots, &Robot::datagrams)), c.measures_sent);
  EXPECT_EQ(total(r.robots, &Robot::copies), 0);
  // Every answer given was applied: the server never gave up on one.
  EXPECT_EQ(c.actions_applied, r.answers());
}

TEST(ServerFaults, EveryMeasuresLostStillRunsToTheEnd) {
  TBOTS_REQUIRE_SHARED();
  // Nobody can answer: each next cycle starts at once.
  const FaultRun r = run_faulted(faulted(30, {.measures_loss = 1.0}), 2, 4, empty_actions);
  expect_a_clean_run(r);
  EXPECT_EQ(r.summary.final_cycle, 30);
  EXPECT_EQ(r.counters.measures_sent, 0U);
  EXPECT_EQ(r.counters.dropped_measures, 2 * r.counters.cycles);
  EXPECT_EQ(total(r.robots, &Robot::datagrams), 0);
}

TEST(ServerFaults, DuplicatedMeasuresArriveTwice) {
  TBOTS_REQUIRE_SHARED();
  const FaultRun r = run_faulted(faulted(300, {.measures_duplicate = 0.3}), 3, 22, empty_actions);
  expect_a_clean_run(r);
  const auto& c = r.counters;
  const std::uint64_t frames = 3 * c.cycles;
  EXPECT_EQ(c.measures_sent, frames + c.duplicated_measures);
  EXPECT_NEAR(ratio(c.duplicated_measures, frames), 0.3, 0.05) << c.duplicated_measures << " of " << frames;
  // The copies the robots saw (the last cycles' may still be in flight when run() returns).
  EXPECT_GT(total(r.robots, &Robot::copies), 0);
  EXPECT_LE(static_cast<std::uint64_t>(total(r.robots, &Robot::copies)), c.duplicated_measures);
  EXPECT_EQ(c.actions_applied, r.answers());
}

TEST(ServerFaults, LostActionsAreNeverApplied) {
  TBOTS_REQUIRE_SHARED();
  const FaultRun r = run_faulted(faulted(300, {.actions_loss = 0.25}), 3, 23, empty_actions);
  // A lost Actions still ended the robot's turn in the lock-step: it arrived, then the fault discarded it.
  expect_a_clean_run(r);
  const auto& c = r.counters;
  EXPECT_EQ(c.actions_applied + c.dropped_actions, r.answers());
  EXPECT_NEAR(ratio(c.dropped_actions, r.answers()), 0.25, 0.05)
      << c.dropped_actions << " of " << r.answers();
  EXPECT_EQ(c.dropped_measures + c.duplicated_measures + c.delayed_actions + c.duplicated_actions, 0U);
}

TEST(ServerFaults, DuplicatedActionsAreAppliedTwice) {
  TBOTS_REQUIRE_SHARED();
  const fs::path trace =
      fs::temp_directory_path() / ("tbots_faults_trace_" + std::to_string(::getpid()) + ".jsonl");
  auto config = fault_config(3, 24);
  config.trace_path = trace.string();
  // Three requests a cycle under the limit of four: a datagram applied twice makes six, two of them refused.
  const std::string three_requests =
      with_nul("<Actions><SensorRequests IRSensor0=\"Yes\" IRSensor1=\"Yes\" IRSensor2=\"Yes\"/></Actions>");
  const FaultRun r = run_faulted(
      faulted(300, {.actions_duplicate = 0.3}), 3, 24,
      [&](std::size_t, const std::string&) { return three_requests; }, config);
  expect_a_clean_run(r);
  const auto& c = r.counters;
  EXPECT_EQ(c.actions_applied, r.answers() + c.duplicated_actions);
  EXPECT_NEAR(ratio(c.duplicated_actions, r.answers()), 0.3, 0.05)
      << c.duplicated_actions << " of " << r.answers();
  std::ifstream in(trace);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(static_cast<std::uint64_t>(count_of(text, "\"kind\":\"RequestRefused\"")),
            2 * c.duplicated_actions);
  EXPECT_EQ(static_cast<std::uint64_t>(count_of(text, "\"kind\":\"ActionsDuplicated\"")),
            c.duplicated_actions);
  fs::remove(trace);
}

/// One robot that lights EndLed in answer to the Measures of Time 5: the run ends (all finished) at the
/// time of the step that applied it.
FaultRun end_led_at_time_5(int delay) {
  return run_faulted(faulted(40, {.actions_delay = delay}), 1, 25, [](std::size_t, const std::string& m) {
    return with_nul(measures_time(m) == 5 ? "<Actions EndLed=\"On\"/>" : "<Actions/>");
  });
}

TEST(ServerFaults, DelayedActionsActThatManyCyclesLater) {
  TBOTS_REQUIRE_SHARED();
  const FaultRun now = end_led_at_time_5(0);
  EXPECT_TRUE(now.completed);
  EXPECT_EQ(now.summary.reason, sim_server::EndReason::AllFinished);
  EXPECT_EQ(now.summary.final_cycle, 6);  // read in the cycle after Measures(5), as official
  EXPECT_EQ(now.counters.delayed_actions, 0U);
  const FaultRun late = end_led_at_time_5(3);
  EXPECT_TRUE(late.completed);
  EXPECT_EQ(late.summary.reason, sim_server::EndReason::AllFinished);
  EXPECT_EQ(late.summary.final_cycle, 9);
  const auto& c = late.counters;
  // Every Actions was held back (but the answer to the last Measures, which came after the end); the
  // lock-step did not wait for the held ones (it had received them).
  EXPECT_EQ(c.delayed_actions, late.answers() - 1);
  EXPECT_EQ(c.sync_timeouts, 0U);
  // Those still held when the run ended were never applied.
  EXPECT_LT(c.actions_applied, c.delayed_actions);
}

TEST(ServerFaults, AllFaultsAtOnceTheMatchRunsToTheEnd) {
  TBOTS_REQUIRE_SHARED();
  const NetworkFaults all{.measures_loss = 0.15,
                          .measures_duplicate = 0.15,
                          .actions_loss = 0.15,
                          .actions_duplicate = 0.15,
                          .actions_delay = 2};
  const FaultRun r = run_faulted(faulted(200, all), 5, 26, [](std::size_t i, const std::string&) {
    return with_nul(i % 2 == 0 ? "<Actions LeftMotor=\"0.1\" RightMotor=\"0.05\"/>" : "<Actions/>");
  });
  expect_a_clean_run(r);
  const auto& c = r.counters;
  EXPECT_EQ(r.summary.final_cycle, 200);
  EXPECT_GT(c.dropped_measures, 0U);
  EXPECT_GT(c.duplicated_measures, 0U);
  EXPECT_GT(c.dropped_actions, 0U);
  EXPECT_GT(c.duplicated_actions, 0U);
  EXPECT_GT(c.delayed_actions, 0U);
  EXPECT_EQ(c.malformed_actions, 0U);
  for (const auto& robot : r.robots) EXPECT_GT(robot->answers, 100);
}

/// Our agent loop (real UDP link, placeholder brain) against lost, duplicated and late traffic: it keeps
/// only the newest of queued copies and ends cleanly when the run ends.
TEST(ServerFaults, AgentLoopsRideOutLostDuplicatedAndDelayedTraffic) {
  TBOTS_REQUIRE_SHARED();
  const SimParameters params = faulted(
      150, {.measures_loss = 0.1, .measures_duplicate = 0.5, .actions_loss = 0.1, .actions_delay = 1});
  constexpr int N = 2;
  auto config = fault_config(N, 27);
  config.linger = 20;
  ServerRun run(leg1(params, 27), load_grid_or_throw(leg1_grid_path()), config);
  std::vector<agent_loop::LoopOutcome> outcomes(N);
  std::vector<std::thread> agents;
  for (int k = 0; k < N; ++k) {
    agents.emplace_back([&, k] {
      net::UdpLink link("127.0.0.1");
      const auto brain = agent::make_placeholder_brain();
      agent_loop::AgentLoopConfig loop;
      loop.server = net::ServerAddress{"127.0.0.1", run.port()};
      loop.registration.kind = protocol::ClientKind::Robot;
      loop.registration.name = "agent" + std::to_string(k + 1);
      loop.registration.id = k + 1;
      // As run-team and tbots-compete run tbot against tbots-sim: in lock-step the linger Measures come back
      // to back, and receive_newest may see only one of them.
      loop.ended_cycles = 1;
      outcomes[static_cast<std::size_t>(k)] = agent_loop::run_agent(link, *brain, loop);
    });
  }
  for (auto& t : agents) t.join();
  const auto& summary = run.join();
  const auto& c = run.server().counters();
  EXPECT_EQ(summary.reason, sim_server::EndReason::SimTime);
  EXPECT_EQ(c.sync_timeouts, 0U);
  EXPECT_GT(c.duplicated_measures, 0U);
  EXPECT_GT(c.dropped_measures, 0U);
  std::uint64_t handled = 0;
  for (const auto& o : outcomes) {
    EXPECT_EQ(o.status, agent_loop::LoopStatus::RunEnded) << o.message;
    EXPECT_EQ(o.counters.malformed, 0U);
    EXPECT_GT(o.counters.cycles, 100U);
    // Every datagram from the simulator was handed to the brain, skipped as stale, or ended the run.
    EXPECT_EQ(o.counters.datagrams_received, o.counters.cycles + o.counters.stale_dropped + 1U);
    handled += o.counters.cycles + o.counters.stale_dropped;
  }
  // The copies reached the agents: without them each could handle at most one Measures per cycle of the run.
  // Whether a copy is skipped as stale (queued beside its original when the agent looks) or answered as a
  // Measures of its own depends on how fast the agent's thread wakes, so this test does not say which (it
  // asked for stale skips once, and a quiet machine answered every copy); the skipping itself is tested with
  // datagrams queued on purpose (udp_link_test, agent_loop_udp_test, agent_loop_test).
  EXPECT_GT(handled, static_cast<std::uint64_t>(N) * static_cast<std::uint64_t>(params.sim_time));
}

}  // namespace
}  // namespace tbots::server_test
