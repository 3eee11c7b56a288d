#include "tbots/behaviour/team_trail.hpp"

#include <cmath>

namespace tbots::behaviour {
namespace {

std::int64_t cell_index(double v) { return static_cast<std::int64_t>(std::floor(v / TeamTrail::CellSize)); }

std::int64_t cell_key(std::int64_t x, std::int64_t y) {
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(x) << 32U) ^ (y & 0xffffffffLL);
}

}  // namespace

bool TeamTrail::record(Vec2 position) {
  if (!std::isfinite(position.x) || !std::isfinite(position.y)) return false;
  return cells_.try_emplace(cell_key(cell_index(position.x), cell_index(position.y)), position).second;
}

bool TeamTrail::near(Vec2 p, double radius) const {
  if (cells_.empty() || !(radius >= 0.0) || !std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  const std::int64_t x0 = cell_index(p.x - radius);
  const std::int64_t x1 = cell_index(p.x + radius);
  const std::int64_t y0 = cell_index(p.y - radius);
  const std::int64_t y1 = cell_index(p.y + radius);
  if (static_cast<double>(x1 - x0 + 1) * static_cast<double>(y1 - y0 + 1) > static_cast<double>(cells_.size())) {
    // A radius wider than the trail: fewer samples than cells to look at.
    for (const auto& [key, q] : cells_) {
      if (distance(q, p) <= radius) return true;
    }
    return false;
  }
  for (std::int64_t x = x0; x <= x1; ++x) {
    for (std::int64_t y = y0; y <= y1; ++y) {
      const auto it = cells_.find(cell_key(x, y));
      if (it != cells_.end() && distance(it->second, p) <= radius) return true;
    }
  }
  return false;
}

}  // namespace tbots::behaviour
