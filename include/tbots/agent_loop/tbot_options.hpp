#pragma once
// The tbot command line: a pure parser (no I/O) so it can be unit tested.
#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "tbots/agent_loop/log.hpp"
#include "tbots/core/result.hpp"
#include "tbots/net/spin_window.hpp"

namespace tbots::agent_loop {

/// How the OS schedules the agent (--sched). Batch: a tbot woken by its Measures does not preempt the process
/// that is running, which in lock-step is the simulator sending the other robots' Measures (scheduling.hpp).
enum class Scheduling { Normal, Batch };

struct TbotOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 6000;
  int pos = 1;                             ///< grid slot; 0 = first free
  std::string robname;                     ///< "tbot<pos>" when not given
  std::optional<std::string> config_path;  ///< stored for later issues; must be readable (checked in main)
  LogLevel log_level = LogLevel::Warn;
  std::chrono::milliseconds timeout{5000};  ///< registration and silence timeout
  int end_cycles = 20;                      ///< run-ended Measures before exiting 0
  Scheduling scheduling = Scheduling::Normal;
  /// --spin-us: look for the next Measures without blocking for this long first, while they come that fast
  /// (lock-step; net/spin_window.hpp); 0 = never
  std::chrono::microseconds spin = net::DefaultSpinWindow;
  bool help = false;                        ///< --help / -h was given
};

/// Parses the arguments after argv[0]. Options: --host H[:P], --port P, --pos N, --robname NAME,
/// --config FILE, --log-level error|warn|info|debug, --timeout MS, --end-cycles N, --sched normal|batch,
/// --spin-us N, --help; the official
/// single-dash -host, -port, -pos, -robname too; values as the next argument or after '='. The last
/// occurrence wins. Error names the offending argument.
Result<TbotOptions> parse_tbot_options(std::span<const std::string_view> args);

/// The usage line(s), ending in a newline.
std::string tbot_usage();

/// Registration retry period for a total timeout: timeout/3, at least 100 ms, at most 1 s and the timeout.
std::chrono::milliseconds registration_retry(std::chrono::milliseconds timeout);

}  // namespace tbots::agent_loop
