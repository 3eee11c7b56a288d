#pragma once
// An in-memory link pair for scenario and unit tests: deterministic queues, no threads, no clocks.
// Addresses are plain port numbers. A "timeout" means "nothing is queued now": receive() never waits.
// Registration makes ceil(total / retry) attempts; after each registration datagram the peer end's
// responder (if set) runs synchronously and may queue replies, which is how a scripted simulator answers.
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>

#include "tbots/net/link.hpp"

namespace tbots::net {

/// A datagram with the port it came from (towards the agent) or was sent to (from the agent).
struct AddressedDatagram {
  std::uint16_t port = 0;
  Datagram bytes;
};

struct MemoryQueues;

/// The simulator's end of a memory link pair.
class MemoryPeer {
 public:
  /// Called synchronously for every datagram the agent end sends, after it is queued for the peer.
  using Responder = std::function<void(MemoryPeer& peer, const AddressedDatagram& sent)>;

  explicit MemoryPeer(std::shared_ptr<MemoryQueues> queues) : queues_(std::move(queues)) {}
  /// Queues `bytes` for the agent as if sent from `from_port`.
  void send_to_agent(std::uint16_t from_port, Datagram bytes);
  /// The oldest datagram the agent sent that was not taken yet.
  std::optional<AddressedDatagram> take_from_agent();
  /// Number of agent datagrams not taken yet.
  [[nodiscard]] std::size_t pending_from_agent() const;
  /// Installs the scripted simulator (replaces any previous one).
  void set_responder(Responder responder);

 private:
  std::shared_ptr<MemoryQueues> queues_;
};

/// The agent's end of a memory link pair.
class MemoryLink final : public Link {
 public:
  explicit MemoryLink(std::shared_ptr<MemoryQueues> queues) : queues_(std::move(queues)) {}

  Result<Datagram> register_robot(const ServerAddress& server, std::string_view registration,
                                  const RegisterTimeouts& timeouts, const ReplyClassifier& classify) override;
  Status send(std::string_view datagram) override;
  std::optional<Datagram> receive(std::chrono::milliseconds timeout) override;
  std::optional<Datagram> receive_newest(std::chrono::milliseconds timeout) override;
  [[nodiscard]] bool has_peer() const override { return peer_port_.has_value(); }
  [[nodiscard]] const LinkCounters& counters() const override { return counters_; }
  /// The accepted reply's source port, if registered.
  [[nodiscard]] std::optional<std::uint16_t> peer_port() const { return peer_port_; }

 private:
  void send_to(std::uint16_t port, std::string_view datagram);
  std::optional<AddressedDatagram> pop_any();
  std::optional<Datagram> pop_from_peer();

  std::shared_ptr<MemoryQueues> queues_;
  std::optional<std::uint16_t> peer_port_;
  LinkCounters counters_;
};

/// Both ends of one memory link; the agent end implements Link.
struct MemoryLinkPair {
  std::unique_ptr<MemoryLink> agent;
  std::unique_ptr<MemoryPeer> simulator;
};

/// Two connected ends sharing one pair of queues.
MemoryLinkPair make_memory_link_pair();

}  // namespace tbots::net
