#pragma once
// The agent's side of the simulator link (PROTOCOL.md 1.1, 1.3): registration, then datagrams to and from
// the one peer that answered it. A link moves bytes only; the agent loop decodes them with the codec.
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "tbots/core/result.hpp"

namespace tbots::net {

/// One datagram's bytes, exactly as sent or received (a trailing NUL is kept).
using Datagram = std::string;

/// Where registrations go: the simulator's receptionist.
struct ServerAddress {
  std::string host = "127.0.0.1";  ///< name or IPv4 address
  std::uint16_t port = 6000;
};

/// How long registration waits: a retry is sent only after `retry` without any reply, up to `total`.
struct RegisterTimeouts {
  std::chrono::milliseconds retry{1000};  ///< > 0
  std::chrono::milliseconds total{5000};  ///< >= retry
  /// Both positive and retry <= total.
  [[nodiscard]] Status validate() const;
};

/// What a datagram received during registration is, as the caller's codec judges it.
enum class ReplyVerdict { Accepted, Refused, NotAReply };

/// Classifies a raw datagram (trailing NUL included) received while registering.
using ReplyClassifier = std::function<ReplyVerdict(std::string_view datagram)>;

/// Running totals of one link; never reset.
struct LinkCounters {
  std::uint64_t registrations_sent = 0;  ///< registration datagrams sent, retries included
  std::uint64_t datagrams_sent = 0;      ///< datagrams sent to the peer
  std::uint64_t datagrams_received = 0;  ///< datagrams from the peer (stale ones included)
  std::uint64_t foreign_ignored = 0;     ///< datagrams from any other address/port, or unusable replies
  std::uint64_t stale_dropped = 0;       ///< peer datagrams skipped by receive_newest for a newer one
  std::uint64_t send_errors = 0;         ///< sends the OS refused
  std::uint64_t receive_errors = 0;      ///< receive calls that failed (e.g. ICMP errors)
};

/// The agent's link to the simulator. Single-threaded; every call returns by its timeout.
class Link {
 public:
  virtual ~Link() = default;

  /// Sends `registration` (a NUL is appended, as libRobSock does) to `server`, waits for a reply, retries
  /// only after `timeouts.retry` with no reply; keeps the FIRST Accepted reply and from then on talks only
  /// to its source. Returns that reply, or a Refused one when no Ok came; an Error when nothing usable
  /// arrived within `timeouts.total`. Throws std::runtime_error if `server` cannot be resolved (start-up).
  virtual Result<Datagram> register_robot(const ServerAddress& server, std::string_view registration,
                                          const RegisterTimeouts& timeouts,
                                          const ReplyClassifier& classify) = 0;

  /// Sends `datagram` as is to the peer. Error before a successful registration or if the OS refuses.
  virtual Status send(std::string_view datagram) = 0;

  /// The next datagram from the peer, or nullopt when none arrives within `timeout`.
  virtual std::optional<Datagram> receive(std::chrono::milliseconds timeout) = 0;

  /// Waits like receive() for one peer datagram, then drains what is already queued and returns the newest;
  /// the older ones are counted in stale_dropped.
  virtual std::optional<Datagram> receive_newest(std::chrono::milliseconds timeout) = 0;

  /// True once a registration was accepted.
  [[nodiscard]] virtual bool has_peer() const = 0;

  /// Totals since construction.
  [[nodiscard]] virtual const LinkCounters& counters() const = 0;
};

}  // namespace tbots::net
