#pragma once
// A match trace as tbots-sim --trace writes it (JSON lines, one per server cycle; docs/simulator.md), read
// into plain structs for the pictures. Unknown keys are ignored; a missing or mistyped key the pictures
// need is an Error "file:line: key: why".
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tbots/core/lab.hpp"
#include "tbots/core/result.hpp"
#include "tbots/core/tick.hpp"
#include "tbots/core/vec2.hpp"
#include "tbots/team/team_message.hpp"

namespace tbots::render {

/// One robot in one trace line.
struct TraceRobot {
  int slot = 0;
  std::string name;
  Vec2 position;  ///< true pose, lab frame
  double dir_deg = 0.0;
  std::string state;  ///< "Stopped", "Running", "Finished", "Removed", ...
  bool collision = false;
  long collisions = 0;
  long score = 0;
  std::optional<std::string> said;     ///< the Say accepted this cycle
  bool heard = false;                  ///< a "heard" key with a non-empty value (if the trace has one)
  std::optional<team::TeamMode> mode;  ///< a "mode" key, else decoded from `said` (team message)
  int ground = -1;
};

/// One event of a trace line (world and server events share the shape; absent fields stay default).
struct TraceEvent {
  std::string kind;  ///< "CollisionStarted", "StateChanged", "Said", "Registered", ...
  int slot = 0;
  std::string text;
};

/// One trace line.
struct TraceFrame {
  std::uint64_t cycle = 0;
  Tick time = 0;
  std::string sim_state;
  std::vector<TraceRobot> robots;
  std::vector<TraceEvent> events;
};

struct Trace {
  std::vector<TraceFrame> frames;
  /// Slots seen anywhere in the trace, ascending.
  [[nodiscard]] std::vector<int> slots() const;
};

/// A mode name as the "mode" key may spell it ("Quest", "BeaconFound", ... or its number 0..4).
std::optional<team::TeamMode> parse_mode(std::string_view name);
/// The mode's name.
const char* mode_name(team::TeamMode mode);

/// Parses the JSON-lines text (empty lines skipped); file_name is only used in messages.
Result<Trace> parse_trace(std::string_view text, std::string_view file_name);
/// parse_trace of a file; "cannot open FILE" if it cannot be read.
Result<Trace> load_trace(const std::string& path);

/// The first simulation time at which every robot of the frame was wholly inside target 0 (the result
/// file's all_in_cycle, recomputed from true poses); nullopt if never or the lab has no target.
std::optional<Tick> all_in_time(const Trace& trace, const Lab& lab);

}  // namespace tbots::render
