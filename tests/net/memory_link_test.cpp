// MemoryLink: the registration rule of PROTOCOL.md 1.3 and the peer/newest rules, without sockets.
#include "tbots/net/memory_link.hpp"

#include <gtest/gtest.h>

#include <string>

namespace tbots::net {
namespace {

using namespace std::chrono_literals;

constexpr std::uint16_t Receptionist = 6000;
const std::string OkReply = std::string("<Reply Status=\"Ok\"></Reply>\n") + '\0';
const std::string RefusedReply = std::string("<Reply Status=\"Refused\"></Reply>\n") + '\0';

ReplyVerdict classify(std::string_view datagram) {
  if (datagram.find("<Reply Status=\"Ok\"") != std::string_view::npos) return ReplyVerdict::Accepted;
  if (datagram.find("<Reply Status=\"Refused\"") != std::string_view::npos) return ReplyVerdict::Refused;
  return ReplyVerdict::NotAReply;
}

const ServerAddress Server{"sim", Receptionist};
const RegisterTimeouts Timeouts{100ms, 350ms};  // 4 attempts

TEST(MemoryLink, RegistrationIsNulTerminatedAndRepliesComeFromANewPort) {
  auto pair = make_memory_link_pair();
  pair.simulator->set_responder([](MemoryPeer& sim, const AddressedDatagram& sent) {
    if (sent.port == Receptionist) sim.send_to_agent(40001, OkReply);
  });
  auto reply = pair.agent->register_robot(Server, "<Robot Name=\"a\" Id=\"1\"></Robot>", Timeouts, classify);
  ASSERT_TRUE(reply.ok()) << reply.error().message();
  EXPECT_EQ(*reply, OkReply);
  EXPECT_EQ(pair.agent->peer_port(), 40001);
  auto registration = pair.simulator->take_from_agent();
  ASSERT_TRUE(registration);
  EXPECT_EQ(registration->port, Receptionist);
  EXPECT_EQ(registration->bytes, std::string("<Robot Name=\"a\" Id=\"1\"></Robot>") + '\0');

  ASSERT_TRUE(pair.agent->send("<Actions/>").ok());
  auto action = pair.simulator->take_from_agent();
  ASSERT_TRUE(action);
  EXPECT_EQ(action->port, 40001);
  EXPECT_EQ(action->bytes, "<Actions/>");
  EXPECT_EQ(pair.agent->counters().registrations_sent, 1U);
  EXPECT_EQ(pair.agent->counters().datagrams_sent, 1U);
}

TEST(MemoryLink, SendBeforeRegistrationIsAnError) {
  auto pair = make_memory_link_pair();
  EXPECT_FALSE(pair.agent->send("x").ok());
  EXPECT_FALSE(pair.agent->has_peer());
  EXPECT_EQ(pair.simulator->pending_from_agent(), 0U);
}

TEST(MemoryLink, SilentSimulatorGetsEveryRetryThenAnError) {
  auto pair = make_memory_link_pair();
  auto reply = pair.agent->register_robot(Server, "<Robot/>", Timeouts, classify);
  ASSERT_FALSE(reply.ok());
  EXPECT_NE(reply.error().message().find("no reply"), std::string::npos);
  EXPECT_EQ(pair.agent->counters().registrations_sent, 4U);
  EXPECT_EQ(pair.simulator->pending_from_agent(), 4U);
  EXPECT_FALSE(pair.agent->has_peer());
}

TEST(MemoryLink, FirstRefusalIsTheAnswerWhenOnlyOneRegistrationWasSent) {
  auto pair = make_memory_link_pair();
  pair.simulator->set_responder(
      [](MemoryPeer& sim, const AddressedDatagram&) { sim.send_to_agent(40002, RefusedReply); });
  auto reply = pair.agent->register_robot(Server, "<Robot/>", Timeouts, classify);
  ASSERT_TRUE(reply.ok());
  EXPECT_EQ(*reply, RefusedReply);
  EXPECT_EQ(pair.agent->counters().registrations_sent, 1U);
  EXPECT_FALSE(pair.agent->has_peer());
}

TEST(MemoryLink, OkToTheFirstAttemptWinsOverARefusedRetry) {
  auto pair = make_memory_link_pair();
  int registrations = 0;
  // The simulator is slow: it answers only once the retry has arrived, Ok first, then the refusal.
  pair.simulator->set_responder([&](MemoryPeer& sim, const AddressedDatagram&) {
    if (++registrations == 2) {
      sim.send_to_agent(40003, OkReply);
      sim.send_to_agent(40004, RefusedReply);
    }
  });
  auto reply = pair.agent->register_robot(Server, "<Robot/>", Timeouts, classify);
  ASSERT_TRUE(reply.ok());
  EXPECT_EQ(*reply, OkReply);
  EXPECT_EQ(pair.agent->peer_port(), 40003);
  EXPECT_EQ(pair.agent->counters().registrations_sent, 2U);
  pair.simulator->send_to_agent(40003, "m1");
  EXPECT_EQ(pair.agent->receive(10ms), std::optional<Datagram>("m1"));
  EXPECT_EQ(pair.agent->counters().foreign_ignored, 1U);  // the late Refused
}

TEST(MemoryLink, RefusedRetryThenLateOkStillKeepsTheOk) {
  auto pair = make_memory_link_pair();
  int registrations = 0;
  pair.simulator->set_responder([&](MemoryPeer& sim, const AddressedDatagram&) {
    if (++registrations == 2) {
      sim.send_to_agent(40005, RefusedReply);
      sim.send_to_agent(40006, OkReply);
    }
  });
  auto reply = pair.agent->register_robot(Server, "<Robot/>", Timeouts, classify);
  ASSERT_TRUE(reply.ok());
  EXPECT_EQ(*reply, OkReply);
  EXPECT_EQ(pair.agent->peer_port(), 40006);
}

TEST(MemoryLink, GarbageDuringRegistrationIsCountedAndIgnored) {
  auto pair = make_memory_link_pair();
  pair.simulator->set_responder([](MemoryPeer& sim, const AddressedDatagram&) {
    sim.send_to_agent(1234, "not xml");
    sim.send_to_agent(40007, OkReply);
  });
  auto reply = pair.agent->register_robot(Server, "<Robot/>", Timeouts, classify);
  ASSERT_TRUE(reply.ok());
  EXPECT_EQ(pair.agent->counters().foreign_ignored, 1U);
  EXPECT_EQ(pair.agent->counters().registrations_sent, 1U);
}

TEST(MemoryLink, DatagramsFromOtherPortsAreIgnoredAndCounted) {
  auto pair = make_memory_link_pair();
  pair.simulator->set_responder([](MemoryPeer& sim, const AddressedDatagram& sent) {
    if (sent.port == Receptionist) sim.send_to_agent(40008, OkReply);
  });
  ASSERT_TRUE(pair.agent->register_robot(Server, "<Robot/>", Timeouts, classify).ok());
  pair.simulator->send_to_agent(Receptionist, "from 6000");
  pair.simulator->send_to_agent(50000, "intruder");
  pair.simulator->send_to_agent(40008, "measures");
  EXPECT_EQ(pair.agent->receive(10ms), std::optional<Datagram>("measures"));
  EXPECT_EQ(pair.agent->counters().foreign_ignored, 2U);
  EXPECT_EQ(pair.agent->receive(10ms), std::nullopt);
}

TEST(MemoryLink, ReceiveNewestDropsTheStaleOnes) {
  auto pair = make_memory_link_pair();
  pair.simulator->set_responder([](MemoryPeer& sim, const AddressedDatagram& sent) {
    if (sent.port == Receptionist) sim.send_to_agent(40009, OkReply);
  });
  ASSERT_TRUE(pair.agent->register_robot(Server, "<Robot/>", Timeouts, classify).ok());
  pair.simulator->send_to_agent(40009, "t1");
  pair.simulator->send_to_agent(40009, "t2");
  pair.simulator->send_to_agent(777, "foreign");
  pair.simulator->send_to_agent(40009, "t3");
  EXPECT_EQ(pair.agent->receive_newest(10ms), std::optional<Datagram>("t3"));
  EXPECT_EQ(pair.agent->counters().stale_dropped, 2U);
  EXPECT_EQ(pair.agent->counters().foreign_ignored, 1U);
  EXPECT_EQ(pair.agent->counters().datagrams_received, 3U);
  EXPECT_EQ(pair.agent->receive_newest(10ms), std::nullopt);
}

TEST(MemoryLink, BadTimeoutsAreRejected) {
  auto pair = make_memory_link_pair();
  EXPECT_FALSE(pair.agent->register_robot(Server, "<Robot/>", RegisterTimeouts{0ms, 10ms}, classify).ok());
  EXPECT_FALSE(pair.agent->register_robot(Server, "<Robot/>", RegisterTimeouts{20ms, 10ms}, classify).ok());
  EXPECT_EQ(pair.agent->counters().registrations_sent, 0U);
}

}  // namespace
}  // namespace tbots::net
