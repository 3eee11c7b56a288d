#pragma once
// One UDP socket of a scripted fake simulator, on 127.0.0.1 with an OS-chosen port and its own
// io_context (so it may live on another thread than the agent). Waits are bounded by a timeout.
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace tbots::testing {

class FakeSocket {
 public:
  using Endpoint = boost::asio::ip::udp::endpoint;
  struct Packet {
    std::string bytes;
    Endpoint sender;
  };

  FakeSocket() : socket_(io_, Endpoint(boost::asio::ip::make_address_v4("127.0.0.1"), 0)) {
    socket_.non_blocking(true);
  }

  [[nodiscard]] Endpoint endpoint() const { return socket_.local_endpoint(); }
  [[nodiscard]] std::uint16_t port() const { return socket_.local_endpoint().port(); }

  void send_to(const Endpoint& to, std::string_view bytes) {
    socket_.send_to(boost::asio::buffer(bytes.data(), bytes.size()), to);
  }

  /// A datagram already queued, without waiting.
  std::optional<Packet> try_receive() {
    Packet packet;
    std::string buffer(65536, '\0');
    boost::system::error_code ec;
    const std::size_t n = socket_.receive_from(boost::asio::buffer(buffer), packet.sender, 0, ec);
    if (ec) return std::nullopt;
    packet.bytes = buffer.substr(0, n);
    return packet;
  }

  /// The next datagram, or nullopt after `timeout` (a generous bound, not a measured figure).
  std::optional<Packet> receive(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      if (auto packet = try_receive()) return packet;
      if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
      bool done = false;
      socket_.async_wait(boost::asio::ip::udp::socket::wait_read,
                         [&](const boost::system::error_code&) { done = true; });
      io_.restart();
      io_.run_one_until(deadline);
      if (!done) {
        socket_.cancel();
        io_.restart();
        io_.run();
        return try_receive();
      }
    }
  }

  /// Number of datagrams queued now (drains them).
  int drain() {
    int n = 0;
    while (try_receive()) ++n;
    return n;
  }

 private:
  boost::asio::io_context io_;
  boost::asio::ip::udp::socket socket_;
};

}  // namespace tbots::testing
