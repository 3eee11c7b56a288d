// tbot: one CiberMouse robot agent. Parses options, binds the link, runs the agent loop.
// Exit codes: 0 run ended (or budget spent), 1 simulator silent or registration refused, 2 bad options
// or a start-up failure (bad host, cannot bind, unreadable --config).
#include <algorithm>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "tbots/agent/agent_config_file.hpp"
#include "tbots/agent/team_brain.hpp"
#include "tbots/agent_loop/agent_loop.hpp"
#include "tbots/agent_loop/scheduling.hpp"
#include "tbots/agent_loop/tbot_options.hpp"
#include "tbots/net/udp_link.hpp"

namespace {

// Writes the brain's notes (mode transitions with their reasons) to the log after every cycle.
class LoggedBrain final : public tbots::agent::Brain {
 public:
  LoggedBrain(tbots::agent::TeamBrain& brain, const tbots::agent_loop::LogSink& log, int slot)
      : brain_(brain), log_(log), slot_(slot) {}
  void start(const tbots::SimParameters& parameters) override { brain_.start(parameters); }
  tbots::protocol::Actions step(const tbots::protocol::Measures& measures) override {
    tbots::protocol::Actions actions = brain_.step(measures);
    for (const auto& note : brain_.take_notes()) {
      log_.write(tbots::agent_loop::LogLevel::Info,
                 "robot " + std::to_string(slot_) + " t=" + std::to_string(note.time) + " " + note.text);
    }
    return actions;
  }
  void between_cycles() override { brain_.between_cycles(); }
  [[nodiscard]] tbots::agent::IrMountingDeg ir_mounting_deg() const override {
    return brain_.ir_mounting_deg();
  }

 private:
  tbots::agent::TeamBrain& brain_;
  const tbots::agent_loop::LogSink& log_;
  int slot_;
};

int run(const tbots::agent_loop::TbotOptions& options) {
  namespace al = tbots::agent_loop;
  tbots::agent::AgentConfig agent_config;
  if (options.config_path) {
    auto loaded = tbots::agent::load_agent_config(*options.config_path, agent_config);
    if (!loaded) {
      std::cerr << "tbot: error: " << loaded.error().message() << '\n';
      return 2;
    }
    agent_config = *loaded;
  }
  // The team message names its sender by grid slot; with --pos 0 (first free slot) we cannot know it.
  agent_config.own_slot = options.pos >= 1 && options.pos <= 9 ? options.pos : 1;
  agent_config.team_size = std::max(agent_config.team_size, agent_config.own_slot);
  if (options.pos < 1) std::cerr << "tbot: warn: --pos 0: the team message will claim slot 1\n";
  if (const auto valid = agent_config.validate(); !valid) {
    std::cerr << "tbot: error: " << valid.error().message() << '\n';
    return 2;
  }
  // Not fatal: the agent only runs a little differently under normal scheduling.
  if (auto applied = al::apply_scheduling(options.scheduling); !applied) {
    std::cerr << "tbot: warn: --sched " << al::to_string(options.scheduling) << ": " << applied.error().message()
              << "; running with normal scheduling\n";
  }
  tbots::net::UdpLink link;
  link.set_spin_window(options.spin);
  tbots::agent::TeamBrain team_brain(agent_config);

  al::AgentLoopConfig config;
  config.server = tbots::net::ServerAddress{options.host, options.port};
  config.registration.kind = tbots::protocol::ClientKind::Robot;
  config.registration.name = options.robname;
  config.registration.id = options.pos;
  config.timeout = options.timeout;
  config.retry = al::registration_retry(options.timeout);
  config.ended_cycles = options.end_cycles;
  config.log = al::LogSink{options.log_level, &std::cerr};

  LoggedBrain brain(team_brain, config.log, agent_config.own_slot);
  const al::LoopOutcome outcome = al::run_agent(link, brain, config);
  if (outcome.exit_code() == 0) {
    config.log.write(al::LogLevel::Info, outcome.message);
  } else {
    std::cerr << "tbot: " << outcome.message << '\n';
  }
  return outcome.exit_code();
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string_view> args(argv + 1, argv + argc);
  auto options = tbots::agent_loop::parse_tbot_options(args);
  if (!options) {
    std::cerr << "tbot: " << options.error().message() << '\n' << tbots::agent_loop::tbot_usage();
    return 2;
  }
  if (options->help) {
    std::cout << tbots::agent_loop::tbot_usage();
    return 0;
  }
  try {
    return run(*options);
  } catch (const std::exception& e) {
    std::cerr << "tbot: error: " << e.what() << '\n';
    return 2;
  }
}
