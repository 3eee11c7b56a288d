#include "tbots/net/udp_link.hpp"

#include <netdb.h>

#include <algorithm>
#include <array>
#include <memory>
#include <stdexcept>

#include "net/registration.hpp"

namespace tbots::net {

namespace {

std::string endpoint_text(const Endpoint& endpoint) {
  return endpoint.address().to_string() + ":" + std::to_string(endpoint.port());
}

/// Queued datagrams one receive_newest may skip over before it returns.
constexpr std::size_t MaxDrainPerReceive = 4096;
/// Datagrams read per system call by receive_newest (the sender is usually one ahead at most).
constexpr std::size_t DrainBatch = 4;

Endpoint resolve_ipv4(const ServerAddress& server) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int rc = ::getaddrinfo(server.host.c_str(), std::to_string(server.port).c_str(), &hints, &found);
  const std::unique_ptr<addrinfo, decltype(&::freeaddrinfo)> owner(found, &::freeaddrinfo);
  if (rc != 0 || found == nullptr) {
    throw std::runtime_error("cannot resolve host '" + server.host + "'" +
                             (rc != 0 ? std::string(": ") + ::gai_strerror(rc) : std::string()));
  }
  Endpoint endpoint;
  std::copy_n(reinterpret_cast<const char*>(found->ai_addr), found->ai_addrlen,
              reinterpret_cast<char*>(endpoint.data()));
  endpoint.resize(found->ai_addrlen);
  return endpoint;
}

}  // namespace

UdpLink::UdpLink(const std::string& bind_address)
    : socket_(bind_or_throw(parse_bind_address(bind_address), 0)), reader_(DrainBatch) {}

Endpoint UdpLink::local_endpoint() const {
  return socket_.local_endpoint();
}

std::optional<UdpLink::Packet> UdpLink::try_receive_now() {
  const DatagramReader::Batch batch = reader_.read(socket_, 1);
  if (batch.error) {
    // E.g. a queued ICMP error from an earlier send; this call consumed it, the caller waits again.
    ++counters_.receive_errors;
    return std::nullopt;
  }
  if (batch.count == 0) return std::nullopt;
  return Packet{Datagram(reader_.bytes(0)), reader_.sender(0)};
}

bool UdpLink::wait_readable(Clock::time_point deadline) {
  std::array<pollfd, 1> fds{pollfd{socket_.native_handle(), POLLIN, 0}};
  return poll_until(fds, deadline) > 0;
}

std::optional<UdpLink::Packet> UdpLink::receive_any(Clock::time_point deadline) {
  for (;;) {
    if (!wait_readable(deadline)) {
      // One last look: something may have arrived just as the wait ended.
      return try_receive_now();
    }
    if (auto packet = try_receive_now()) return packet;
    if (Clock::now() >= deadline) return std::nullopt;
  }
}

std::optional<Datagram> UdpLink::receive_from_peer(Clock::time_point deadline) {
  if (!peer_) return std::nullopt;
  while (auto packet = receive_any(deadline)) {
    if (packet->sender == *peer_) {
      ++counters_.datagrams_received;
      return std::move(packet->bytes);
    }
    ++counters_.foreign_ignored;
    // A flood of foreign datagrams must not stretch the wait past its deadline.
    if (Clock::now() >= deadline) break;
  }
  return std::nullopt;
}

