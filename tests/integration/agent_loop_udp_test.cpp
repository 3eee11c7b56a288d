// run_agent over a real AsioUdpLink against a scripted fake simulator on the SAME io_context (one thread,
// so "three Measures queued at once" is exact). The fake replays the Reply and every Measures of robot 1
// of the official recording protocol_RTSS08Leg1.jsonl, from a NEW port as the official simulator does.
#include <gtest/gtest.h>

#include <array>
#include <boost/asio/ip/udp.hpp>
#include <filesystem>
#include <functional>
#include <vector>

#include "integration/recording.hpp"
#include "tbots/agent/placeholder_brain.hpp"
#include "tbots/agent_loop/agent_loop.hpp"
#include "tbots/net/asio_udp_link.hpp"
#include "tbots/protocol/codec.hpp"

namespace tbots::agent_loop {
namespace {

using namespace std::chrono_literals;
namespace asio = boost::asio;
using asio::ip::udp;

/// A socket of the fake that hands every datagram to `on_datagram`, on the agent's io_context.
class AsyncFakeSocket {
 public:
  using Handler = std::function<void(const std::string& bytes, const udp::endpoint& from)>;
  explicit AsyncFakeSocket(asio::io_context& io)
      : socket_(io, udp::endpoint(asio::ip::make_address_v4("127.0.0.1"), 0)) {}
  void listen(Handler on_datagram) {
    on_datagram_ = std::move(on_datagram);
    arm();
  }
  void send_to(const udp::endpoint& to, const std::string& bytes) {
    socket_.send_to(asio::buffer(bytes), to);
  }
  [[nodiscard]] udp::endpoint endpoint() const { return socket_.local_endpoint(); }
  int received = 0;

 private:
  void arm() {
    socket_.async_receive_from(asio::buffer(buffer_), sender_,
                               [this](const boost::system::error_code& ec, std::size_t n) {
                                 if (ec) return;
                                 ++received;
                                 on_datagram_(std::string(buffer_.data(), n), sender_);
                                 arm();
                               });
  }
  udp::socket socket_;
  std::array<char, 65536> buffer_{};
  udp::endpoint sender_;
  Handler on_datagram_;
};

/// Delegates to the placeholder brain and remembers every Time it was stepped with.
class TimeRecordingBrain final : public agent::Brain {
 public:
  void start(const SimParameters& parameters) override {
    started = true;
    inner_->start(parameters);
  }
  protocol::Actions step(const protocol::Measures& measures) override {
    times.push_back(measures.time);
    return inner_->step(measures);
  }
  bool started = false;
  std::vector<Tick> times;

