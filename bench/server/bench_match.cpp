// Wall time of a whole 1800-cycle lock-step match: one SimServer (this thread) and five scripted UDP clients
// (threads: register, then answer every Measures with one fixed Actions datagram until the end is shown).
// Counters report where the server's time goes (its per-phase timers) and how long it waited for clients.
#include <benchmark/benchmark.h>
#include <poll.h>

#include <array>
#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/address_v4.hpp>
#include <boost/asio/ip/udp.hpp>

#include "tbots/protocol/lab_files.hpp"
#include "tbots/sim/world.hpp"
#include "tbots/sim_server/sim_server.hpp"

namespace {

using namespace tbots;
using udp = boost::asio::ip::udp;

constexpr int Robots = 5;

struct Maze {
  Lab lab;
  Grid grid;
};

Maze load_maze() {
  const std::string dir = TBOTS_CONFIG_DIR;
  auto lab = protocol::load_lab(dir + "/labs/tbots-default-lab.xml");
  auto grid = protocol::load_grid(dir + "/labs/tbots-default-grid.xml");
  if (!lab.ok() || !grid.ok()) throw std::runtime_error("cannot load the default maze");
  return Maze{lab.value(), grid.value()};
}

// One scripted agent: register at slot `slot`, then answer each Measures until the end is shown.
void client(std::uint16_t server_port, int slot, std::atomic<long>& measures_seen) {
  boost::asio::io_context io;
  udp::socket socket(io);
  socket.open(udp::v4());
  socket.bind(udp::endpoint(boost::asio::ip::make_address_v4("127.0.0.1"), 0));
  const auto loopback = boost::asio::ip::make_address_v4("127.0.0.1");
  const std::string registration =
      "<Robot Name=\"bench" + std::to_string(slot) + "\" Id=\"" + std::to_string(slot) + "\"></Robot>" + '\0';
  const std::string actions = std::string(
                                  "<Actions LeftMotor=\"0.1\" RightMotor=\"0.09\"><SensorRequests IRSensor0=\"Yes\" "
                                  "IRSensor1=\"Yes\" IRSensor2=\"Yes\" Ground=\"Yes\"/></Actions>") +
                              '\0';
  socket.send_to(boost::asio::buffer(registration), udp::endpoint(loopback, server_port));
  std::array<char, 65536> buf{};
  udp::endpoint peer;
  bool registered = false;
  for (;;) {
    pollfd p{socket.native_handle(), POLLIN, 0};
    if (::poll(&p, 1, 3000) <= 0) return;  // the server is gone
    udp::endpoint from;
    const std::size_t n = socket.receive_from(boost::asio::buffer(buf), from);
    const std::string_view d(buf.data(), n);
    if (!registered) {
      if (d.find("Status=\"Ok\"") == std::string_view::npos) return;
      peer = from;
      registered = true;
      continue;
    }
    measures_seen.fetch_add(1, std::memory_order_relaxed);
    if (d.find("<Buttons Start=\"Off\" Stop=\"Off\"/>") != std::string_view::npos) return;  // the end
    socket.send_to(boost::asio::buffer(actions), peer);
  }
}

void BM_LockStepMatch(benchmark::State& state) {
  const Maze maze = load_maze();
  const int sim_time = static_cast<int>(state.range(0));
  double step_s = 0, actions_s = 0, measures_s = 0, waiting_s = 0, other_s = 0;
  long cycles = 0;
  long timeouts = 0;
  std::atomic<long> seen{0};
  for (auto _ : state) {
    SimParameters params;
    params.sim_time = sim_time;
    sim_server::SimServerConfig config;
    config.bind_address = "127.0.0.1";
    config.port = 0;
    config.pacing = sim_server::Pacing::Sync;
    config.autostart = Robots;
    config.idle_timeout = std::chrono::milliseconds(5000);
    sim_server::SimServer server(sim::World(maze.lab, maze.grid, params, 1), maze.grid, config);
    std::vector<std::thread> clients;
    for (int k = 1; k <= Robots; ++k) clients.emplace_back(client, server.port(), k, std::ref(seen));
    const sim_server::RunSummary summary = server.run();
    for (std::thread& t : clients) t.join();
    if (summary.reason != sim_server::EndReason::SimTime) state.SkipWithError("the match did not reach SimTime");
    const auto& ph = server.phase_times();
    const auto sec = [](std::chrono::nanoseconds ns) { return std::chrono::duration<double>(ns).count(); };
    step_s += sec(ph.step);
    actions_s += sec(ph.actions);
    measures_s += sec(ph.measures);
    waiting_s += sec(ph.waiting);
    other_s += sec(ph.log + ph.registrations + ph.viewers + ph.outputs);
    cycles += static_cast<long>(summary.cycles);
    timeouts += static_cast<long>(server.counters().sync_timeouts);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["cycles"] = static_cast<double>(cycles) / n;
  state.counters["world_step_ms"] = 1e3 * step_s / n;
  state.counters["actions_ms"] = 1e3 * actions_s / n;
  state.counters["measures_ms"] = 1e3 * measures_s / n;
  state.counters["other_ms"] = 1e3 * other_s / n;
  state.counters["waiting_ms"] = 1e3 * waiting_s / n;
  state.counters["sync_timeouts"] = static_cast<double>(timeouts) / n;
  state.counters["client_measures"] = static_cast<double>(seen.load()) / n;
}

BENCHMARK(BM_LockStepMatch)->Arg(1800)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
