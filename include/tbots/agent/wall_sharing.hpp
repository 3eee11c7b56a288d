#pragma once
// Walls shared through the team message: each robot announces the stretches of wall its own readings made
// lasting on its occupancy grid (Occupied and persistent), as straight runs of cells, and marks the runs it
// hears on its own grid. A wall is then learnt once for the team instead of once per robot: on RTSS08 Leg2
// all five robots used to find the 18-unit low wall between them and the target stretch by stretch.
//
// Runs heard are marked, never announced again (no echo); what a robot announces is only what it saw. New
// runs go first; when there are none, the robot repeats its older runs that are still on its map, in turn,
// for teammates that were out of radio range. Our own readings overrule a teammate's: a heard run lifts a
// cell our readings proved free only to Unknown, and free readings clear a heard cell as any other.
#include <cstdint>
#include <span>
#include <unordered_set>
#include <vector>

#include "tbots/core/result.hpp"
#include "tbots/core/tick.hpp"
#include "tbots/navigation/occupancy_grid.hpp"
#include "tbots/team/team_message.hpp"

namespace tbots::agent {

struct WallSharingConfig {
  bool enabled = true;
  Tick scan_period = 10;          ///< the own map is searched for new wall cells every this many cycles
  float heard_level = 1.5F;       ///< a heard run's cells are raised to this log-odds (Occupied) ...
  float heard_step = 2.0F;        ///< ... by at most this
  std::size_t max_history = 512;  ///< announced runs kept for repeating
  /// scan_period >= 1, 0 < heard_level <= the grid's max level is the caller's business, heard_step > 0.
  [[nodiscard]] Status validate() const;
};

class WallSharing {
 public:
  explicit WallSharing(WallSharingConfig config = {});

  /// After the grid's update of cycle now: every scan_period cycles, cut the Occupied, persistent cells not
  /// announced or heard yet into runs along x or y (the longer way first) and queue them.
  void scan(const navigation::OccupancyGrid& grid, Tick now);
  /// The runs to say this cycle (at most MaxWallRunsPerMessage): queued ones first, then older announced
  /// runs whose ends are still Occupied on the grid, in turn (runs that are gone are dropped).
  [[nodiscard]] std::span<const team::WallRun> next(const navigation::OccupancyGrid& grid);
  /// Marks a teammate's run on the grid (every cell it passes through) and remembers its cells as heard. A run
  /// heard before is not marked again: teammates repeat their runs, and our own readings since then count more.
  void apply(navigation::OccupancyGrid& grid, const team::WallRun& run);

  /// Runs queued and not said yet; runs kept for repeating (tests, logs).
  [[nodiscard]] std::size_t queued() const { return queue_.size() - queue_head_; }
  [[nodiscard]] std::size_t history() const { return history_.size(); }

 private:
  void fit(const navigation::OccupancyGrid& grid);
  [[nodiscard]] bool announceable(const navigation::OccupancyGrid& grid, int x, int y) const;

  WallSharingConfig config_;
  std::uint64_t grid_stamp_ = 0;
  std::vector<std::uint8_t> known_;  // per cell: announced or heard
  std::unordered_set<std::uint64_t> applied_;  // runs heard, by their wire values
  std::optional<Tick> last_scan_;
  std::vector<team::WallRun> queue_;
  std::size_t queue_head_ = 0;
  std::vector<team::WallRun> history_;
  std::size_t turn_ = 0;  // next history entry to repeat
  std::vector<team::WallRun> out_;
};

}  // namespace tbots::agent
