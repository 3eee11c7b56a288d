// tbots-sim: parse the command line, load the lab / grid / parameters, run one match, print a summary.
// Start-up failures (bad option, bad file, cannot bind) are one line on stderr and exit code 2.
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include "tbots/sim/world.hpp"
#include "tbots/sim_server/server_options.hpp"
#include "tbots/sim_server/sim_server.hpp"

namespace {

namespace fs = std::filesystem;

bool has_default_maze(const fs::path& dir) {
  std::error_code ec;
  return fs::exists(dir / "labs" / "tbots-default-lab.xml", ec);
}

// TBOTS_CONFIG_DIR, else config/ near the executable (installed or build tree), else the source tree's.
std::string config_dir() {
  if (const char* env = std::getenv("TBOTS_CONFIG_DIR"); env != nullptr && *env != '\0') return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path dir = exe.parent_path();
    for (const fs::path& candidate : {dir / "config", dir / ".." / "config", dir / ".." / "share" / "tbots" / "config",
                                      dir / ".." / ".." / ".." / "config"}) {
      if (has_default_maze(candidate)) return candidate.lexically_normal().string();
    }
  }
  return TBOTS_SOURCE_CONFIG_DIR;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tbots;
  try {
    const std::vector<std::string> args(argv + 1, argv + argc);
    auto options = sim_server::parse_server_options(args);
    if (!options.ok()) {
      std::cerr << "tbots-sim: " << options.error().message() << "\n" << sim_server::usage_text();
      return 2;
    }
    if (options->help) {
      std::cout << sim_server::usage_text();
      return 0;
    }
    auto setup = sim_server::load_world_setup(*options, config_dir());
    if (!setup.ok()) {
      std::cerr << "tbots-sim: " << setup.error().message() << "\n";
      return 2;
    }
    sim::World world(setup->lab, setup->grid, setup->parameters, options->seed, setup->world_options);
    std::unique_ptr<sim_server::SimServer> server;
    try {
      server = std::make_unique<sim_server::SimServer>(std::move(world), setup->grid, options->server);
    } catch (const std::exception& e) {
      std::cerr << "tbots-sim: " << e.what() << "\n";
      return 2;
    }
    std::cout << "tbots-sim: listening on " << options->server.bind_address << ":" << server->port() << " ("
              << (options->server.pacing == sim_server::Pacing::Sync ? "sync" : "realtime") << ", lab '"
              << setup->lab.name << "', seed " << options->seed << ")" << std::endl;
    if (const NetworkFaults& f = setup->parameters.network_faults; f.any()) {
      std::cout << "tbots-sim: network faults: Measures lost " << f.measures_loss << ", duplicated "
                << f.measures_duplicate << "; Actions lost " << f.actions_loss << ", duplicated "
                << f.actions_duplicate << ", delayed " << f.actions_delay << " cycles" << std::endl;
    }
    const sim_server::RunSummary summary = server->run();
    std::cout << "tbots-sim: " << sim_server::to_string(summary.reason) << ", final cycle " << summary.final_cycle
              << ", ";
    if (summary.all_in_cycle) {
      std::cout << "all in target at cycle " << *summary.all_in_cycle;
    } else {
      std::cout << "not all in target";
    }
    std::cout << " (" << summary.cycles << " cycles run)" << std::endl;
    if (summary.cycles > 0) {
      // Where the simulator's time went, per cycle (waiting = for the agents' answers or the next CycleTime).
      const sim_server::PhaseTimes& t = server->phase_times();
      const auto per_cycle = [&](std::chrono::nanoseconds d) {
        return std::to_string(std::chrono::duration_cast<std::chrono::microseconds>(d).count() /
                              static_cast<long long>(summary.cycles));
      };
      std::cout << "tbots-sim: microseconds per cycle: actions " << per_cycle(t.actions) << ", step "
                << per_cycle(t.step) << ", measures " << per_cycle(t.measures) << ", log and trace "
                << per_cycle(t.log + t.outputs) << ", registrations and viewers "
                << per_cycle(t.registrations + t.viewers) << ", waiting " << per_cycle(t.waiting) << std::endl;
    }
    if (summary.cycles == 0 && options->server.pacing == sim_server::Pacing::Sync &&
        options->server.autostart > 0) {
      // Lock-step with autostart runs no cycle before the last robot registered (docs/simulator.md).
      std::cout << "tbots-sim: only " << server->counters().robots_registered << " of "
                << options->server.autostart << " robots registered (--autostart "
                << options->server.autostart << "), so no cycle ran" << std::endl;
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "tbots-sim: " << e.what() << "\n";
    return 2;
  }
}
