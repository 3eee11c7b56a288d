#pragma once
// Where a seen wall probably goes on. Unknown cells are free to the planner, so a plan to a goal behind a
// wall the robot has seen only part of crosses the wall just past the seen part; the robot finds more wall
// there, plans past the new end, and slides along the whole wall to its far end, the way the plan happened to
// lean (2014 m1 mirrored in y, seed 9: three robots went up a 7-unit wall between them and the target whose
// other end, 1.5 units away, they had already passed). The Unknown cells that carry a straight run of
// Occupied cells on past its end are where that wall most likely is: the planner makes them dear, not blocked
// (doors and wall ends are real), so a known way round wins over a guess through them.
#include <span>
#include <vector>

#include "tbots/navigation/occupancy_grid.hpp"

namespace tbots::navigation {

/// Cells behind a run's end that must be Occupied (or one cell to the side) for it to count as a straight
/// run: 4 cells of 0.2 units, 0.8 units of wall.
inline constexpr int WallContinuationRun = 4;

/// The end of a straight run of Occupied cells, and the way the run would go on from it.
struct WallRunEnd {
  int cell = 0;  // grid index of the run's last Occupied cell
  int dx = 0;    // one of (1, 0), (-1, 0), (0, 1), (0, -1)
  int dy = 0;
};

/// Appends to `ends` the ends of the straight runs of Occupied cells along x or y (WallContinuationRun cells
/// behind the end Occupied, each or a cell to its side). They change only with the Occupied cells.
void wall_run_ends(const OccupancyGrid& grid, std::vector<WallRunEnd>& ends);

/// Appends to `cells` (grid indices; a cell may come more than once) the Unknown cells (above the free level,
/// not Occupied) that continue each run past its end, up to `length` units beyond it and one cell to either
/// side of its line; a Free or Occupied cell on the line ends the continuation.
void wall_continuations(const OccupancyGrid& grid, std::span<const WallRunEnd> ends, double length,
                        std::vector<int>& cells);

/// Both of the above in one.
void wall_continuations(const OccupancyGrid& grid, double length, std::vector<int>& cells);

}  // namespace tbots::navigation
