#include "tbots/navigation/wall_continuation.hpp"

#include <array>
#include <cmath>

namespace tbots::navigation {
namespace {

bool inside(const OccupancyGrid& grid, int x, int y) {
  return x >= 0 && y >= 0 && x < grid.width() && y < grid.height();
}

bool occupied(const OccupancyGrid& grid, int x, int y) {
  return inside(grid, x, y) && grid.occupied(y * grid.width() + x);
}

}  // namespace

void wall_run_ends(const OccupancyGrid& grid, std::vector<WallRunEnd>& ends) {
  constexpr std::array<std::array<int, 2>, 4> Directions{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};
  const int width = grid.width();
  const CellIndex lo = grid.touched_min();
  const CellIndex hi = grid.touched_max();
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) {
      if (!grid.occupied(y * width + x)) continue;
      for (const auto& [dx, dy] : Directions) {
        if (occupied(grid, x + dx, y + dy)) continue;  // not the end of a run this way
        // A face seen at a slant steps sideways by a cell now and then: still the same straight run.
        bool straight = true;
        for (int k = 1; k <= WallContinuationRun && straight; ++k) {
          const int bx = x - k * dx;
          const int by = y - k * dy;
          straight =
              occupied(grid, bx, by) || occupied(grid, bx + dy, by + dx) || occupied(grid, bx - dy, by - dx);
        }
        if (straight) ends.push_back({y * width + x, dx, dy});
      }
    }
  }
}

void wall_continuations(const OccupancyGrid& grid, std::span<const WallRunEnd> ends, double length,
                        std::vector<int>& cells) {
  const int width = grid.width();
  const int steps = static_cast<int>(std::lround(length / grid.resolution()));
  const auto free_level = static_cast<float>(grid.config().free_level);
  const auto unknown = [&](int x, int y) {
    if (!inside(grid, x, y)) return false;
    const int i = y * width + x;
    return grid.cells()[static_cast<std::size_t>(i)] > free_level && !grid.occupied(i);
  };
  for (const WallRunEnd& end : ends) {
    const int x = end.cell % width;
    const int y = end.cell / width;
    for (int k = 1; k <= steps; ++k) {
      const int cx = x + k * end.dx;
      const int cy = y + k * end.dy;
      if (!unknown(cx, cy)) break;
      for (int side = -1; side <= 1; ++side) {
        const int px = cx + side * end.dy;
        const int py = cy + side * end.dx;
        if (unknown(px, py)) cells.push_back(py * width + px);
      }
    }
  }
}

void wall_continuations(const OccupancyGrid& grid, double length, std::vector<int>& cells) {
  std::vector<WallRunEnd> ends;
  wall_run_ends(grid, ends);
  wall_continuations(grid, ends, length, cells);
}

}  // namespace tbots::navigation
