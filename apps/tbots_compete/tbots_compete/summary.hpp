#pragma once
// Per-match records (from result.json + match.json) and the per-maze summary written as Markdown, CSV and
// JSON. Pure text builders, plus the scan of an existing run folder (--summarize).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tbots/core/result.hpp"
#include "tbots/core/tick.hpp"
#include "tbots/render/json.hpp"

namespace tbots::compete {

/// How a match run ended, as far as the runner is concerned.
enum class MatchStatus { Ok, Timeout, Failed };

/// "ok", "timeout", "failed".
const char* to_string(MatchStatus s);
/// The inverse of to_string; nullopt for other text.
std::optional<MatchStatus> parse_status(std::string_view s);

/// One match.
struct MatchRecord {
  std::string maze;
  std::uint64_t seed = 0;
  int robots = 0;  ///< robots started (or found in the result)
  MatchStatus status = MatchStatus::Failed;
  std::string message;      ///< why it failed / timed out
  std::string folder;       ///< relative to the run folder ("Leg1/3"), '/' separated
  bool has_result = false;  ///< result.json was read: the fields below are valid
  bool all_in = false;
  std::optional<Tick> all_in_cycle;  ///< the last arrival: every robot wholly inside target 0
  int robots_in = 0;                 ///< robots that entered target 0 at some time
  long collisions = 0;               ///< sum over robots
  long score = 0;                    ///< sum over robots
  Tick final_cycle = 0;
  std::string end_reason;
  bool has_picture = false;
  bool has_replay = false;
  double wall_seconds = 0.0;
};

/// Fills the result fields of `record` from a result.json document (has_result = true, status Ok).
/// Error naming the key if a field is missing or mistyped.
Status read_result(const render::JsonValue& result, MatchRecord& record);

/// The oracle lower bound of a maze (team cycles), if known.
using OracleTable = std::map<std::string, std::optional<Tick>>;

/// Statistics of one maze. all-in figures are over the matches where every robot got in.
struct MazeSummary {
  std::string maze;
  int matches = 0;
  int errors = 0;                        ///< timed out or failed (no result): count as failures
  int successes = 0;                     ///< all robots in
  double success_rate = 0.0;             ///< successes / matches
  std::optional<double> mean_robots_in;  ///< over matches with a result
  std::optional<double> median_all_in;
  std::optional<double> p90_all_in;
  std::optional<double> mean_collisions;  ///< per match (sum over robots), over matches with a result
  std::optional<double> mean_score;       ///< per match (sum over robots)
  std::optional<Tick> oracle_cycles;
  std::optional<double> ratio_median_oracle;
};

/// One summary per maze, in the order the mazes first appear in `records`.
std::vector<MazeSummary> summarize(const std::vector<MatchRecord>& records, const OracleTable& oracle);

/// Header line of summary.csv (also checked by the tests).
extern const char* const SummaryCsvHeader;
/// Header line of matches.csv.
extern const char* const MatchesCsvHeader;

std::string summary_csv(const std::vector<MazeSummary>& summaries);
std::string matches_csv(const std::vector<MatchRecord>& records);
std::string summary_json(const std::vector<MazeSummary>& summaries, const std::vector<MatchRecord>& records);
/// The Markdown report: the maze table, then one table per maze linking each match's picture and replay.
std::string summary_markdown(const std::string& title, const std::vector<MazeSummary>& summaries,
                             const std::vector<MatchRecord>& records);

/// What compete writes next to result.json (match.json): the inputs of the match and how it ended.
struct MatchMeta {
  std::string maze;
  std::string lab;
  std::string grid;
  std::uint64_t seed = 0;
  int robots = 0;
  MatchStatus status = MatchStatus::Failed;
  std::string message;
  double wall_seconds = 0.0;
};
std::string match_meta_json(const MatchMeta& meta);
/// Error naming the key if a field is missing or mistyped.
Result<MatchMeta> parse_match_meta(const render::JsonValue& json);

/// A match folder found under a run folder.
struct FoundMatch {
  MatchRecord record;
  std::optional<MatchMeta> meta;  ///< if match.json was there
};

/// Every folder under `run_dir` holding a result.json or a match.json; the maze is match.json's, else the
/// name of the folder above the match folder; the seed is result.json's, else match.json's. Unreadable
/// files are reported in `warnings` and give a Failed record. Sorted by maze, then seed.
std::vector<FoundMatch> scan_run_folder(const std::string& run_dir, std::vector<std::string>& warnings);

}  // namespace tbots::compete
