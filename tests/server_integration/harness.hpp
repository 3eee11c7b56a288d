#pragma once
// Test harness of the server integration tests: an in-process SimServer on its own thread (127.0.0.1,
// OS-chosen port), scripted UDP clients with bounded receives, and helpers for the recordings.
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/address_v4.hpp>
#include <boost/asio/ip/udp.hpp>

#include "support/jsonl.hpp"
#include "tbots/protocol/lab_files.hpp"
#include "tbots/sim/world.hpp"
#include "tbots/sim_server/sim_server.hpp"

namespace tbots::server_test {

namespace fs = std::filesystem;
using udp = boost::asio::ip::udp;
using namespace std::chrono_literals;

/// Longest wait for any one datagram: far above a lock-step cycle, so only a broken server hits it.
inline constexpr std::chrono::milliseconds ReceiveTimeout{3000};

inline fs::path shared_dir() { return fs::path(TBOTS_SHARED_DIR); }
inline fs::path leg1_lab_path() { return shared_dir() / "labs" / "CiberRTSS2008" / "CiberRTSS08_Leg1Lab.xml"; }
inline fs::path leg1_grid_path() { return shared_dir() / "labs" / "CiberRTSS2008" / "CiberRTSS08_Leg1Grid.xml"; }
inline fs::path coop_recordings() { return shared_dir() / "recordings" / "official-2014-coop"; }
inline fs::path cur_recordings() { return shared_dir() / "recordings" / "official-2022"; }

#define TBOTS_REQUIRE_SHARED()                                                                          \
  do {                                                                                                  \
    if (!std::filesystem::exists(::tbots::server_test::leg1_lab_path()) ||                              \
        !std::filesystem::is_directory(::tbots::server_test::coop_recordings())) {                      \
      GTEST_SKIP() << "shared labs/recordings missing under " << ::tbots::server_test::shared_dir();   \
    }                                                                                                   \
  } while (false)

inline Lab load_lab_or_throw(const fs::path& p) {
  auto lab = protocol::load_lab(p.string());
  if (!lab.ok()) throw std::runtime_error(lab.error().message());
  return lab.value();
}

inline Grid load_grid_or_throw(const fs::path& p) {
  auto grid = protocol::load_grid(p.string());
  if (!grid.ok()) throw std::runtime_error(grid.error().message());
  return grid.value();
}

/// The lock-step configuration of these tests: loopback, OS-chosen port, guards so nothing hangs.
inline sim_server::SimServerConfig test_config() {
  sim_server::SimServerConfig c;
  c.bind_address = "127.0.0.1";
  c.port = 0;
  c.pacing = sim_server::Pacing::Sync;
  c.sync_timeout = 2000ms;
  c.linger = 2;
  c.idle_timeout = 5000ms;
  c.max_wall_time = 60000ms;
  return c;
}

/// A SimServer running on its own thread.
class ServerRun {
 public:
  /// When the thread starts: at once, or at start() (the registration socket is bound in any case, so
  /// datagrams sent before start() are all read by the first cycle).
  enum class Start { Now, Later };

  ServerRun(sim::World world, Grid grid, sim_server::SimServerConfig config, Start when = Start::Now)
      : server_(
            std::make_unique<sim_server::SimServer>(std::move(world), std::move(grid), std::move(config))),
        port_(server_->port()) {
    if (::pipe(done_pipe_.data()) != 0) throw std::runtime_error("pipe() failed");
    if (when == Start::Now) start();
  }
  ~ServerRun() {
    join();
    ::close(done_pipe_[0]);
    ::close(done_pipe_[1]);
  }
  ServerRun(const ServerRun&) = delete;
  ServerRun& operator=(const ServerRun&) = delete;

  /// Starts run() on the thread (once).
  void start() {
    if (thread_.joinable()) return;
    thread_ = std::thread([this] {
      summary_ = server_->run();
      const char done = 1;
      (void)!::write(done_pipe_[1], &done, 1);
    });
  }
  /// Becomes readable when run() has returned (for poll loops).
  [[nodiscard]] int done_fd() const { return done_pipe_[0]; }

  [[nodiscard]] std::uint16_t port() const { return port_; }
  /// Waits for run() to return (the guards bound the wait).
  const sim_server::RunSummary& join() {
    if (thread_.joinable()) thread_.join();
    return summary_;
  }
  /// Only after join().
  [[nodiscard]] const sim_server::SimServer& server() const { return *server_; }

 private:
  std::unique_ptr<sim_server::SimServer> server_;
  std::uint16_t port_ = 0;
  sim_server::RunSummary summary_;
  std::array<int, 2> done_pipe_{-1, -1};
  std::thread thread_;
};

struct Received {
  std::string bytes;
  std::uint16_t port = 0;  ///< the sender's port
};

/// The io_context of every TestClient (only synchronous calls: one per client would cost several file
/// descriptors each, too many for a flood of clients).
inline boost::asio::io_context& client_io() {
  static boost::asio::io_context io;
  return io;
}

/// A scripted UDP client on 127.0.0.1 (robot or viewer).
class TestClient {
 public:
  TestClient() : TestClient("127.0.0.1") {}
  /// Bound to address:port (0 = OS-chosen); throws boost::system::system_error if that is not possible.
  explicit TestClient(const std::string& address, std::uint16_t port = 0) : socket_(client_io()) {
    socket_.open(udp::v4());
    socket_.bind(udp::endpoint(boost::asio::ip::make_address_v4(address), port));
  }

