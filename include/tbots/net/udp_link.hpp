#pragma once
// Link over UDP/IPv4 (PROTOCOL.md 1.1) on one socket: waits are poll() with a deadline on the calling thread,
// reads are recvmmsg() (net/udp_socket.hpp); the per-cycle receive_newest() waits in the read itself.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "tbots/net/link.hpp"
#include "tbots/net/spin_window.hpp"
#include "tbots/net/udp_socket.hpp"

namespace tbots::net {

class UdpLink final : public Link {
 public:
  /// Binds an ephemeral UDP port on `bind_address` (an IPv4 literal). Throws std::runtime_error when the
  /// address is bad or the bind fails (start-up failure).
  explicit UdpLink(const std::string& bind_address = "0.0.0.0");

  Result<Datagram> register_robot(const ServerAddress& server, std::string_view registration,
                                  const RegisterTimeouts& timeouts, const ReplyClassifier& classify) override;
  Status send(std::string_view datagram) override;
  std::optional<Datagram> receive(std::chrono::milliseconds timeout) override;
  std::optional<Datagram> receive_newest(std::chrono::milliseconds timeout) override;
  [[nodiscard]] bool has_peer() const override { return peer_.has_value(); }
  [[nodiscard]] const LinkCounters& counters() const override { return counters_; }

  /// The locally bound endpoint (the OS-chosen port).
  [[nodiscard]] Endpoint local_endpoint() const;
  /// The accepted reply's source, if registered.
  [[nodiscard]] std::optional<Endpoint> peer() const { return peer_; }
  /// receive_newest() looks for the datagram without blocking for up to `window` first, when its last wait
  /// ended within the window (spin_window.hpp; 0, the default: never).
  void set_spin_window(std::chrono::microseconds window) { spin_ = SpinWindow(window); }

 private:
  using Clock = std::chrono::steady_clock;
  struct Packet {
    Datagram bytes;
    Endpoint sender;
  };

  /// One datagram already queued on the socket, from anyone; never blocks.
  std::optional<Packet> try_receive_now();
  /// The next datagram from anyone, or nullopt at `deadline`.
  std::optional<Packet> receive_any(Clock::time_point deadline);
  /// The next datagram from the peer (others counted and dropped), or nullopt at `deadline`.
  std::optional<Datagram> receive_from_peer(Clock::time_point deadline);
  /// Reads everything queued (up to a bound) and keeps the newest peer datagram in `newest`, counting the
  /// datagrams it replaces as stale. Precondition: has_peer().
  void take_queued(std::optional<Datagram>& newest, bool wait = false);
  /// receive_newest() without the spin.
  std::optional<Datagram> wait_newest(Clock::time_point deadline);
  /// Prepares a waiting read that ends by `deadline` (at most WaitTimeoutSlack later); false if the
  /// deadline has passed (then nothing may wait).
  bool arm_wait_timeout(Clock::time_point deadline);
  /// Waits until the socket is readable or `deadline` passes; true if readable.
  bool wait_readable(Clock::time_point deadline);

  UdpSocket socket_;
  DatagramReader reader_;
  std::optional<Endpoint> peer_;
  LinkCounters counters_;
  static constexpr std::chrono::microseconds WaitTimeoutSlack{1000};
  std::chrono::microseconds wait_timeout_{0};  ///< the socket's wait timeout (0: none set yet)
  SpinWindow spin_;
};

}  // namespace tbots::net
