#include "tbots/net/memory_link.hpp"

#include "net/registration.hpp"

namespace tbots::net {

/// The two directions of a memory link plus the scripted simulator.
struct MemoryQueues {
  std::deque<AddressedDatagram> to_agent;  ///< port = sender
  std::deque<AddressedDatagram> to_peer;   ///< port = destination
  MemoryPeer::Responder responder;
  MemoryPeer* peer = nullptr;
};

void MemoryPeer::send_to_agent(std::uint16_t from_port, Datagram bytes) {
  queues_->to_agent.push_back(AddressedDatagram{from_port, std::move(bytes)});
}

std::optional<AddressedDatagram> MemoryPeer::take_from_agent() {
  if (queues_->to_peer.empty()) return std::nullopt;
  AddressedDatagram front = std::move(queues_->to_peer.front());
  queues_->to_peer.pop_front();
  return front;
}

std::size_t MemoryPeer::pending_from_agent() const {
  return queues_->to_peer.size();
}

void MemoryPeer::set_responder(Responder responder) {
  queues_->responder = std::move(responder);
  queues_->peer = this;
}

MemoryLinkPair make_memory_link_pair() {
  auto queues = std::make_shared<MemoryQueues>();
  MemoryLinkPair pair{std::make_unique<MemoryLink>(queues), std::make_unique<MemoryPeer>(queues)};
  queues->peer = pair.simulator.get();
  return pair;
}

void MemoryLink::send_to(std::uint16_t port, std::string_view datagram) {
  AddressedDatagram sent{port, Datagram(datagram)};
  queues_->to_peer.push_back(sent);
  if (queues_->responder && queues_->peer != nullptr) {
    // A copy: the responder may install another responder while it runs.
    const MemoryPeer::Responder responder = queues_->responder;
    responder(*queues_->peer, sent);
  }
}

std::optional<AddressedDatagram> MemoryLink::pop_any() {
  if (queues_->to_agent.empty()) return std::nullopt;
  AddressedDatagram front = std::move(queues_->to_agent.front());
  queues_->to_agent.pop_front();
  return front;
}

std::optional<Datagram> MemoryLink::pop_from_peer() {
  if (!peer_port_) return std::nullopt;
  while (auto packet = pop_any()) {
    if (packet->port == *peer_port_) {
      ++counters_.datagrams_received;
      return std::move(packet->bytes);
    }
    ++counters_.foreign_ignored;
  }
  return std::nullopt;
}

Result<Datagram> MemoryLink::register_robot(const ServerAddress& server, std::string_view registration,
                                            const RegisterTimeouts& timeouts,
                                            const ReplyClassifier& classify) {
  if (auto valid = timeouts.validate(); !valid) return valid.error();
  Datagram payload(registration);
  payload.push_back('\0');
  peer_port_.reset();
  struct Packet {
    Datagram bytes;
    std::uint16_t sender;
  };
  return detail::run_registration(
      timeouts, classify, counters_, server.host + ":" + std::to_string(server.port),
      [&] { send_to(server.port, payload); },
      [&](int /*attempt*/) -> std::optional<Packet> {
        auto packet = pop_any();
        if (!packet) return std::nullopt;
        return Packet{std::move(packet->bytes), packet->port};
      },
      [&](std::uint16_t sender) { peer_port_ = sender; });
}

Status MemoryLink::send(std::string_view datagram) {
  if (!peer_port_) return Error{"send", "not registered"};
  ++counters_.datagrams_sent;
  send_to(*peer_port_, datagram);
  return ok_status();
}

std::optional<Datagram> MemoryLink::receive(std::chrono::milliseconds /*timeout*/) {
  return pop_from_peer();
}

std::optional<Datagram> MemoryLink::receive_newest(std::chrono::milliseconds /*timeout*/) {
  auto newest = pop_from_peer();
  if (!newest) return std::nullopt;
  while (auto next = pop_from_peer()) {
    ++counters_.stale_dropped;
    newest = std::move(next);
  }
  return newest;
}

}  // namespace tbots::net
