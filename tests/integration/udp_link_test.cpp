// UdpLink against a scripted fake simulator on 127.0.0.1 (OS-chosen ports), replaying the official
// 2014 recording protocol_RTSS08Leg1.jsonl (robot 1). Every wait is bounded; no sleeps.
#include "tbots/net/udp_link.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <thread>

#include "integration/fake_socket.hpp"
#include "integration/recording.hpp"

namespace tbots::net {
namespace {

using namespace std::chrono_literals;
using testing::FakeSocket;

constexpr auto Generous = 10s;  // bound for a fake's wait; never reached when the code is right

ReplyVerdict classify(std::string_view datagram) {
  if (datagram.find("<Reply Status=\"Ok\"") != std::string_view::npos) return ReplyVerdict::Accepted;
  if (datagram.find("<Reply Status=\"Refused\"") != std::string_view::npos) return ReplyVerdict::Refused;
  return ReplyVerdict::NotAReply;
}

const std::string Registration = "<Robot Name=\"rec1\" Id=\"1\"></Robot>";
const std::string OkReply = std::string("<Reply Status=\"Ok\">\n</Reply>\n") + '\0';
const std::string RefusedReply = std::string("<Reply Status=\"Refused\"></Reply>\n") + '\0';

ServerAddress server_of(const FakeSocket& receptionist) {
  return ServerAddress{"127.0.0.1", receptionist.port()};
}

/// Registers `link` with a fake that answers the first registration with `reply` from `robot_port`.
Result<Datagram> register_with_reply(UdpLink& link, FakeSocket& receptionist, FakeSocket& robot_port,
                                     const std::string& reply, std::string* registration_seen = nullptr) {
  std::thread fake([&] {
    auto registration = receptionist.receive(Generous);
    if (!registration) return;
    if (registration_seen != nullptr) *registration_seen = registration->bytes;
    robot_port.send_to(registration->sender, reply);
  });
  auto result =
      link.register_robot(server_of(receptionist), Registration, RegisterTimeouts{5s, 10s}, classify);
  fake.join();
  return result;
}

std::vector<testing::RecordedDatagram> robot1_or_skip() {
  const auto path = testing::coop_recording("protocol_RTSS08Leg1.jsonl");
  if (!std::filesystem::exists(path)) return {};
  return testing::of_robot(testing::read_recording(path), 1);
}

TEST(UdpLink, ReplaysRecordingRobot1AndTalksOnlyToTheReplyPort) {
  const auto robot1 = robot1_or_skip();
  if (robot1.empty()) GTEST_SKIP() << "recording protocol_RTSS08Leg1.jsonl not found under " TBOTS_SHARED_DIR;
  ASSERT_EQ(robot1[0].dir, "robot->sim");
  ASSERT_EQ(robot1[1].dir, "sim->robot");
  ASSERT_NE(robot1[1].data.find("<Reply Status=\"Ok\""), std::string::npos);

  UdpLink link("127.0.0.1");
  FakeSocket receptionist;
  FakeSocket robot_port;  // the NEW port the Reply comes from
  std::string registration_seen;
  auto reply = register_with_reply(link, receptionist, robot_port, robot1[1].data, &registration_seen);
  ASSERT_TRUE(reply.ok()) << reply.error().message();
  EXPECT_EQ(*reply, robot1[1].data);
  EXPECT_EQ(registration_seen, Registration + '\0');
  ASSERT_TRUE(link.peer());
  EXPECT_EQ(link.peer()->port(), robot_port.port());

  int measures = 0;
  int actions = 0;
  for (std::size_t i = 2; i < robot1.size(); ++i) {
    const auto& line = robot1[i];
    if (line.dir == "sim->robot") {
      robot_port.send_to(link.local_endpoint(), line.data);
      auto got = link.receive(5s);
      ASSERT_TRUE(got) << "line " << i;
      EXPECT_EQ(*got, line.data);
      ++measures;
    } else {
      ASSERT_TRUE(link.send(line.data).ok());
      auto arrived = robot_port.receive(Generous);
      ASSERT_TRUE(arrived) << "line " << i;
      EXPECT_EQ(arrived->bytes, line.data);
      EXPECT_EQ(arrived->sender.port(), link.local_endpoint().port());
      ++actions;
    }
  }
  EXPECT_GT(measures, 100);
  EXPECT_GT(actions, 50);
  EXPECT_EQ(receptionist.drain(), 0) << "an Actions datagram went to the registration port";
  EXPECT_EQ(link.counters().registrations_sent, 1U);
  EXPECT_EQ(link.counters().datagrams_received, static_cast<std::uint64_t>(measures));
  EXPECT_EQ(link.counters().datagrams_sent, static_cast<std::uint64_t>(actions));
  EXPECT_EQ(link.counters().foreign_ignored, 0U);
}

TEST(UdpLink, DatagramFromAThirdSocketIsIgnoredAndCounted) {
  UdpLink link("127.0.0.1");
  FakeSocket receptionist;
  FakeSocket robot_port;
  FakeSocket intruder;
  ASSERT_TRUE(register_with_reply(link, receptionist, robot_port, OkReply).ok());
  intruder.send_to(link.local_endpoint(), "<Measures Time=\"99\"/>");
  receptionist.send_to(link.local_endpoint(), "<Measures Time=\"98\"/>");
  robot_port.send_to(link.local_endpoint(), "<Measures Time=\"1\"/>");
  auto got = link.receive(5s);
  ASSERT_TRUE(got);
  EXPECT_EQ(*got, "<Measures Time=\"1\"/>");
  EXPECT_EQ(link.counters().foreign_ignored, 2U);
  EXPECT_EQ(link.counters().datagrams_received, 1U);
}

TEST(UdpLink, ThreeQueuedMeasuresGiveTheNewestAndTwoStale) {
  UdpLink link("127.0.0.1");
  FakeSocket receptionist;
  FakeSocket robot_port;
  ASSERT_TRUE(register_with_reply(link, receptionist, robot_port, OkReply).ok());
  for (int t = 1; t <= 3; ++t) {
    robot_port.send_to(link.local_endpoint(), "<Measures Time=\"" + std::to_string(t) + "\"/>");
  }
  auto got = link.receive_newest(5s);
  ASSERT_TRUE(got);
  EXPECT_EQ(*got, "<Measures Time=\"3\"/>");
  EXPECT_EQ(link.counters().stale_dropped, 2U);
  EXPECT_EQ(link.counters().datagrams_received, 3U);
}

TEST(UdpLink, ReceiveTimesOutWithNothing) {
  UdpLink link("127.0.0.1");
  FakeSocket receptionist;
  FakeSocket robot_port;
  ASSERT_TRUE(register_with_reply(link, receptionist, robot_port, OkReply).ok());
  EXPECT_EQ(link.receive(20ms), std::nullopt);
  EXPECT_EQ(link.receive_newest(20ms), std::nullopt);
  // The link still works after a timeout.
  robot_port.send_to(link.local_endpoint(), "m");
  EXPECT_EQ(link.receive(5s), std::optional<Datagram>("m"));
}

TEST(UdpLink, ASpinningWaitGetsTheNewestAndStillTimesOut) {
  UdpLink link("127.0.0.1");
  link.set_spin_window(1000us);
  FakeSocket receptionist;
  FakeSocket robot_port;
  ASSERT_TRUE(register_with_reply(link, receptionist, robot_port, OkReply).ok());
  // Nothing comes: the spin (the first wait spins) and the sleep after it end at the timeout.
  EXPECT_EQ(link.receive_newest(20ms), std::nullopt);
  // That wait was longer than the window, so this one sleeps at once; then both queued ones are read.
  robot_port.send_to(link.local_endpoint(), "<Measures Time=\"1\"/>");
  robot_port.send_to(link.local_endpoint(), "<Measures Time=\"2\"/>");
  EXPECT_EQ(link.receive_newest(5s), std::optional<Datagram>("<Measures Time=\"2\"/>"));
  // A spinning wait (the last one was short) finds a queued datagram too.
  robot_port.send_to(link.local_endpoint(), "<Measures Time=\"3\"/>");
  EXPECT_EQ(link.receive_newest(5s), std::optional<Datagram>("<Measures Time=\"3\"/>"));
  EXPECT_EQ(link.counters().stale_dropped, 1U);
  EXPECT_EQ(link.counters().datagrams_received, 3U);
}

TEST(UdpLink, SilentSimulatorGetsRetriesThenAnError) {
  UdpLink link("127.0.0.1");
  FakeSocket receptionist;  // never answers
  auto reply =
      link.register_robot(server_of(receptionist), Registration, RegisterTimeouts{100ms, 350ms}, classify);
  ASSERT_FALSE(reply.ok());
  EXPECT_NE(reply.error().message().find("no reply"), std::string::npos) << reply.error().message();
  EXPECT_EQ(link.counters().registrations_sent, 4U);  // ceil(350 / 100)
  int seen = 0;
  while (auto registration = receptionist.try_receive()) {
    EXPECT_EQ(registration->bytes, Registration + '\0');
    ++seen;
  }
  EXPECT_EQ(seen, 4);
  EXPECT_FALSE(link.has_peer());
  EXPECT_FALSE(link.send("x").ok());
}

TEST(UdpLink, GarbageDuringRegistrationIsCountedAndDoesNotCountAsAReply) {
  UdpLink link("127.0.0.1");
  FakeSocket receptionist;  // never answers
  FakeSocket intruder;
  for (int i = 0; i < 5; ++i) intruder.send_to(link.local_endpoint(), "<Measures Time=\"1\"/>");
  auto reply =
      link.register_robot(server_of(receptionist), Registration, RegisterTimeouts{100ms, 200ms}, classify);
  EXPECT_FALSE(reply.ok());
  EXPECT_EQ(link.counters().foreign_ignored, 5U);
  EXPECT_EQ(link.counters().registrations_sent, 2U);  // garbage is no reply: the retry still goes out
  EXPECT_EQ(receptionist.drain(), 2);
}

TEST(UdpLink, FirstOkIsKeptAndTheLateRefusalIgnored) {
  UdpLink link("127.0.0.1");
  FakeSocket receptionist;
  FakeSocket ok_port;
  FakeSocket refused_port;
  int registrations_seen = 0;
  std::thread fake([&] {
    // Slow simulator: it answers only after the agent's retry has arrived (PROTOCOL.md 1.3).
    auto first = receptionist.receive(Generous);
    auto second = receptionist.receive(Generous);
    if (!first || !second) return;
    registrations_seen = 2;
    ok_port.send_to(first->sender, OkReply);
    refused_port.send_to(second->sender, RefusedReply);
  });
  auto reply =
      link.register_robot(server_of(receptionist), Registration, RegisterTimeouts{200ms, 20s}, classify);
  fake.join();
  ASSERT_EQ(registrations_seen, 2);
  ASSERT_TRUE(reply.ok()) << reply.error().message();
  EXPECT_EQ(*reply, OkReply);
  ASSERT_TRUE(link.peer());
  EXPECT_EQ(link.peer()->port(), ok_port.port());
  EXPECT_GE(link.counters().registrations_sent, 2U);

  ok_port.send_to(link.local_endpoint(), "<Measures Time=\"0\"/>");
  EXPECT_EQ(link.receive(5s), std::optional<Datagram>("<Measures Time=\"0\"/>"));
  EXPECT_EQ(link.counters().foreign_ignored, 1U);  // the Refused from the other port
  ASSERT_TRUE(link.send("<Actions/>").ok());
  auto arrived = ok_port.receive(Generous);
  ASSERT_TRUE(arrived);
  EXPECT_EQ(arrived->bytes, "<Actions/>");
  EXPECT_EQ(refused_port.drain(), 0);
}

TEST(UdpLink, RefusalOfTheOnlyRegistrationIsReturned) {
  UdpLink link("127.0.0.1");
  FakeSocket receptionist;
  FakeSocket refused_port;
  auto reply = register_with_reply(link, receptionist, refused_port, RefusedReply);
  ASSERT_TRUE(reply.ok());
  EXPECT_EQ(*reply, RefusedReply);
  EXPECT_FALSE(link.has_peer());
  EXPECT_EQ(link.counters().registrations_sent, 1U);
}

TEST(UdpLink, BindsAnEphemeralPortAndRejectsABadBindAddress) {
  UdpLink a("127.0.0.1");
  UdpLink b("127.0.0.1");
  EXPECT_NE(a.local_endpoint().port(), 0);
  EXPECT_NE(a.local_endpoint().port(), b.local_endpoint().port());
  EXPECT_THROW(UdpLink("not-an-address"), std::exception);
}

}  // namespace
}  // namespace tbots::net