  [[nodiscard]] std::uint16_t port() const { return socket_.local_endpoint().port(); }
  /// For poll loops over several clients.
  [[nodiscard]] int native_handle() { return socket_.native_handle(); }
  /// The port the accepted Reply came from (0 before).
  [[nodiscard]] std::uint16_t peer_port() const { return peer_port_; }
  void set_peer_port(std::uint16_t p) { peer_port_ = p; }

  void send_to(std::uint16_t to_port, std::string_view bytes) {
    socket_.send_to(boost::asio::buffer(bytes.data(), bytes.size()),
                    udp::endpoint(boost::asio::ip::make_address_v4("127.0.0.1"), to_port));
  }
  /// To the server-side port of this client.
  void send(std::string_view bytes) { send_to(peer_port_, bytes); }

  /// The next datagram, or nullopt after `timeout`.
  std::optional<Received> receive(std::chrono::milliseconds timeout = ReceiveTimeout) {
    pollfd p{socket_.native_handle(), POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return std::nullopt;
    std::vector<char> buf(65536);
    udp::endpoint from;
    const std::size_t n = socket_.receive_from(boost::asio::buffer(buf), from);
    return Received{std::string(buf.data(), n), from.port()};
  }

  /// The next datagram that is a Measures (skipping nothing else is expected; others are an error).
  std::optional<std::string> receive_measures(std::chrono::milliseconds timeout = ReceiveTimeout) {
    auto r = receive(timeout);
    if (!r || r->bytes.rfind("<Measures", 0) != 0) return std::nullopt;
    return r->bytes;
  }

  /// Sends a registration to the receptionist and waits for the reply; an Ok sets the peer port.
  std::optional<Received> register_at(std::uint16_t server_port, std::string_view registration) {
    send_to(server_port, registration);
    auto r = receive();
    if (r && r->bytes.find("Status=\"Ok\"") != std::string::npos) peer_port_ = r->port;
    return r;
  }

 private:
  udp::socket socket_;
  std::uint16_t peer_port_ = 0;
};

/// <Robot Name=.. Id=..></Robot> + NUL (libRobSock InitRobot format).
inline std::string robot_registration(const std::string& name, int id) {
  return "<Robot Name=\"" + name + "\" Id=\"" + std::to_string(id) + "\"></Robot>" + std::string(1, '\0');
}

inline std::string with_nul(std::string s) {
  s.push_back('\0');
  return s;
}

/// Registers the clients one per cycle at a lock-step server that runs cycles before the start (no
/// autostart), deterministically: client k's registration is sent before clients 1..k-1 answer their
/// pending Measures (with `answer`), so it is read in the cycle those answers start. On return every client
/// has one unread Measures. False if a reply was not Ok.
inline bool register_in_turn(std::vector<TestClient*> clients, std::uint16_t server_port,
                             const std::vector<std::string>& registrations, const std::string& answer) {
  for (std::size_t k = 0; k < clients.size(); ++k) {
    clients[k]->send_to(server_port, registrations[k]);
    for (std::size_t j = 0; j < k; ++j) {
      if (!clients[j]->receive_measures()) return false;
      clients[j]->send(answer);
    }
    auto reply = clients[k]->receive();
    if (!reply || reply->bytes.find("Status=\"Ok\"") == std::string::npos) return false;
    clients[k]->set_peer_port(reply->port);
  }
  return true;
}

/// Registers the clients at a lock-step server with autostart = clients.size(), each reading its Reply before
/// the next one registers. No cycle runs before the last registration (docs/simulator.md "Pacing"), so on
/// return every client has one Measures coming, that of cycle 1. False if a reply was not Ok.
inline bool register_for_autostart(const std::vector<TestClient*>& clients, std::uint16_t server_port,
                                   const std::vector<std::string>& registrations) {
  for (std::size_t k = 0; k < clients.size(); ++k) {
    if (!clients[k]->register_at(server_port, registrations[k]) || clients[k]->peer_port() == 0) return false;
  }
  return true;
}

/// Value of attribute `name` in the first element `element` of an XML text, or nullopt.
inline std::optional<std::string> attribute(const std::string& xml, const std::string& element, const std::string& name) {
  const std::size_t at = xml.find("<" + element + " ");
  if (at == std::string::npos) return std::nullopt;
  const std::size_t end = xml.find('>', at);
  const std::string tag = xml.substr(at, end - at);
  const std::string key = " " + name + "=\"";
  const std::size_t k = tag.find(key);
  if (k == std::string::npos) return std::nullopt;
  const std::size_t v = k + key.size();
  return tag.substr(v, tag.find('"', v) - v);
}

inline long measures_time(const std::string& xml) { return std::stol(attribute(xml, "Measures", "Time").value_or("-1")); }

inline bool run_ended(const std::string& measures) {
  return measures.find("<Buttons Start=\"Off\" Stop=\"Off\"/>") != std::string::npos;
}

/// The lock-step loop: each cycle every client receives one Measures and, unless it shows the end, sends
/// answer(client index, measures) (nothing if empty). Returns the number of cycles, or -1 if a Measures did
/// not arrive in time or max_cycles was reached.
template <typename Answer>
int drive(const std::vector<TestClient*>& clients, Answer answer, int max_cycles = 5000) {
  for (int cycle = 1; cycle <= max_cycles; ++cycle) {
    bool ended = false;
    std::vector<std::string> batch;
    for (TestClient* c : clients) {
      auto m = c->receive_measures();
      if (!m) return -1;
      ended = ended || run_ended(*m);
      batch.push_back(std::move(*m));
    }
    if (ended) return cycle;
    for (std::size_t i = 0; i < clients.size(); ++i) {
      const std::string a = answer(i, batch[i]);
      if (!a.empty()) clients[i]->send(a);
    }
  }
  return -1;
}

inline int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
  return n;
}

/// The start tags of an XML text (CDATA sections and end tags skipped): element name and attributes in
/// order. A small scanner for the simulator's own simple output (no std::regex: GCC 12 warns inside it under
/// the sanitizers).
struct Tag {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
};

inline std::vector<Tag> start_tags(const std::string& xml) {
  std::vector<Tag> tags;
  std::size_t i = 0;
  while ((i = xml.find('<', i)) != std::string::npos) {
    if (xml.compare(i, 9, "<![CDATA[") == 0) {
      const std::size_t e = xml.find("]]>", i);
      i = e == std::string::npos ? xml.size() : e + 3;
      continue;
    }
    ++i;
    if (i >= xml.size() || !std::isalpha(static_cast<unsigned char>(xml[i]))) continue;  // end tag, <?, <!
    Tag t;
    while (i < xml.size() && std::isalnum(static_cast<unsigned char>(xml[i]))) t.name.push_back(xml[i++]);
    for (;;) {
      while (i < xml.size() && std::isspace(static_cast<unsigned char>(xml[i]))) ++i;
      if (i >= xml.size() || xml[i] == '>' || xml[i] == '/') break;
      std::string key;
      while (i < xml.size() && xml[i] != '=' && !std::isspace(static_cast<unsigned char>(xml[i]))) key.push_back(xml[i++]);
      if (i + 1 >= xml.size() || xml[i] != '=' || xml[i + 1] != '"') break;
      const std::size_t v = i + 2;
      const std::size_t q = xml.find('"', v);
      if (q == std::string::npos) break;
      t.attributes.emplace_back(key, xml.substr(v, q - v));
      i = q + 1;
    }
    tags.push_back(std::move(t));
  }
  return tags;
}

/// The structure of an XML message: one "Element(attr,attr,...)" per start tag, CDATA contents removed.
/// Elements named in `skip` are left out.
inline std::vector<std::string> structure(const std::string& xml, const std::vector<std::string>& skip = {}) {
  std::vector<std::string> out;
  for (const Tag& t : start_tags(xml)) {
    if (std::find(skip.begin(), skip.end(), t.name) != skip.end()) continue;
    std::string sig = t.name + "(";
    for (const auto& [key, value] : t.attributes) sig += key + ",";
    out.push_back(sig + ")");
  }
  return out;
}

/// Every numeric attribute value that is not printf %g text (6 significant digits, no trailing zeros, no
/// exponent for ordinary magnitudes). Integers are %d/%u text in the official code, identical to %g up to 6
/// digits; longer ones are not checked.
inline std::vector<std::string> non_g_numbers(const std::string& xml) {
  std::vector<std::string> bad;
  for (const Tag& t : start_tags(xml)) {
    for (const auto& [key, v] : t.attributes) {
      if (v.empty()) continue;
      char* end = nullptr;
      const double d = std::strtod(v.c_str(), &end);
      if (end != v.c_str() + v.size()) continue;  // not a number (On, Yes, NotVisible, ...)
      const bool integer = v.find_first_not_of("-0123456789") == std::string::npos;
      if (integer && v.size() > 6) continue;
      std::array<char, 64> buf{};
      std::snprintf(buf.data(), buf.size(), "%g", d);
      if (v != buf.data()) bad.push_back(v);
    }
  }
  return bad;
}

/// Removes the Lab="..." and Grid="..." lines of a Reply (their paths differ between runs).
inline std::string without_paths(std::string reply) {
  for (const char* key : {"\n\t\tLab=\"", "\n\t\tGrid=\""}) {
    const std::size_t at = reply.find(key);
    if (at == std::string::npos) continue;
    const std::size_t end = reply.find('"', at + std::string(key).size());
    reply.erase(at, end + 1 - at);
  }
  return reply;
}

}  // namespace tbots::server_test
