// Lock-step with autostart (docs/simulator.md "Pacing"): no cycle runs before the last of the N robots has
// registered, so when and in which order the registrations arrive changes nothing in the match.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "harness.hpp"

namespace tbots::server_test {
namespace {

constexpr int Robots = 3;

// 16 x 12, one wall in front of the robots (so the IR sensors see something), robots 3 units apart (they
// hear each other's Say).
Lab wall_lab() {
  Lab lab;
  lab.name = "sync start";
  lab.width = 16;
  lab.height = 12;
  lab.beacons.push_back(Beacon{Vec2{14, 6}, 2.0});
  lab.targets.push_back(Target{Vec2{14, 6}, 2.0});
  lab.walls.push_back(Wall{4.0, {Vec2{8, 2}, Vec2{9, 2}, Vec2{9, 10}, Vec2{8, 10}}});
  return lab;
}

Grid three_grid() {
  Grid g;
  g.positions = {GridPosition{Vec2{3, 3}, 0}, GridPosition{Vec2{3, 6}, 0}, GridPosition{Vec2{3, 9}, 0}};
  return g;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A deterministic agent whose actions depend on the noisy sensors: it steers by what its front IR sensor
/// saw (requested every cycle), and robot 1 says the time, so any change in a noise stream or in who heard
/// what shows.
std::string scripted_answer(std::size_t robot, const std::string& measures) {
  const double ir0 = std::stod(attribute(measures, "IRSensor", "Value").value_or("0"));
  std::string a =
      "<Actions LeftMotor=\"0.1\" RightMotor=\"" + std::to_string(0.12 - 0.02 * std::min(ir0, 3.0)) + "\">";
  if (robot == 0) a += "<Say><![CDATA[t" + std::to_string(measures_time(measures)) + "]]></Say>";
  return with_nul(a + "<SensorRequests IRSensor0=\"Yes\"/></Actions>");
}

/// A registered client and everything it received after its Reply.
struct Listener {
  TestClient client;
  std::vector<std::string> heard;
};

/// Registers `newcomer` and waits for its Reply while every listener answers each Measures it gets with
/// scripted_answer, as a live agent would. Everything the listeners get is appended to their `heard`.
bool register_answering(Listener& newcomer, std::uint16_t port, const std::string& registration,
                        std::vector<Listener*>& listeners) {
  newcomer.client.send_to(port, registration);
  for (;;) {
    std::vector<pollfd> fds{pollfd{newcomer.client.native_handle(), POLLIN, 0}};
    for (Listener* l : listeners) fds.push_back(pollfd{l->client.native_handle(), POLLIN, 0});
    if (::poll(fds.data(), fds.size(), static_cast<int>(ReceiveTimeout.count())) <= 0) return false;
    for (std::size_t i = 1; i < fds.size(); ++i) {
      if ((fds[i].revents & POLLIN) == 0) continue;
      Listener& l = *listeners[i - 1];
      const auto got = l.client.receive();
      if (!got) return false;
      l.heard.push_back(got->bytes);
      if (got->bytes.rfind("<Measures", 0) == 0) l.client.send(scripted_answer(i - 1, got->bytes));
    }
    if ((fds[0].revents & POLLIN) != 0) {
      const auto reply = newcomer.client.receive();
      if (!reply || reply->bytes.find("Status=\"Ok\"") == std::string::npos) return false;
      newcomer.client.set_peer_port(reply->port);
      listeners.push_back(&newcomer);
      return true;
    }
  }
}

sim_server::SimServerConfig start_config() {
  auto config = test_config();
  config.autostart = Robots;
  config.seed = 21;
  return config;
}

sim::World start_world() {
  SimParameters params;
  params.sim_time = 40;
  return sim::World(wall_lab(), three_grid(), params, 21);
}

struct Match {
  std::string trace;
  std::string result;
  std::vector<std::vector<std::string>> measures;  ///< per robot, every Measures it got, in order
};

enum class Arrival {
  Staggered,        ///< one by one, the earlier robots answering whatever they get meanwhile
  TogetherReverse,  ///< all queued before the server runs, slot 3 first
};

Match run_match(Arrival arrival, const std::string& tag) {
  const fs::path dir =
      fs::temp_directory_path() / ("tbots_sync_start_" + tag + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  Match out;
  out.measures.resize(Robots);
  {
    auto config = start_config();
    config.trace_path = (dir / "trace.jsonl").string();
    config.result_path = (dir / "result.json").string();
    ServerRun run(start_world(), three_grid(), config, ServerRun::Start::Later);
    std::vector<Listener> robots(Robots);
    std::vector<std::string> regs;
    for (int k = 1; k <= Robots; ++k) regs.push_back(robot_registration("s" + std::to_string(k), k));
    if (arrival == Arrival::Staggered) {
      run.start();
      std::vector<Listener*> registered;
      for (std::size_t k = 0; k + 1 < robots.size(); ++k) {
        EXPECT_TRUE(register_answering(robots[k], run.port(), regs[k], registered)) << "robot " << k + 1;
      }
      // The last one without listening meanwhile: what comes after it is for drive() below.
      EXPECT_TRUE(robots.back().client.register_at(run.port(), regs.back()));
    } else {
      for (std::size_t k = robots.size(); k-- > 0;) robots[k].client.send_to(run.port(), regs[k]);
      run.start();
      for (Listener& r : robots) {
        const auto reply = r.client.receive();
        EXPECT_TRUE(reply && reply->bytes.find("Status=\"Ok\"") != std::string::npos);
        if (reply) r.client.set_peer_port(reply->port);
      }
    }
    std::vector<TestClient*> clients;
    for (Listener& r : robots) {
      clients.push_back(&r.client);
      for (const std::string& d : r.heard) {
        if (d.rfind("<Measures", 0) == 0) out.measures[clients.size() - 1].push_back(d);
      }
    }
    const int cycles = drive(clients, [&](std::size_t i, const std::string& m) {
      out.measures[i].push_back(m);
      return scripted_answer(i, m);
    });
    EXPECT_GT(cycles, 40);
    EXPECT_EQ(run.join().reason, sim_server::EndReason::SimTime);
  }
  out.trace = read_file(dir / "trace.jsonl");
  out.result = read_file(dir / "result.json");
  fs::remove_all(dir);
  return out;
}

TEST(ServerSyncStart, AnEarlyRobotHearsNothingButItsReplyUntilTheLastRegistration) {
  ServerRun run(start_world(), three_grid(), start_config());
  std::vector<Listener> robots(Robots);
  std::vector<Listener*> registered;
  ASSERT_TRUE(register_answering(robots[0], run.port(), robot_registration("s1", 1), registered));
  ASSERT_TRUE(register_answering(robots[1], run.port(), robot_registration("s2", 2), registered));
  // Loopback delivery is synchronous: a Measures sent to robot 1 before robot 2's Reply (in a cycle run for
  // robot 1 alone) was queued ahead of that Reply, so register_answering has seen it.
  ASSERT_TRUE(robots[0].heard.empty()) << robots[0].heard.front();
  // Nothing until the last registration either: a marker queued now is robot 1's next datagram (the Measures
  // of cycle 1 follows it).
  TestClient marker;
  marker.send_to(robots[0].client.port(), "marker");
  ASSERT_TRUE(robots[2].client.register_at(run.port(), robot_registration("s3", 3)));
  const auto next = robots[0].client.receive();
  ASSERT_TRUE(next);
  EXPECT_EQ(next->bytes, "marker") << "robot 1 got Measures before the last registration";

  // From the last registration on, the lock-step as usual: cycle 1 (Ready -> Stopped), cycle 2 (autostart),
  // then Running.
  std::vector<TestClient*> clients{&robots[0].client, &robots[1].client, &robots[2].client};
  int cycle = 0;
  const int cycles = drive(clients, [&](std::size_t i, const std::string& m) {
    if (i == 0) ++cycle;
    if (cycle <= 2) {
      EXPECT_EQ(m.find("<Buttons Start=\"On\"") != std::string::npos, cycle == 2) << "cycle " << cycle << "\n"
                                                                                  << m;
    }
    EXPECT_EQ(measures_time(m), std::max(0, cycle - 2)) << "cycle " << cycle;
    return scripted_answer(i, m);
  });
  EXPECT_GT(cycles, 40);
  EXPECT_EQ(run.join().reason, sim_server::EndReason::SimTime);
  EXPECT_EQ(run.server().counters().sync_timeouts, 0U);
}

TEST(ServerSyncStart, WhenAndInWhichOrderRobotsRegisterChangesNothing) {
  const Match staggered = run_match(Arrival::Staggered, "staggered");
  const Match together = run_match(Arrival::TogetherReverse, "together");
  ASSERT_FALSE(staggered.trace.empty());
  ASSERT_GT(staggered.measures[0].size(), 40U);
  EXPECT_NE(staggered.measures[0][10].find("<IRSensor Id=\"0\""), std::string::npos)
      << staggered.measures[0][10];
  EXPECT_NE(staggered.measures[1][10].find("<Message From=\"1\">"), std::string::npos)
      << staggered.measures[1][10];
  EXPECT_EQ(staggered.trace, together.trace);
  EXPECT_EQ(staggered.result, together.result);
  for (std::size_t r = 0; r < staggered.measures.size(); ++r) {
    EXPECT_EQ(staggered.measures[r], together.measures[r]) << "robot " << r + 1;
  }
  // The registrations are all in the first line, in slot order.
  const std::string first_line = together.trace.substr(0, together.trace.find('\n'));
  EXPECT_NE(first_line.find(
                "{\"kind\":\"Registered\",\"slot\":1,\"text\":\"s1\"},{\"kind\":\"Registered\",\"slot\":2,"
                "\"text\":\"s2\"},{\"kind\":\"Registered\",\"slot\":3,\"text\":\"s3\"}"),
            std::string::npos)
      << first_line;
}

TEST(ServerSyncStart, TooFewRobotsEndByTheIdleTimeoutWithoutACycle) {
  auto config = start_config();
  config.idle_timeout = std::chrono::milliseconds(200);
  ServerRun run(start_world(), three_grid(), config, ServerRun::Start::Later);
  TestClient lonely;
  lonely.send_to(run.port(), robot_registration("lonely", 1));  // queued before the idle clock starts
  run.start();
  const auto reply = lonely.receive();
  ASSERT_TRUE(reply);
  EXPECT_NE(reply->bytes.find("Status=\"Ok\""), std::string::npos);
  const sim_server::RunSummary& summary = run.join();
  EXPECT_EQ(summary.reason, sim_server::EndReason::IdleTimeout);
  EXPECT_EQ(summary.cycles, 0U);
  EXPECT_EQ(run.server().counters().measures_sent, 0U);
  EXPECT_EQ(run.server().world().state(), sim::SimState::Ready);
  EXPECT_FALSE(lonely.receive(std::chrono::milliseconds(0))) << "nothing but the Reply";
}

}  // namespace
}  // namespace tbots::server_test
