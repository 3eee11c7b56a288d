#pragma once
// Where the team has been during QUEST: this robot's positions and its teammates' as heard, in the GPS
// frame. A key point the team has come near needs no visit of its own (the beacon is seen from 5 units
// away), so QUEST skips it. One sample per half-unit cell: at most a few thousand over a contest arena.
#include <cstdint>
#include <unordered_map>

#include "tbots/core/vec2.hpp"

namespace tbots::behaviour {

class TeamTrail {
 public:
  /// Adds a position (the first one in its half-unit cell is kept). True if it was kept (a new cell).
  bool record(Vec2 position);
  /// A recorded position lies within `radius` of p (exact distances of the kept samples).
  [[nodiscard]] bool near(Vec2 p, double radius) const;
  void clear() { cells_.clear(); }
  [[nodiscard]] std::size_t size() const { return cells_.size(); }

  static constexpr double CellSize = 0.5;

 private:
  std::unordered_map<std::int64_t, Vec2> cells_;
};

}  // namespace tbots::behaviour
