#pragma once
// What a match achieved, for the --result file: when each robot first stood inside target 0, when the whole
// team first did at the same time, when robots finished. Fed with true poses after every step that advanced
// the simulation time; pure (no I/O), so the "all in" logic is unit-tested directly.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tbots/core/lab.hpp"
#include "tbots/core/tick.hpp"
#include "tbots/sim/world.hpp"

namespace tbots::sim_server {

/// One robot's line of the result.
struct RobotOutcome {
  int slot = 0;
  std::string name;
  sim::RobotState state = sim::RobotState::Stopped;
  std::optional<Tick> entered_target_cycle;  ///< first time its whole body was inside target 0
  std::optional<Tick> finished_cycle;        ///< time of the step at whose end it became Finished
  long collisions = 0;
  long score = 0;
};

/// Extra counters of the server, written under "server" in the result file.
struct ResultCounters {
  std::uint64_t cycles = 0;
  std::uint64_t malformed_actions = 0;
  std::uint64_t foreign_datagrams = 0;
  std::uint64_t dropped_says = 0;
  std::uint64_t bad_registrations = 0;
  std::uint64_t refused_registrations = 0;
  std::uint64_t sync_timeouts = 0;
  std::uint64_t dropped_measures = 0;
  std::uint64_t duplicated_measures = 0;
  std::uint64_t dropped_actions = 0;
  std::uint64_t delayed_actions = 0;
  std::uint64_t duplicated_actions = 0;
};

/// The whole result (keys of the JSON file in docs/simulator.md).
struct MatchResult {
  std::string lab;       ///< the Lab's Name attribute
  std::uint64_t seed = 0;
  Tick final_cycle = 0;  ///< simulation time when the run ended
  bool all_in_target = false;
  std::optional<Tick> all_in_cycle;
  std::vector<RobotOutcome> robots;  ///< by slot
  std::string end_reason;            ///< "sim_time", "all_finished", "idle_timeout" or "max_wall_time"
  std::string rules;                 ///< "cooperative" or "competitive"
  std::string sim_state;             ///< simulator state at the end
  ResultCounters counters;
};

/// Accumulates the per-cycle facts of a match.
class MatchTracker {
 public:
  explicit MatchTracker(Lab lab) : lab_(std::move(lab)) {}

  /// Call after a step that advanced the time to `time`, with the status of every registered robot.
  void observe(Tick time, const std::vector<sim::RobotStatus>& robots);

  [[nodiscard]] std::optional<Tick> all_in_cycle() const { return all_in_cycle_; }
  /// nullopt if the robot was never inside target 0 (or never observed).
  [[nodiscard]] std::optional<Tick> entered_target_cycle(int slot) const;
  [[nodiscard]] std::optional<Tick> finished_cycle(int slot) const;

  /// The result with the last observed statuses (`robots` = the final statuses, by slot).
  [[nodiscard]] MatchResult result(const std::vector<sim::RobotStatus>& robots, Tick final_cycle) const;

 private:
  struct Facts {
    std::optional<Tick> entered;
    std::optional<Tick> finished;
  };
  Lab lab_;
  std::map<int, Facts> facts_;
  std::optional<Tick> all_in_cycle_;
};

/// The result as one JSON object (with a trailing newline).
std::string to_json(const MatchResult& result);

}  // namespace tbots::sim_server
