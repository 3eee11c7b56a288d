#pragma once
// A non-blocking UDP/IPv4 socket on the POSIX API, for loops that run once per simulation cycle: poll() to
// wait (one call for any number of sockets, nothing to re-arm) and recvmmsg() to read everything queued in
// one call. Endpoints are Asio's value type (header-only, no io_context).
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/uio.h>

#include <boost/asio/ip/address_v4.hpp>
#include <boost/asio/ip/udp.hpp>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace tbots::net {

using Endpoint = boost::asio::ip::udp::endpoint;

class UdpSocket {
 public:
  /// A socket bound to `address`:`port` (0 = OS-chosen), in non-blocking mode, or the OS error in `error`
  /// (then the socket is not open).
  UdpSocket(const boost::asio::ip::address_v4& address, std::uint16_t port, std::error_code& error);
  ~UdpSocket();
  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  [[nodiscard]] bool is_open() const { return fd_ >= 0; }
  /// For poll(); -1 when not open.
  [[nodiscard]] int native_handle() const { return fd_; }
  /// The bound address and port. Precondition: is_open().
  [[nodiscard]] Endpoint local_endpoint() const;
  /// Sends one datagram, never waiting; the OS error if it refused.
  std::error_code send_to(std::string_view datagram, const Endpoint& to) const;
  /// Lets DatagramReader::read_waiting() sleep on this socket for at most `timeout` (> 0; the socket leaves
  /// non-blocking mode, every other read and send still never waits). The OS error if it refused.
  std::error_code set_wait_timeout(std::chrono::microseconds timeout);

 private:
  int fd_ = -1;
};

/// `text` as an IPv4 address. Throws std::runtime_error "bad bind address 'text': why" (a start-up failure).
boost::asio::ip::address_v4 parse_bind_address(const std::string& text);

/// A socket bound to `address`:`port`. Throws std::runtime_error "cannot bind UDP a:p: why" (a start-up
/// failure).
UdpSocket bind_or_throw(const boost::asio::ip::address_v4& address, std::uint16_t port);

/// Reads datagrams in batches, each as large as any UDP/IPv4 payload (nothing is ever truncated). The
/// views it returns stay valid until its next read.
class DatagramReader {
 public:
  /// What one read() got: `count` datagrams, or (count 0) the OS error; neither = nothing was queued.
  struct Batch {
    std::size_t count = 0;
    std::error_code error;
  };

  /// Up to `capacity` datagrams per read(). Precondition: capacity >= 1.
  explicit DatagramReader(std::size_t capacity);

  /// Reads what is queued on `socket` now, up to min(limit, capacity) datagrams, in one system call; never
  /// waits. Fewer than asked means the queue was empty (or an error is pending: the next read reports it).
  Batch read(const UdpSocket& socket, std::size_t limit = SIZE_MAX);
  /// The same, but sleeps until the first datagram comes, for at most the socket's wait timeout
  /// (UdpSocket::set_wait_timeout; without one it does not wait): one system call where poll() and read()
  /// take two. A timeout is an empty batch.
  Batch read_waiting(const UdpSocket& socket, std::size_t limit = SIZE_MAX);
  [[nodiscard]] std::size_t capacity() const { return capacity_; }
  /// Datagram i of the last batch. Precondition: i < its count.
  [[nodiscard]] std::string_view bytes(std::size_t i) const;
  [[nodiscard]] Endpoint sender(std::size_t i) const;

 private:
  Batch read_with(const UdpSocket& socket, std::size_t limit, int flags);
  std::size_t capacity_;
  std::unique_ptr<char[]> buffers_;  ///< not initialised: only the bytes the kernel writes are touched
  std::vector<iovec> iovecs_;
  std::vector<sockaddr_in> senders_;
  std::vector<mmsghdr> headers_;
};

/// poll() until one of `fds` is readable or `deadline` passes (time_point::max() = no deadline), with the
/// deadline's full precision (a signal does not end the wait); revents filled. Returns the number of ready
/// entries, 0 at the deadline.
int poll_until(std::span<pollfd> fds, std::chrono::steady_clock::time_point deadline);

/// Looks at `fds` without blocking (poll with no timeout), calling sched_yield() between looks so that any
/// runnable process goes first, until one is readable or `until` passes (spin_window.hpp says why). Returns
/// the number of ready entries (revents filled), 0 at `until`.
int poll_spinning(std::span<pollfd> fds, std::chrono::steady_clock::time_point until);

}  // namespace tbots::net