Result<Datagram> UdpLink::register_robot(const ServerAddress& server, std::string_view registration,
                                         const RegisterTimeouts& timeouts, const ReplyClassifier& classify) {
  if (auto valid = timeouts.validate(); !valid) return valid.error();
  const Endpoint receptionist = resolve_ipv4(server);
  Datagram payload(registration);
  payload.push_back('\0');
  const auto start = Clock::now();
  const auto total_deadline = start + timeouts.total;
  peer_.reset();
  return detail::run_registration(
      timeouts, classify, counters_, endpoint_text(receptionist),
      [&] {
        if (socket_.send_to(payload, receptionist)) ++counters_.send_errors;
      },
      [&, current_attempt = -1, looked = false](int attempt) mutable -> std::optional<Packet> {
        const auto deadline = std::min(start + timeouts.retry * (attempt + 1), total_deadline);
        if (attempt != current_attempt) {
          current_attempt = attempt;
          looked = false;
        }
        // The first look of an attempt may be late (a stalled process); later ones end at the deadline,
        // so a flood of unusable datagrams cannot hold registration open.
        if (looked && Clock::now() >= deadline) return std::nullopt;
        looked = true;
        return receive_any(deadline);
      },
      [&](const Endpoint& sender) { peer_ = sender; });
}

Status UdpLink::send(std::string_view datagram) {
  if (!peer_) return Error{"send", "not registered"};
  if (const std::error_code ec = socket_.send_to(datagram, *peer_)) {
    ++counters_.send_errors;
    return Error{"send to " + endpoint_text(*peer_), ec.message()};
  }
  ++counters_.datagrams_sent;
  return ok_status();
}

std::optional<Datagram> UdpLink::receive(std::chrono::milliseconds timeout) {
  return receive_from_peer(Clock::now() + timeout);
}

void UdpLink::take_queued(std::optional<Datagram>& newest, bool wait) {
  for (std::size_t drained = 0; drained < MaxDrainPerReceive;) {
    const DatagramReader::Batch batch =
        wait && drained == 0 ? reader_.read_waiting(socket_) : reader_.read(socket_);
    if (batch.error) {
      ++counters_.receive_errors;
      return;
    }
    for (std::size_t i = 0; i < batch.count; ++i) {
      if (reader_.sender(i) != *peer_) {
        ++counters_.foreign_ignored;
        continue;
      }
      ++counters_.datagrams_received;
      if (newest) ++counters_.stale_dropped;
      newest = Datagram(reader_.bytes(i));
    }
    drained += batch.count;
    if (batch.count < reader_.capacity()) return;  // the queue is empty
  }
}

std::optional<Datagram> UdpLink::receive_newest(std::chrono::milliseconds timeout) {
  if (!peer_) return std::nullopt;
  const auto start = Clock::now();
  const auto deadline = start + timeout;
  if (spin_.due()) {
    std::array<pollfd, 1> fds{pollfd{socket_.native_handle(), POLLIN, 0}};
    poll_spinning(fds, std::min(deadline, start + spin_.window()));  // then the read below finds it queued
  }
  std::optional<Datagram> newest = wait_newest(deadline);
  spin_.record(Clock::now() - start);
  return newest;
}

std::optional<Datagram> UdpLink::wait_newest(Clock::time_point deadline) {
  std::optional<Datagram> newest;
  for (;;) {
    // The wait is in the read (one system call a cycle where poll and read took two). After the deadline
    // one more look without waiting: something may have arrived just as the wait ended.
    const bool wait = arm_wait_timeout(deadline);
    take_queued(newest, wait);
    // A flood of foreign datagrams must not stretch the wait past its deadline.
    if (newest || !wait || Clock::now() >= deadline) return newest;
  }
}

bool UdpLink::arm_wait_timeout(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::microseconds>(deadline - Clock::now());
  if (left.count() <= 0) return false;
  // The socket keeps its timeout from one wait to the next: each cycle asks for about the same (the time
  // left since the last Measures), and a setsockopt a cycle would cost what the merged read saves. So it is
  // set again only if a wait could end more than WaitTimeoutSlack after the deadline, or well before it.
  if (wait_timeout_ > left + WaitTimeoutSlack || wait_timeout_ + WaitTimeoutSlack < left) {
    if (socket_.set_wait_timeout(left)) {
      // Cannot happen on a valid socket; waiting with poll keeps the deadline anyway.
      return wait_readable(deadline);
    }
    wait_timeout_ = left;
  }
  return true;
}

}  // namespace tbots::net
