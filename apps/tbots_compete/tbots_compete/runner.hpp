#pragma once
// One lock-step match as real processes: tbots-sim on an OS-chosen port (it prints the bound port) and N
// tbot agents, with a wall-clock limit; then the pictures. Every child is killed by PID and reaped.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tbots/core/lab.hpp"
#include "tbots_compete/pairing.hpp"
#include "tbots_compete/summary.hpp"

namespace tbots::compete {

/// Settings shared by all matches of a run.
struct RunnerConfig {
  std::string sim_exe;
  std::string tbot_exe;
  int robots = 5;
  std::optional<std::string> param_file;
  std::optional<std::string> tbot_config;
  std::vector<std::string> sim_args;   ///< extra tbots-sim arguments
  std::vector<std::string> tbot_args;  ///< extra tbot arguments
  std::chrono::milliseconds match_timeout{300000};
  std::chrono::milliseconds port_timeout{10000};  ///< for the simulator to print its port
  std::chrono::milliseconds agent_grace{1000};    ///< for the agents to end after the simulator did
  bool render = true;
  /// Ranges: executables named, robots 1..99, timeouts > 0.
  [[nodiscard]] Status validate() const;
};

/// One (maze, seed) job.
struct MatchJob {
  MazeFiles maze;
  std::uint64_t seed = 1;
  int robots = 5;             ///< min(config robots, grid positions)
  std::string folder;         ///< absolute or relative to the working directory
  std::string folder_in_run;  ///< relative to the run folder ("maze/seed")
};

/// The tbots-sim command line of a job (port 0: the simulator reports the port it bound).
std::vector<std::string> sim_command(const RunnerConfig& config, const MatchJob& job);
/// The tbot command line of robot `slot` (1-based) against `port`.
std::vector<std::string> tbot_command(const RunnerConfig& config, const MatchJob& job, int slot, int port);
/// The port in tbots-sim's "listening on ADDR:PORT" line, if the text holds one.
std::optional<int> parse_listening_port(const std::string& sim_output);

/// Runs the job in job.folder (created): result.json, trace.jsonl, sim.log, sim.out, tbotK.log,
/// picture.svg, replay.html, match.json. Returns when every child has ended; `stop` (set by a signal
/// handler) ends the match early as Failed.
MatchRecord run_match(const RunnerConfig& config, const MatchJob& job, const std::atomic<bool>& stop);

/// Renders picture.svg and replay.html of a match folder from its trace.jsonl (and result.json if there).
/// Error if the trace or lab cannot be read.
Status render_match_folder(const std::string& folder, const Lab& lab,
                           const std::vector<GridPosition>& starts);

}  // namespace tbots::compete