 private:
  std::unique_ptr<agent::Brain> inner_ = agent::make_placeholder_brain();
};

TEST(AgentLoopUdp, ReplaysRecordingRobot1ThroughTheLoop) {
  const auto path = testing::coop_recording("protocol_RTSS08Leg1.jsonl");
  if (!std::filesystem::exists(path))
    GTEST_SKIP() << "recording protocol_RTSS08Leg1.jsonl not found under " TBOTS_SHARED_DIR;
  std::string reply;
  std::vector<std::string> measures;
  for (const auto& line : testing::of_robot(testing::read_recording(path), 1)) {
    if (line.dir != "sim->robot") continue;
    if (line.data.starts_with("<Reply")) {
      reply = line.data;
    } else {
      measures.push_back(line.data);
    }
  }
  ASSERT_FALSE(reply.empty());
  ASSERT_GT(measures.size(), 100U);

  asio::io_context io;
  net::AsioUdpLink link(io, "127.0.0.1");
  AsyncFakeSocket receptionist(io);
  AsyncFakeSocket robot_port(io);  // the NEW port: Reply, Measures and Actions all use it
  AsyncFakeSocket intruder(io);
  constexpr int IntrudeAt = 25;  // after this many actions, a third socket sends a Measures
  constexpr int TripleAt = 30;   // after this many actions, three Measures are queued at once
  std::size_t next = 0;
  std::vector<std::string> actions;
  udp::endpoint agent;
  Tick newest_of_triple = -1;

  receptionist.listen([&](const std::string&, const udp::endpoint& from) {
    agent = from;
    robot_port.send_to(agent, reply);
    robot_port.send_to(agent, measures[next++]);
  });
  robot_port.listen([&](const std::string& bytes, const udp::endpoint& from) {
    EXPECT_EQ(from, agent);
    actions.push_back(bytes);
    const int n = static_cast<int>(actions.size());
    if (n == IntrudeAt) intruder.send_to(agent, measures.back());
    const std::size_t batch = n == TripleAt ? 3 : 1;
    for (std::size_t i = 0; i < batch && next < measures.size(); ++i)
      robot_port.send_to(agent, measures[next++]);
    if (n == TripleAt) newest_of_triple = protocol::decode_measures(measures[next - 1])->time;
  });

  TimeRecordingBrain brain;
  AgentLoopConfig config;
  config.server = net::ServerAddress{"127.0.0.1", receptionist.endpoint().port()};
  config.registration.name = "rec1";
  config.registration.id = 1;
  config.timeout = 10s;  // never reached: the cycle budget ends the run
  config.retry = 5s;
  config.max_cycles = static_cast<std::int64_t>(measures.size()) - 2;
  const auto outcome = run_agent(link, brain, config);
  // The last Actions is still queued at the fake: let its handler run.
  io.restart();
  io.poll();

  EXPECT_EQ(outcome.status, LoopStatus::CycleBudgetSpent) << outcome.message;
  EXPECT_TRUE(brain.started);
  ASSERT_TRUE(outcome.parameters);
  EXPECT_EQ(outcome.parameters->lab,
            std::optional<std::string>("Labs/CiberRTSS2008/CiberRTSS08_Leg1Lab.xml"));
  EXPECT_EQ(receptionist.received, 1);  // one registration, and no Actions at the registration port
  EXPECT_EQ(outcome.counters.cycles, measures.size() - 2);
  EXPECT_EQ(outcome.counters.malformed, 0U);
  EXPECT_EQ(outcome.counters.stale_dropped, 2U);
  EXPECT_EQ(outcome.counters.foreign_ignored, 1U);
  EXPECT_EQ(outcome.counters.datagrams_received, measures.size());
  ASSERT_GT(brain.times.size(), static_cast<std::size_t>(TripleAt));
  EXPECT_EQ(brain.times[TripleAt], newest_of_triple);  // acted on the newest of the three
  EXPECT_EQ(actions.size(), measures.size() - 2);
  for (const auto& bytes : actions) {
    auto decoded = protocol::decode_actions(bytes);
    ASSERT_TRUE(decoded.ok()) << decoded.error().message();
    EXPECT_EQ(decoded->left_motor, std::optional<double>(0.0));
    EXPECT_EQ(decoded->right_motor, std::optional<double>(0.0));
    EXPECT_EQ(decoded->sensor_requests.size(), 4U);
  }
}

TEST(AgentLoopUdp, SilentSimulatorEndsTheLoopWithNoReply) {
  asio::io_context io;
  net::AsioUdpLink link(io, "127.0.0.1");
  AsyncFakeSocket receptionist(io);
  receptionist.listen([](const std::string&, const udp::endpoint&) {});
  TimeRecordingBrain brain;
  AgentLoopConfig config;
  config.server = net::ServerAddress{"127.0.0.1", receptionist.endpoint().port()};
  config.registration.name = "quiet";
  config.registration.id = 1;
  config.timeout = 300ms;
  config.retry = 100ms;
  const auto outcome = run_agent(link, brain, config);
  // The fake runs only while the link runs the io_context: let it see the last registration.
  io.restart();
  io.poll();
  EXPECT_EQ(outcome.status, LoopStatus::NoReply);
  EXPECT_EQ(outcome.exit_code(), 1);
  EXPECT_EQ(receptionist.received, 3);
  EXPECT_FALSE(brain.started);
}

TEST(AgentLoopUdp, MeasuresStoppingEndsTheLoopWithSimulatorSilent) {
  asio::io_context io;
  net::AsioUdpLink link(io, "127.0.0.1");
  AsyncFakeSocket receptionist(io);
  AsyncFakeSocket robot_port(io);
  protocol::Reply ok;
  ok.status = protocol::ReplyStatus::Ok;
  ok.parameters = SimParameters{};
  protocol::Measures m;
  m.time = 0;
  m.buttons.stop = true;
  const std::string measures_text = protocol::encode_measures(m) + '\0';
  int answered = 0;
  receptionist.listen([&](const std::string&, const udp::endpoint& from) {
    robot_port.send_to(from, protocol::encode_reply(ok) + '\0');
    robot_port.send_to(from, measures_text);
  });
  robot_port.listen([&](const std::string&, const udp::endpoint& from) {
    if (++answered < 3) robot_port.send_to(from, measures_text);
  });
  TimeRecordingBrain brain;
  AgentLoopConfig config;
  config.server = net::ServerAddress{"127.0.0.1", receptionist.endpoint().port()};
  config.registration.name = "r";
  config.registration.id = 1;
  config.timeout = 1000ms;
  config.retry = 1000ms;
  const auto outcome = run_agent(link, brain, config);
  EXPECT_EQ(outcome.status, LoopStatus::SimulatorSilent);
  EXPECT_EQ(outcome.message, "simulator silent for 1000 ms");
  EXPECT_EQ(brain.times.size(), 3U);
}

}  // namespace
}  // namespace tbots::agent_loop
