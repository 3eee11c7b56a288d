// tbot: one CiberMouse robot agent. Parses options, binds the link, runs the agent loop.
// Exit codes: 0 run ended (or budget spent), 1 simulator silent or registration refused, 2 bad options
// or a start-up failure (bad host, cannot bind, unreadable --config).
#include <boost/asio/io_context.hpp>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string_view>
#include <vector>

#include "tbots/agent/placeholder_brain.hpp"
#include "tbots/agent_loop/agent_loop.hpp"
#include "tbots/agent_loop/tbot_options.hpp"
#include "tbots/net/asio_udp_link.hpp"

namespace {

int run(const tbots::agent_loop::TbotOptions& options) {
  namespace al = tbots::agent_loop;
  if (options.config_path) {
    // Stored for later issues; for now it only has to be readable.
    std::ifstream config(*options.config_path);
    if (!config || std::filesystem::is_directory(*options.config_path)) {
      std::cerr << "tbot: error: cannot read config file '" << *options.config_path << "'\n";
      return 2;
    }
  }
  boost::asio::io_context io;
  tbots::net::AsioUdpLink link(io);
  auto brain = tbots::agent::make_placeholder_brain();

  al::AgentLoopConfig config;
  config.server = tbots::net::ServerAddress{options.host, options.port};
  config.registration.kind = tbots::protocol::ClientKind::Robot;
  config.registration.name = options.robname;
  config.registration.id = options.pos;
  config.timeout = options.timeout;
  config.retry = al::registration_retry(options.timeout);
  config.ended_cycles = options.end_cycles;
  config.log = al::LogSink{options.log_level, &std::cerr};

  const al::LoopOutcome outcome = al::run_agent(link, *brain, config);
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
