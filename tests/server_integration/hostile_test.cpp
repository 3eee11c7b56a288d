// Hostile input to the server with bystanders: whatever one client (or a stranger) sends, the server keeps
// running and every other robot still gets one well-formed Measures each cycle and is not moved by it.
// Cases: foreign ports and addresses, oversize datagrams, a registration flood, hostile Say texts,
// non-finite and huge motor values, viewer commands from unregistered ports.
#include <gtest/gtest.h>

#include <map>
#include <memory>

#include "harness.hpp"
#include "tbots/protocol/codec.hpp"

namespace tbots::server_test {
namespace {

// Open 28 x 14 arena, no inner walls. Slots 1-3 within 8 units of each other (they hear each other), slots 4
// and 5 ten units away (they do not), all facing +x with room to drive.
Lab open_lab() {
  Lab lab;
  lab.name = "open";
  lab.width = 28;
  lab.height = 14;
  lab.beacons.push_back(Beacon{Vec2{24, 7}, 2.0});
  lab.targets.push_back(Target{Vec2{24, 7}, 2.0});
  return lab;
}

Grid open_grid() {
  Grid g;
  g.positions = {GridPosition{Vec2{4, 7}, 0}, GridPosition{Vec2{4, 4}, 0}, GridPosition{Vec2{4, 10}, 0},
                 GridPosition{Vec2{14, 7}, 0}, GridPosition{Vec2{14, 10}, 0}};
  return g;
}

/// Lock-step server on the open arena (motor noise 0), autostart with `robots`.
std::unique_ptr<ServerRun> open_server(int robots, int sim_time,
                                       ServerRun::Start when = ServerRun::Start::Now) {
  SimParameters params;
  params.sim_time = sim_time;
  params.motors_noise = 0.0;
  auto config = test_config();
  config.autostart = robots;
  return std::make_unique<ServerRun>(sim::World(open_lab(), open_grid(), params, 9), open_grid(), config,
                                     when);
}

/// Registrations of clients 1..n at slots 1..n.
std::vector<std::string> registrations(std::size_t n) {
  std::vector<std::string> regs;
  for (std::size_t i = 0; i < n; ++i) {
    std::string name = "h";  // appended: GCC 12 reports a false -Wrestrict for "h" + std::to_string(...)
    name += std::to_string(i + 1);
    regs.push_back(robot_registration(name, static_cast<int>(i + 1)));
  }
  return regs;
}

/// Registers clients 1..n at slots 1..n of an open_server(n, ...) (see register_for_autostart).
bool register_robots(const std::vector<TestClient*>& clients, std::uint16_t port) {
  return register_for_autostart(clients, port, registrations(clients.size()));
}

/// Per robot: every Measures decodes, its time never goes back and grows by at most one a cycle.
class SoundMeasures {
 public:
  void check(std::size_t robot, const std::string& m) {
    const auto decoded = protocol::decode_measures(m);
    EXPECT_TRUE(decoded.ok()) << "robot " << robot + 1 << ": "
                              << (decoded.ok() ? "" : decoded.error().message()) << "\n"
                              << m;
    const long t = measures_time(m);
    const auto it = last_.find(robot);
    if (it != last_.end()) {
      EXPECT_TRUE(t == it->second || t == it->second + 1)
          << "robot " << robot + 1 << ": " << it->second << " -> " << t;
    }
    last_[robot] = t;
    ++checked_;
  }
  [[nodiscard]] int checked() const { return checked_; }

