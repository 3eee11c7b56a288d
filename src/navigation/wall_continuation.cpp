#include "tbots/navigation/wall_continuation.hpp"

#include <array>
#include <cmath>

namespace tbots::navigation {

void wall_continuations(const OccupancyGrid& grid, double length, std::vector<int>& cells) {
  const int width = grid.width();
  const int height = grid.height();
  const int steps = static_cast<int>(std::lround(length / grid.resolution()));
  if (steps <= 0) return;
  const auto free_level = static_cast<float>(grid.config().free_level);
  const auto inside = [&](int x, int y) { return x >= 0 && y >= 0 && x < width && y < height; };
  const auto occupied = [&](int x, int y) { return inside(x, y) && grid.occupied(y * width + x); };
  const auto unknown = [&](int x, int y) {
    if (!inside(x, y)) return false;
    const int i = y * width + x;
    return grid.cells()[static_cast<std::size_t>(i)] > free_level && !grid.occupied(i);
  };
  constexpr std::array<std::array<int, 2>, 4> Directions{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};
  const CellIndex lo = grid.touched_min();
  const CellIndex hi = grid.touched_max();
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) {
      if (!grid.occupied(y * width + x)) continue;
      for (const auto& [dx, dy] : Directions) {
        if (occupied(x + dx, y + dy)) continue;  // not the end of a run this way
        // A face seen at a slant steps sideways by a cell now and then: still the same straight run.
        bool straight = true;
        for (int k = 1; k <= WallContinuationRun && straight; ++k) {
          const int bx = x - k * dx;
          const int by = y - k * dy;
          straight = occupied(bx, by) || occupied(bx + dy, by + dx) || occupied(bx - dy, by - dx);
        }
        if (!straight) continue;
        for (int k = 1; k <= steps; ++k) {
          const int cx = x + k * dx;
          const int cy = y + k * dy;
          if (!unknown(cx, cy)) break;
          for (int side = -1; side <= 1; ++side) {
            if (unknown(cx + side * dy, cy + side * dx))
              cells.push_back((cy + side * dx) * width + cx + side * dy);
          }
        }
      }
    }
  }
}

}  // namespace tbots::navigation
