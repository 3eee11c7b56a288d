#pragma once
// A whole match in one process: the simulator core and the agents' brains exchange the same structs the
// UDP server would (Actions -> RobotCommand, SensorFrame -> Measures), in lock-step, with no sockets.
// Scenario tests and quick parameter sweeps use it; competitions use real processes.
#include <cstdint>
#include <functional>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include "tbots/agent/brain.hpp"
#include "tbots/core/lab.hpp"
#include "tbots/core/sim_parameters.hpp"
#include "tbots/sim/world.hpp"
#include "tbots/sim_server/match_result.hpp"

namespace tbots::match {

struct InProcessOptions {
  int robots = 5;             ///< slots 1..robots (at most the grid size)
  std::uint64_t seed = 1;
  Tick max_cycles = 0;        ///< stop after this simulation time; 0 = SimTime
  bool stop_when_all_in = false;  ///< end as soon as every robot is inside target 0 (faster tests)
  std::optional<Vec2> gps_offset;  ///< fixed GPS offset (tests that give goals in the GPS frame); else from the seed
  std::function<void(const sim::World&)> on_step;  ///< called after every step (traces, debugging)
  /// Viewer removals: robot `slot` is removed (as by <Robot Id Removed="Yes"/>) in the step of cycle `at`.
  struct Removal {
    int slot = 1;
    Tick at = 1;
  };
  std::vector<Removal> removals;
};

/// Makes the brain of slot k (1-based).
using BrainFactory = std::function<std::unique_ptr<agent::Brain>(int slot)>;

struct InProcessOutcome {
  sim_server::MatchResult result;
  std::uint64_t trace_hash = 0;   ///< World::trace_hash at the end (determinism)
  std::uint64_t dropped_says = 0; ///< Say texts the server would have dropped (bad characters, ]]>)
  Vec2 gps_offset;                ///< the run's GPS offset (GPS = lab position + offset)
  std::vector<sim::RobotStatus> final_status;  ///< true poses and states at the end, by slot - 1
  std::vector<std::unique_ptr<agent::Brain>> brains;  ///< by slot - 1, for inspection after the match
};

/// Runs the match. Precondition: parameters.validate() is ok and the grid has >= options.robots positions.
InProcessOutcome run_in_process_match(const Lab& lab, const Grid& grid, const SimParameters& parameters,
                                      const BrainFactory& make_brain, const InProcessOptions& options);

}  // namespace tbots::match
