// net::UdpSocket, DatagramReader and poll_until on 127.0.0.1 (OS-chosen ports). Every wait is bounded.
#include "tbots/net/udp_socket.hpp"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <string>

namespace tbots::net {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

const auto Loopback = boost::asio::ip::make_address_v4("127.0.0.1");

UdpSocket bound() {
  return bind_or_throw(Loopback, 0);
}

std::string datagram(int i) {
  // Not "d" + to_string(i): g++ 12 -O2 warns about it (-Wrestrict, a known false alarm).
  std::string text = "d";
  text += std::to_string(i);
  return text;
}

TEST(UdpSocket, BindsAnEphemeralPortAndReportsAPortInUse) {
  const UdpSocket a = bound();
  ASSERT_TRUE(a.is_open());
  EXPECT_NE(a.local_endpoint().port(), 0);
  EXPECT_EQ(a.local_endpoint().address(), Loopback);
  std::error_code error;
  const UdpSocket b(Loopback, a.local_endpoint().port(), error);
  EXPECT_TRUE(error);
  EXPECT_FALSE(b.is_open());
  EXPECT_THROW(bind_or_throw(Loopback, a.local_endpoint().port()), std::runtime_error);
  EXPECT_THROW(parse_bind_address("localhost"), std::runtime_error);
}

TEST(UdpSocket, AMovedSocketKeepsItsPort) {
  UdpSocket a = bound();
  const auto port = a.local_endpoint().port();
  UdpSocket b = std::move(a);
  EXPECT_FALSE(a.is_open());  // NOLINT(bugprone-use-after-move): the moved-from state is specified
  EXPECT_EQ(b.local_endpoint().port(), port);
}

TEST(DatagramReader, ReadsWhatIsQueuedInBatchesInArrivalOrder) {
  const UdpSocket receiver = bound();
  const UdpSocket sender = bound();
  DatagramReader reader(4);
  EXPECT_EQ(reader.read(receiver).count, 0U);  // nothing queued: no wait, no error
  EXPECT_FALSE(reader.read(receiver).error);
  for (int i = 0; i < 10; ++i) ASSERT_FALSE(sender.send_to(datagram(i), receiver.local_endpoint()));
  int next = 0;
  for (const std::size_t expected : {4U, 4U, 2U, 0U}) {
    const DatagramReader::Batch batch = reader.read(receiver);
    ASSERT_FALSE(batch.error);
    ASSERT_EQ(batch.count, expected);
    for (std::size_t i = 0; i < batch.count; ++i) {
      EXPECT_EQ(reader.bytes(i), datagram(next++));
      EXPECT_EQ(reader.sender(i), sender.local_endpoint());
    }
  }
  ASSERT_FALSE(sender.send_to("x", receiver.local_endpoint()));
  ASSERT_FALSE(sender.send_to("y", receiver.local_endpoint()));
  EXPECT_EQ(reader.read(receiver, 1).count, 1U);  // the limit
  EXPECT_EQ(reader.bytes(0), "x");
}

TEST(DatagramReader, TheLargestUdpPayloadArrivesWhole) {
  const UdpSocket receiver = bound();
  const UdpSocket sender = bound();
  const std::string big(65507, 'b');
  ASSERT_FALSE(sender.send_to(big, receiver.local_endpoint()));
  DatagramReader reader(2);
  const DatagramReader::Batch batch = reader.read(receiver);
  ASSERT_EQ(batch.count, 1U);
  EXPECT_EQ(reader.bytes(0), big);
}

TEST(PollUntil, ReturnsAtThePastDeadlineOrWhenReadable) {
  const UdpSocket receiver = bound();
  const UdpSocket sender = bound();
  std::array<pollfd, 1> fds{pollfd{receiver.native_handle(), POLLIN, 0}};
  EXPECT_EQ(poll_until(fds, Clock::now() - 1s), 0);
  EXPECT_EQ(poll_until(fds, Clock::now() + 20ms), 0);
  ASSERT_FALSE(sender.send_to("m", receiver.local_endpoint()));
  fds[0].revents = 0;
  EXPECT_EQ(poll_until(fds, Clock::now() + 10s), 1);
  EXPECT_NE(fds[0].revents & POLLIN, 0);
  fds[0].revents = 0;
  EXPECT_EQ(poll_until(fds, Clock::time_point::max()), 1);  // no deadline: returns for the queued datagram
}

TEST(PollSpinning, ReturnsAtTheEndOfTheWindowOrWhenReadable) {
  const UdpSocket receiver = bound();
  const UdpSocket sender = bound();
  std::array<pollfd, 1> fds{pollfd{receiver.native_handle(), POLLIN, 0}};
  EXPECT_EQ(poll_spinning(fds, Clock::now() - 1s), 0);
  EXPECT_EQ(poll_spinning(fds, Clock::now() + 2ms), 0);
  ASSERT_FALSE(sender.send_to("m", receiver.local_endpoint()));
  // Loopback delivers within the send; the window is only the bound of a broken test.
  EXPECT_EQ(poll_spinning(fds, Clock::now() + 10s), 1);
  EXPECT_NE(fds[0].revents & POLLIN, 0);
  EXPECT_EQ(poll_spinning(fds, Clock::now() - 1s), 1);  // a window already over still takes a first look
}

}  // namespace
}  // namespace tbots::net
