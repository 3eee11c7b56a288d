#include "tbots/net/asio_udp_link.hpp"

#include <algorithm>
#include <boost/asio/ip/address_v4.hpp>
#include <stdexcept>

#include "net/registration.hpp"

namespace tbots::net {

namespace asio = boost::asio;
using asio::ip::udp;

namespace {

std::string endpoint_text(const udp::endpoint& endpoint) {
  return endpoint.address().to_string() + ":" + std::to_string(endpoint.port());
}

/// Queued datagrams one receive_newest may skip over before it returns.
constexpr std::size_t MaxDrainPerReceive = 4096;

udp::endpoint resolve_ipv4(asio::io_context& io, const ServerAddress& server) {
  boost::system::error_code ec;
  udp::resolver resolver(io);
  const auto results = resolver.resolve(udp::v4(), server.host, std::to_string(server.port), ec);
  if (ec || results.empty()) {
    throw std::runtime_error("cannot resolve host '" + server.host + "'" + (ec ? ": " + ec.message() : ""));
  }
  return results.begin()->endpoint();
}

}  // namespace

AsioUdpLink::AsioUdpLink(asio::io_context& io, const std::string& bind_address) : io_(io), socket_(io) {
  boost::system::error_code ec;
  const auto address = asio::ip::make_address_v4(bind_address, ec);
  if (ec) throw std::runtime_error("bad bind address '" + bind_address + "': " + ec.message());
  socket_.open(udp::v4());
  socket_.bind(udp::endpoint(address, 0));
  // Synchronous receives become "take what is queued"; waiting is done with async_wait + a deadline.
  socket_.non_blocking(true);
}

udp::endpoint AsioUdpLink::local_endpoint() const {
  return socket_.local_endpoint();
}

std::optional<AsioUdpLink::Packet> AsioUdpLink::try_receive_now() {
  Packet packet;
  boost::system::error_code ec;
  const std::size_t n = socket_.receive_from(asio::buffer(buffer_), packet.sender, 0, ec);
  if (ec == asio::error::would_block) return std::nullopt;
  if (ec) {
    // E.g. a queued ICMP error from an earlier send; this call consumed it, the caller waits again.
    ++counters_.receive_errors;
    return std::nullopt;
  }
  packet.bytes.assign(buffer_.data(), n);
  return packet;
}

bool AsioUdpLink::wait_readable(Clock::time_point deadline) {
  bool done = false;
  boost::system::error_code result;
  socket_.async_wait(udp::socket::wait_read, [&](const boost::system::error_code& ec) {
    result = ec;
    done = true;
  });
  if (io_.stopped()) io_.restart();
  // run_one_until blocks in the reactor until a handler is ready or the deadline passes: no busy loop.
  while (!done && io_.run_one_until(deadline) > 0) {
  }
  if (!done) {
    socket_.cancel();
    if (io_.stopped()) io_.restart();
    while (!done) io_.run_one();
    return false;
  }
  return !result;
}

std::optional<AsioUdpLink::Packet> AsioUdpLink::receive_any(Clock::time_point deadline) {
  for (;;) {
    if (auto packet = try_receive_now()) return packet;
    if (Clock::now() >= deadline) return std::nullopt;
    if (!wait_readable(deadline)) {
      // One last look: something may have arrived just as the wait was cancelled.
      return try_receive_now();
    }
  }
}

std::optional<Datagram> AsioUdpLink::receive_from_peer(Clock::time_point deadline) {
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

Result<Datagram> AsioUdpLink::register_robot(const ServerAddress& server, std::string_view registration,
                                             const RegisterTimeouts& timeouts,
                                             const ReplyClassifier& classify) {
  if (auto valid = timeouts.validate(); !valid) return valid.error();
  const udp::endpoint receptionist = resolve_ipv4(io_, server);
  Datagram payload(registration);
  payload.push_back('\0');
  const auto start = Clock::now();
  const auto total_deadline = start + timeouts.total;
  peer_.reset();
  return detail::run_registration(
      timeouts, classify, counters_, endpoint_text(receptionist),
      [&] {
        boost::system::error_code ec;
        socket_.send_to(asio::buffer(payload), receptionist, 0, ec);
        if (ec) ++counters_.send_errors;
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
      [&](const udp::endpoint& sender) { peer_ = sender; });
}

Status AsioUdpLink::send(std::string_view datagram) {
  if (!peer_) return Error{"send", "not registered"};
  boost::system::error_code ec;
  socket_.send_to(asio::buffer(datagram.data(), datagram.size()), *peer_, 0, ec);
  if (ec) {
    ++counters_.send_errors;
    return Error{"send to " + endpoint_text(*peer_), ec.message()};
  }
  ++counters_.datagrams_sent;
  return ok_status();
}

std::optional<Datagram> AsioUdpLink::receive(std::chrono::milliseconds timeout) {
  return receive_from_peer(Clock::now() + timeout);
}

std::optional<Datagram> AsioUdpLink::receive_newest(std::chrono::milliseconds timeout) {
  auto newest = receive_from_peer(Clock::now() + timeout);
  if (!newest) return std::nullopt;
  // Drain what is already queued, without waiting; bounded in case the sender outpaces the drain.
  for (std::size_t drained = 0; drained < MaxDrainPerReceive; ++drained) {
    auto packet = try_receive_now();
    if (!packet) break;
    if (peer_ && packet->sender == *peer_) {
      ++counters_.datagrams_received;
      ++counters_.stale_dropped;
      newest = std::move(packet->bytes);
    } else {
      ++counters_.foreign_ignored;
    }
  }
  return newest;
}

}  // namespace tbots::net
