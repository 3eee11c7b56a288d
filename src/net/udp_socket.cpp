#include "tbots/net/udp_socket.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <sched.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <ctime>
#include <stdexcept>
#include <utility>

namespace tbots::net {

namespace {

// Larger than any UDP/IPv4 payload (65,507 bytes).
constexpr std::size_t DatagramBytes = 65536;

std::error_code last_error() {
  return {errno, std::system_category()};
}

}  // namespace

UdpSocket::UdpSocket(const boost::asio::ip::address_v4& address, std::uint16_t port, std::error_code& error) {
  error.clear();
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) {
    error = last_error();
    return;
  }
  const Endpoint local(address, port);
  if (::bind(fd_, local.data(), static_cast<socklen_t>(local.size())) != 0) {
    error = last_error();
    ::close(fd_);
    fd_ = -1;
  }
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

UdpSocket::UdpSocket(UdpSocket&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

UdpSocket& UdpSocket::operator=(UdpSocket&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

Endpoint UdpSocket::local_endpoint() const {
  assert(is_open() && "UdpSocket::local_endpoint on a closed socket");
  Endpoint local;
  socklen_t size = static_cast<socklen_t>(local.capacity());
  if (::getsockname(fd_, local.data(), &size) == 0) local.resize(size);
  return local;
}

std::error_code UdpSocket::send_to(std::string_view datagram, const Endpoint& to) const {
  const ssize_t n = ::sendto(fd_, datagram.data(), datagram.size(), MSG_DONTWAIT, to.data(),
                             static_cast<socklen_t>(to.size()));
  return n < 0 ? last_error() : std::error_code();
}

std::error_code UdpSocket::set_wait_timeout(std::chrono::microseconds timeout) {
  assert(timeout.count() > 0 && "UdpSocket::set_wait_timeout: a zero timeout would wait for ever");
  const timeval tv{static_cast<time_t>(timeout.count() / 1'000'000),
                   static_cast<suseconds_t>(timeout.count() % 1'000'000)};
  if (::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv) != 0) return last_error();
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags < 0) return last_error();
  if ((flags & O_NONBLOCK) != 0 && ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK) != 0) return last_error();
  return {};
}

boost::asio::ip::address_v4 parse_bind_address(const std::string& text) {
  boost::system::error_code ec;
  const auto address = boost::asio::ip::make_address_v4(text, ec);
  if (ec) throw std::runtime_error("bad bind address '" + text + "': " + ec.message());
  return address;
}

UdpSocket bind_or_throw(const boost::asio::ip::address_v4& address, std::uint16_t port) {
  std::error_code error;
  UdpSocket socket(address, port, error);
  if (error) {
    throw std::runtime_error("cannot bind UDP " + address.to_string() + ":" + std::to_string(port) + ": " +
                             error.message());
  }
  return socket;
}

DatagramReader::DatagramReader(std::size_t capacity)
    : capacity_(capacity),
      buffers_(std::make_unique_for_overwrite<char[]>(capacity * DatagramBytes)),
      iovecs_(capacity),
      senders_(capacity),
      headers_(capacity) {
  assert(capacity >= 1 && "DatagramReader: capacity must be >= 1");
}

DatagramReader::Batch DatagramReader::read(const UdpSocket& socket, std::size_t limit) {
  return read_with(socket, limit, MSG_DONTWAIT);
}

DatagramReader::Batch DatagramReader::read_waiting(const UdpSocket& socket, std::size_t limit) {
  // MSG_WAITFORONE: the call waits for the first datagram only, then takes what else is queued.
  for (;;) {
    Batch batch = read_with(socket, limit, MSG_WAITFORONE);
    if (batch.error != std::errc::interrupted) return batch;
  }
}

DatagramReader::Batch DatagramReader::read_with(const UdpSocket& socket, std::size_t limit, int flags) {
  const std::size_t n = std::min(limit, capacity_);
  for (std::size_t i = 0; i < n; ++i) {
    iovecs_[i] = iovec{buffers_.get() + i * DatagramBytes, DatagramBytes};
    headers_[i] = mmsghdr{};
    headers_[i].msg_hdr.msg_name = &senders_[i];
    headers_[i].msg_hdr.msg_namelen = sizeof(sockaddr_in);
    headers_[i].msg_hdr.msg_iov = &iovecs_[i];
    headers_[i].msg_hdr.msg_iovlen = 1;
  }
  const int got =
      ::recvmmsg(socket.native_handle(), headers_.data(), static_cast<unsigned>(n), flags, nullptr);
  if (got >= 0) return Batch{static_cast<std::size_t>(got), {}};
  if (errno == EAGAIN || errno == EWOULDBLOCK) return Batch{};
  return Batch{0, last_error()};
}

std::string_view DatagramReader::bytes(std::size_t i) const {
  return {buffers_.get() + i * DatagramBytes, headers_[i].msg_len};
}

Endpoint DatagramReader::sender(std::size_t i) const {
  const sockaddr_in& from = senders_[i];
  return Endpoint(boost::asio::ip::address_v4(ntohl(from.sin_addr.s_addr)), ntohs(from.sin_port));
}

int poll_until(std::span<pollfd> fds, std::chrono::steady_clock::time_point deadline) {
  for (;;) {
    timespec timeout{};
    timespec* wait = nullptr;
    if (deadline != std::chrono::steady_clock::time_point::max()) {
      const auto left =
          std::max(deadline - std::chrono::steady_clock::now(), std::chrono::steady_clock::duration(0));
      const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(left).count();
      timeout.tv_sec = static_cast<time_t>(ns / 1'000'000'000);
      timeout.tv_nsec = static_cast<long>(ns % 1'000'000'000);
      wait = &timeout;
    }
    const int ready = ::ppoll(fds.data(), fds.size(), wait, nullptr);
    if (ready >= 0) return ready;
    // EFAULT, EINVAL, ENOMEM: nothing can be waited for; the callers' deadlines bound their loops.
    if (errno != EINTR) return 0;
  }
}

int poll_spinning(std::span<pollfd> fds, std::chrono::steady_clock::time_point until) {
  for (;;) {
    const int ready = ::poll(fds.data(), fds.size(), 0);
    if (ready > 0) return ready;
    if (ready < 0 && errno != EINTR) return 0;  // as poll_until: the callers' deadlines bound their loops
    if (std::chrono::steady_clock::now() >= until) return 0;
    ::sched_yield();
  }
}

}  // namespace tbots::net
