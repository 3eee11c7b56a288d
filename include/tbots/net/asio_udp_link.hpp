#pragma once
// Link over UDP/IPv4 with Boost.Asio on an injected io_context (PROTOCOL.md 1.1). The link runs the
// io_context itself, on the calling thread, only while one of its calls waits; nothing else may run the
// same io_context concurrently.
#include <array>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "tbots/net/link.hpp"

namespace tbots::net {

/// Receive buffer size: larger than any UDP/IPv4 payload, so nothing is ever truncated.
inline constexpr std::size_t ReceiveBufferBytes = 65536;

class AsioUdpLink final : public Link {
 public:
  /// Binds an ephemeral UDP port on `bind_address` (an IPv4 literal). Throws boost::system::system_error
  /// or std::runtime_error when the address is bad or the bind fails (start-up failure).
  explicit AsioUdpLink(boost::asio::io_context& io, const std::string& bind_address = "0.0.0.0");

  Result<Datagram> register_robot(const ServerAddress& server, std::string_view registration,
                                  const RegisterTimeouts& timeouts, const ReplyClassifier& classify) override;
  Status send(std::string_view datagram) override;
  std::optional<Datagram> receive(std::chrono::milliseconds timeout) override;
  std::optional<Datagram> receive_newest(std::chrono::milliseconds timeout) override;
  [[nodiscard]] bool has_peer() const override { return peer_.has_value(); }
  [[nodiscard]] const LinkCounters& counters() const override { return counters_; }

  /// The locally bound endpoint (the OS-chosen port).
  [[nodiscard]] boost::asio::ip::udp::endpoint local_endpoint() const;
  /// The accepted reply's source, if registered.
  [[nodiscard]] std::optional<boost::asio::ip::udp::endpoint> peer() const { return peer_; }

 private:
  using Clock = std::chrono::steady_clock;
  struct Packet {
    Datagram bytes;
    boost::asio::ip::udp::endpoint sender;
  };

  /// One datagram already queued on the socket, from anyone; never blocks.
  std::optional<Packet> try_receive_now();
  /// The next datagram from anyone, or nullopt at `deadline`.
  std::optional<Packet> receive_any(Clock::time_point deadline);
  /// The next datagram from the peer (others counted and dropped), or nullopt at `deadline`.
  std::optional<Datagram> receive_from_peer(Clock::time_point deadline);
  /// Waits until the socket is readable or `deadline` passes; true if readable.
  bool wait_readable(Clock::time_point deadline);

  boost::asio::io_context& io_;
  boost::asio::ip::udp::socket socket_;
  std::optional<boost::asio::ip::udp::endpoint> peer_;
  std::array<char, ReceiveBufferBytes> buffer_{};
  LinkCounters counters_;
};

}  // namespace tbots::net
