#pragma once
// The tbots-compete command line (pure parsing; paths are checked when used).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tbots/core/result.hpp"

namespace tbots::compete {

/// "N" = seeds 1..N; "A-B" or "A..B" = A..B; "a,b,c" (items may be ranges) = that list, in order, without
/// repeats. Error for anything else, an empty range (B < A) or more than 100000 seeds.
Result<std::vector<std::uint64_t>> parse_seeds(std::string_view spec);

struct CompeteOptions {
  std::vector<std::string> inputs;  ///< LAB GRID pairs, folders, pairs files
  std::vector<std::uint64_t> seeds{1};
  int robots = 5;
  int jobs = 1;
  std::optional<std::string> param_file;
  std::optional<std::string> out_dir;        ///< default runs/<timestamp>
  std::optional<std::string> summarize_dir;  ///< --summarize DIR: no matches, summary of DIR
  std::optional<std::string> sim_exe;
  std::optional<std::string> tbot_exe;
  std::optional<std::string> tbot_config;
  std::vector<std::string> sim_args;
  std::vector<std::string> tbot_args;
  int timeout_s = 300;
  bool render = true;
  bool summary = true;
  bool help = false;
};

/// Parses the arguments after argv[0]; Error names the offending argument.
Result<CompeteOptions> parse_compete_options(const std::vector<std::string>& args);

/// The usage text (ends with a newline).
std::string compete_usage();

}  // namespace tbots::compete
