#pragma once
// The arena as the official Lab and Grid files describe it (PROTOCOL.md 8.1, 8.2), in lab coordinates:
// origin bottom-left, y up, lengths in robot diameters.
#include <string>
#include <vector>

#include "tbots/core/vec2.hpp"

namespace tbots {

struct Beacon {
  Vec2 position;
  double height = 0.0;  ///< official default when the attribute is absent
};

struct Target {
  Vec2 position;
  double radius = 2.0;
};

struct Wall {
  double height = 4.0;
  std::vector<Vec2> corners;  ///< polygon in boundary order, counter-clockwise after loading
};

struct Lab {
  std::string name = "NO NAMED LAB";
  double width = 16.0;
  double height = 16.0;
  std::vector<Beacon> beacons;
  std::vector<Target> targets;  ///< cooperative rules: target 0 = beacon area, target 1 = home
  std::vector<Wall> walls;      ///< the file's walls; the border is not included (see border_wall)
};

/// The outer border wall the official simulator always adds (height 4, corners (0,0),(W,0),(W,H),(0,H)).
Wall border_wall(const Lab& lab);

struct GridPosition {
  Vec2 position;
  double dir_deg = 0.0;  ///< start heading, degrees CCW from +x, not wrapped (as the official loader)
};

/// Start poses: slot k (1-based) starts at positions[k-1]; the count is the maximum number of robots.
struct Grid {
  std::vector<GridPosition> positions;
};

}  // namespace tbots
