#pragma once
// A tiny reader for the official recordings (shared/recordings/*/README.txt): one JSON object per line, and
// the few Measures fields the replay compares, extracted with plain string searches. Local on purpose: the
// replay must not depend on the codec it could be used to check.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tbots::replay {

/// The Measures fields the replay compares; nullopt = absent from the datagram.
struct RecordedMeasures {
  long time = -1;
  std::optional<bool> collision;
  std::optional<int> compass;
  std::optional<int> ground;
  std::array<std::optional<double>, 4> ir{};
  bool beacon_present = false;
  std::optional<int> beacon;  ///< nullopt with beacon_present = NotVisible
  std::optional<double> gps_x, gps_y;
  bool end_led = false, returning_led = false, visiting_led = false;
  bool start = false, stop = false;
};

/// All Measures sent to each robot, in order: robot slot -> list.
using MeasuresByRobot = std::map<int, std::vector<RecordedMeasures>>;

/// Reads NAME.jsonl (sim->robot Measures only). Throws std::runtime_error on a malformed line.
MeasuresByRobot read_measures(const std::string& jsonl_path);

/// One line of the commands CSV: robot, step, left, right.
struct MotorCommand {
  int robot = 0;
  int step = 0;
  double left = 0.0;
  double right = 0.0;
};
/// Reads robot,step,left,right (header line skipped).
std::vector<MotorCommand> read_commands(const std::string& csv_path);

/// The value of the JSON string field `key` of a flat JSON object line, unescaped (\uXXXX below 0x100).
std::optional<std::string> json_string_field(const std::string& line, const std::string& key);
/// The raw text of a non-string JSON field (number or null).
std::optional<std::string> json_raw_field(const std::string& line, const std::string& key);

/// Parses the Measures XML text.
RecordedMeasures parse_measures(const std::string& xml);

}  // namespace tbots::replay