 private:
  std::map<std::size_t, long> last_;
  int checked_ = 0;
};

/// After drive(): the match ran past SimTime; waits for the server and returns its counters.
const sim_server::ServerCounters& finished(ServerRun& run, int cycles, int sim_time) {
  EXPECT_GT(cycles, sim_time);
  run.join();
  return run.server().counters();
}

/// The bystanders answered only <Actions/>: they never moved.
void expect_at_start(const sim::World& world, std::initializer_list<int> slots) {
  for (int slot : slots) {
    const sim::RobotStatus s = world.status(slot);
    const GridPosition start = open_grid().positions[static_cast<std::size_t>(slot - 1)];
    EXPECT_EQ(s.pose.position.x, start.position.x) << "slot " << slot;
    EXPECT_EQ(s.pose.position.y, start.position.y) << "slot " << slot;
    EXPECT_NE(s.state, sim::RobotState::Removed) << "slot " << slot;
  }
}

const std::string FullPower = with_nul("<Actions LeftMotor=\"0.15\" RightMotor=\"0.15\"/>");

TEST(ServerHostile, ForeignPortsAreIgnoredAndOthersUnaffected) {
  auto run = open_server(3, 12);
  TestClient r1, r2, r3, stranger;
  ASSERT_TRUE(register_robots({&r1, &r2, &r3}, run->port()));
  SoundMeasures sound;
  int cycle = 0;
  const int cycles = drive({&r1, &r2, &r3}, [&](std::size_t i, const std::string& m) {
    sound.check(i, m);
    if (i == 0 && ++cycle == 3) {
      // Full power to every robot's server port from a socket that never registered, and junk to the
      // registration port.
      for (TestClient* r : {&r1, &r2, &r3}) stranger.send_to(r->peer_port(), FullPower);
      stranger.send_to(run->port(), with_nul("<Actions LeftMotor=\"0.15\"/>"));
    }
    return with_nul("<Actions/>");
  });
  const auto& c = finished(*run, cycles, 12);
  EXPECT_EQ(c.foreign_datagrams, 3U);
  EXPECT_EQ(c.bad_registrations, 1U);
  EXPECT_EQ(c.malformed_actions, 0U);
  EXPECT_EQ(sound.checked(), 3 * (cycles - 1));
  expect_at_start(run->server().world(), {1, 2, 3});
}

TEST(ServerHostile, SamePortFromAnotherAddressIsForeign) {
  auto run = open_server(2, 8);
  TestClient r1, r2;
  ASSERT_TRUE(register_robots({&r1, &r2}, run->port()));
  // 127.0.0.2 is on the loopback interface of Linux; the impostor takes the very port robot 1 registered
  // from, so only the address tells it apart.
  std::unique_ptr<TestClient> impostor;
  try {
    impostor = std::make_unique<TestClient>("127.0.0.2", r1.port());
  } catch (const std::exception& e) {
    // Let the match end before skipping.
    drive({&r1, &r2}, [](std::size_t, const std::string&) { return with_nul("<Actions/>"); });
    GTEST_SKIP() << "cannot bind 127.0.0.2:" << r1.port() << " (" << e.what()
                 << "): the other-address case is not checked on this machine";
  }
  SoundMeasures sound;
  int cycle = 0;
  const int cycles = drive({&r1, &r2}, [&](std::size_t i, const std::string& m) {
    sound.check(i, m);
    if (i == 0 && ++cycle == 3) {
      impostor->send_to(r1.peer_port(), FullPower);
      impostor->send_to(r2.peer_port(), FullPower);
    }
    return with_nul("<Actions/>");
  });
  EXPECT_EQ(finished(*run, cycles, 8).foreign_datagrams, 2U);
  expect_at_start(run->server().world(), {1, 2});
}

// An Actions datagram of exactly `size` bytes (no NUL), padded with blanks inside the start tag.
std::string padded_actions(std::size_t size) {
  const std::string head = "<Actions LeftMotor=\"0.1\" RightMotor=\"0.1\"";
  std::string d = head + std::string(size - head.size() - 2, ' ') + "/>";
  return d;
}

TEST(ServerHostile, OversizeDatagramsAreCutAndRefused) {
  auto run = open_server(3, 14);
  TestClient r1, r2, r3, stranger;
  ASSERT_TRUE(register_robots({&r1, &r2, &r3}, run->port()));
  constexpr std::size_t MaxUdpPayload = 65507;  // the largest IPv4 UDP datagram
  const std::string huge(MaxUdpPayload, 'x');
  const std::string huge_xml = padded_actions(MaxUdpPayload);
  ASSERT_EQ(padded_actions(1023).size(), 1023U);
  SoundMeasures sound;
  int cycle = 0;
  const int cycles = drive({&r1, &r2, &r3}, [&](std::size_t i, const std::string& m) {
    sound.check(i, m);
    if (i != 0) return with_nul("<Actions/>");
    switch (++cycle) {
      case 2:
        stranger.send_to(run->port(), huge);     // registration port: bad registration
        stranger.send_to(r2.peer_port(), huge);  // a robot's port, foreign
        return huge;                             // robot 1's own port: malformed
      case 3:
        return huge_xml;  // well-formed, but cut at 1023 bytes: malformed
      case 4:
        return padded_actions(1024);  // one byte over the official buffer: cut, malformed
      case 5:
        return padded_actions(1023);  // exactly the official buffer: applied
      default:
        return with_nul("<Actions/>");
    }
  });
  const auto& c = finished(*run, cycles, 14);
  EXPECT_EQ(c.malformed_actions, 3U);
  EXPECT_EQ(c.bad_registrations, 1U);
  EXPECT_EQ(c.foreign_datagrams, 1U);
  // Only the 1023-byte datagram moved robot 1; the others stayed put.
  EXPECT_GT(run->server().world().status(1).pose.position.x, 4.0);
  expect_at_start(run->server().world(), {2, 3});
}

TEST(ServerHostile, RegistrationFloodFillsTheFreeSlotsAndRefusesTheRest) {
  // Five slots. Two robots take slots 1 and 2; then 200 sockets ask for any free slot. All of it is queued
  // before the server runs, so the whole flood is read in its first cycle, in this order.
  auto server = open_server(5, 10, ServerRun::Start::Later);
  ServerRun& run = *server;
  TestClient b1, b2;
  b1.send_to(run.port(), robot_registration("b1", 1));
  b2.send_to(run.port(), robot_registration("b2", 2));
  constexpr int Flood = 200;
  std::vector<std::unique_ptr<TestClient>> flood;
  for (int i = 0; i < Flood; ++i) {
    flood.push_back(std::make_unique<TestClient>());
    flood.back()->send_to(run.port(), robot_registration("flood" + std::to_string(i), 0));
  }
  run.start();
  for (TestClient* b : {&b1, &b2}) {
    const auto reply = b->receive();
    ASSERT_TRUE(reply);
    ASSERT_NE(reply->bytes.find("Status=\"Ok\""), std::string::npos);
    b->set_peer_port(reply->port);
  }
  std::vector<TestClient*> driven{&b1, &b2};
  int refused = 0;
  for (auto& f : flood) {
    const auto reply = f->receive();
    ASSERT_TRUE(reply) << "every registration gets one answer";
    if (reply->bytes.find("Status=\"Ok\"") != std::string::npos) {
      f->set_peer_port(reply->port);
      driven.push_back(f.get());
    } else {
      EXPECT_EQ(reply->bytes, std::string("<Reply Status=\"Refused\"></Reply>\n") + '\0');
      ++refused;
    }
  }
  EXPECT_EQ(driven.size(), 5U);
  EXPECT_EQ(refused, Flood - 3);
  SoundMeasures sound;
  const int cycles = drive(driven, [&](std::size_t i, const std::string& m) {
    sound.check(i, m);
    return with_nul("<Actions/>");
  });
  const auto& c = finished(run, cycles, 10);
  EXPECT_EQ(run.join().reason, sim_server::EndReason::SimTime);
  EXPECT_EQ(c.robots_registered, 5U);
  EXPECT_EQ(c.refused_registrations, static_cast<std::uint64_t>(Flood - 3));
  EXPECT_EQ(c.sync_timeouts, 0U);
  // A refused client hears nothing more.
  for (auto& f : flood) {
    if (f->peer_port() == 0) {
      EXPECT_FALSE(f->receive(std::chrono::milliseconds(0)));
    }
  }
}

std::string say_actions(const std::string& inner) {
  return with_nul("<Actions><Say>" + inner + "</Say></Actions>");
}

TEST(ServerHostile, HostileSayNeverReachesOtherMeasures) {
  auto run = open_server(4, 20);
  TestClient r1, r2, r3, r4;
  ASSERT_TRUE(register_robots({&r1, &r2, &r3, &r4}, run->port()));
  struct Line {
    std::string datagram;
    std::optional<std::string> heard;  ///< the text robots 1-3 hear in the next cycle, if any
  };
  const std::vector<Line> script{
      {with_nul("<Actions/>"), std::nullopt},
      {say_actions("<![CDATA[a]]]]><![CDATA[>b]]>"),
       std::nullopt},                                      // two CDATA sections make "a]]>b": dropped
      {say_actions("a]]>b"), std::nullopt},                // raw "]]>" in text: refused either way
      {say_actions("<![CDATA[caf\xe9]]>"), std::nullopt},  // a Latin-1 byte: dropped
      {say_actions("\xc3\xa9t\xc3\xa9"), std::nullopt},    // UTF-8: dropped
      {say_actions("a\x01"
                   "b"),
       std::nullopt},                                                      // a control character
      {say_actions("&lt;/Message&gt;&amp;"), std::string("</Message>&")},  // markup as text: carried safely
      {say_actions("ok"), std::string("ok")},                              // the radio still works
  };
  SoundMeasures sound;
  int cycle = 0;
  int heard_checks = 0;
  const int cycles = drive({&r1, &r2, &r3, &r4}, [&](std::size_t i, const std::string& m) -> std::string {
    sound.check(i, m);
    if (i == 0) ++cycle;
    const int previous = cycle - 1;  // what robot 1 said in the previous cycle
    if (previous >= 0 && previous < static_cast<int>(script.size())) {
      const auto decoded = protocol::decode_measures(m);
      if (decoded.ok()) {
        const auto& heard = script[static_cast<std::size_t>(previous)].heard;
        const bool in_range = i != 3;
        if (heard && in_range) {
          EXPECT_EQ(decoded->messages.size(), 1U) << m;
          if (!decoded->messages.empty()) {
            EXPECT_EQ(decoded->messages[0].from, 1);
            EXPECT_EQ(decoded->messages[0].text, *heard);
          }
        } else {
          EXPECT_TRUE(decoded->messages.empty()) << "cycle " << cycle << " robot " << i + 1 << "\n" << m;
        }
        ++heard_checks;
      }
    }
    if (i == 0 && cycle < static_cast<int>(script.size()))
      return script[static_cast<std::size_t>(cycle)].datagram;
    return with_nul("<Actions/>");
  });
  EXPECT_EQ(heard_checks, 4 * static_cast<int>(script.size()));
  const auto& c = finished(*run, cycles, 20);
  // Each hostile text is either refused with its datagram (malformed) or dropped from it (the rest applies).
  EXPECT_EQ(c.dropped_says + c.malformed_actions, 5U);
  expect_at_start(run->server().world(), {1, 2, 3, 4});
}

TEST(ServerHostile, NonFiniteMotorsAreRefusedHugeOnesClampedOthersUnaffected) {
  auto run = open_server(4, 16);
  TestClient r1, r2, r3, r4;
  ASSERT_TRUE(register_robots({&r1, &r2, &r3, &r4}, run->port()));
  // Robot 1 (attacker) and robot 3 (control) start at the same x and face +x. In the first running cycle
  // robot 1 asks for 1e308 and robot 3 for 0.15; afterwards robot 1 sends only values that must be refused
  // (a refused datagram changes nothing: motor inputs persist). Both must end at the same x.
  const std::vector<std::string> attacks{
      "<Actions LeftMotor=\"1e999\" RightMotor=\"1e999\"/>",  // overflows: refused
      "<Actions LeftMotor=\"nan\" RightMotor=\"NaN\"/>",      // not a number: refused
      "<Actions LeftMotor=\"inf\" RightMotor=\"-inf\"/>",     // refused
      "<Actions LeftMotor=\"-infinity\" RightMotor=\"0\"/>",  // refused
      "<Actions LeftMotor=\"0x10\" RightMotor=\"0\"/>",       // hexadecimal: refused
      "<Actions LeftMotor=\"\" RightMotor=\"0\"/>",           // empty: refused
  };
  SoundMeasures sound;
  bool huge_sent = false;
  std::size_t attack = 0;
  const int cycles = drive({&r1, &r2, &r3, &r4}, [&](std::size_t i, const std::string& m) {
    sound.check(i, m);
    EXPECT_EQ(m.find("nan"), std::string::npos) << m;
    EXPECT_EQ(m.find("inf"), std::string::npos) << m;
    const bool running = m.find("<Buttons Start=\"On\"") != std::string::npos;
    if (!running) return with_nul("<Actions/>");
    if (i == 0 && !huge_sent) return with_nul("<Actions LeftMotor=\"1e308\" RightMotor=\"1e308\"/>");
    if (i == 2 && !huge_sent) {
      huge_sent = true;
      return FullPower;
    }
    if (i == 0 && attack < attacks.size()) return with_nul(attacks[attack++]);
    return with_nul("<Actions/>");
  });
  EXPECT_TRUE(huge_sent);
  EXPECT_EQ(attack, attacks.size());
  EXPECT_EQ(finished(*run, cycles, 16).malformed_actions, attacks.size());
  const auto& world = run->server().world();
  const sim::RobotStatus attacker = world.status(1);
  const sim::RobotStatus control = world.status(3);
  EXPECT_GT(control.pose.position.x, 5.0);
  EXPECT_EQ(attacker.pose.position.x, control.pose.position.x) << "1e308 acts as 0.15";
  EXPECT_EQ(attacker.pose.heading_rad, control.pose.heading_rad);
  expect_at_start(world, {2, 4});
}

TEST(ServerHostile, ViewerCommandsFromUnregisteredPortsAreIgnored) {
  // No autostart: only the registered viewer may start the run.
  SimParameters params;
  params.sim_time = 6;
  auto config = test_config();
  ServerRun run(sim::World(open_lab(), open_grid(), params, 9), open_grid(), config);
  TestClient viewer, r1, r2, stranger;
  ASSERT_TRUE(viewer.register_at(run.port(), with_nul("<View/>")));
  ASSERT_TRUE(register_in_turn({&r1, &r2}, run.port(), registrations(2), with_nul("<Actions/>")));
  SoundMeasures sound;
  int cycle = 0;
  bool started = false;
  const int cycles = drive({&r1, &r2}, [&](std::size_t i, const std::string& m) {
    sound.check(i, m);
    while (viewer.receive(std::chrono::milliseconds(0))) {
    }
    const bool running = m.find("<Buttons Start=\"On\"") != std::string::npos;
    if (i != 0) return with_nul("<Actions/>");
    ++cycle;
    if (cycle <= 6) {
      EXPECT_FALSE(running) << "cycle " << cycle << ": started by a stranger";
      EXPECT_EQ(measures_time(m), 0);
    }
    switch (cycle) {
      case 2:
        stranger.send_to(viewer.peer_port(), with_nul("<Start/>"));  // a viewer's port, not its endpoint
        stranger.send_to(viewer.peer_port(), with_nul("<Robot Id=\"2\" Removed=\"Yes\"/>"));
        break;
      case 3:
        stranger.send_to(run.port(), with_nul("<Start/>"));
        break;  // the registration port
      case 4:
        stranger.send_to(r1.peer_port(), with_nul("<Start/>"));
        break;  // a robot's port
      case 6:
        viewer.send(with_nul("<Start/>"));  // the real viewer still can
        break;
      default:
        break;
    }
    started = started || running;
    return with_nul("<Actions/>");
  });
  EXPECT_TRUE(started);
  const auto& c = finished(run, cycles, 6);
  EXPECT_EQ(run.join().reason, sim_server::EndReason::SimTime);
  EXPECT_EQ(c.foreign_datagrams, 3U);  // two at the viewer's port, one at robot 1's
  EXPECT_EQ(c.bad_registrations, 1U);  // <Start/> is not a registration
  EXPECT_EQ(c.malformed_actions, 0U);
  expect_at_start(run.server().world(), {1, 2});
}

}  // namespace
}  // namespace tbots::server_test
