#pragma once
// Command line of tbots-sim (PROTOCOL.md 10.4 plus our options) and the loading of the world it describes.
// Parsing is pure; loading reads the files and gives "FILE:LINE: Element@Attribute: why" errors.
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tbots/core/lab.hpp"
#include "tbots/core/result.hpp"
#include "tbots/core/sim_parameters.hpp"
#include "tbots/sim/world.hpp"
#include "tbots/sim_server/sim_server.hpp"

namespace tbots::sim_server {

/// Where the GPS offset comes from.
enum class GpsOffsetMode { Seed, Official };

/// Everything tbots-sim can be told.
struct ServerOptions {
  std::uint64_t seed = 1;
  std::optional<std::string> lab_file;
  std::optional<std::string> grid_file;
  std::optional<std::string> param_file;
  std::optional<Rules> rules;        ///< overrides the parameters' rule set
  /// --measures-loss, --actions-delay, ...: each overrides one field of the parameters' network faults.
  std::vector<std::function<void(NetworkFaults&)>> fault_overrides;
  GpsOffsetMode gps_offset = GpsOffsetMode::Seed;
  SimServerConfig server;            ///< port, bind, pacing, autostart, outputs, guards
  bool help = false;                 ///< --help / -h: print the usage and exit 0
};

/// Parses the arguments (without argv[0]). Both --name and the official -name spellings are accepted for
/// lab, grid, param, port and log; "--opt=value" is accepted for every option that takes a value.
Result<ServerOptions> parse_server_options(const std::vector<std::string>& args);

/// The usage text (several lines, ends with a newline).
std::string usage_text();

/// The files of a run, loaded and checked.
struct WorldSetup {
  Lab lab;
  Grid grid;
  SimParameters parameters;  ///< lab/grid paths set iff those files were named by the user
  sim::WorldOptions world_options;
};

/// Official order: the parameters file first, then the switches, then the lab and grid (--lab/--grid win
/// over the parameters file's Lab=/Grid=, whose paths are used as given, relative to the working directory).
/// Without any lab/grid: config_dir/labs/tbots-default-lab.xml and tbots-default-grid.xml.
Result<WorldSetup> load_world_setup(const ServerOptions& options, const std::string& config_dir);

}  // namespace tbots::sim_server
