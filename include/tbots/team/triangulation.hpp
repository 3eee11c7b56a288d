#pragma once
// Least-squares intersection of beacon bearing lines (several sightings from different places).
#include <span>

#include "tbots/core/result.hpp"
#include "tbots/core/vec2.hpp"

namespace tbots::team {

/// A line from `from` in the absolute direction dir_rad (a beacon sighting).
struct Bearing {
  Vec2 from;
  double dir_rad = 0.0;
};

struct TriangulationConfig {
  /// Spread below which the lines count as near-parallel (for two lines: 1 - |cos angle|; 15 deg default).
  double min_spread = 0.0340742;
  /// How far (units) the estimate may lie behind a bearing's origin before the bearings are inconsistent.
  double max_behind = 0.5;
};

struct BeaconEstimate {
  Vec2 position;
  double spread = 0.0;  ///< 2 * smallest eigenvalue of sum(n n^T) / lines, in [0, 1]: 0 parallel, 1 isotropic
  double rms_residual = 0.0;  ///< RMS perpendicular distance of the estimate from the lines (units)
  int lines = 0;
};

/// Point minimising the sum of squared perpendicular distances to the lines. Errors: fewer than 2 lines,
/// near-parallel lines (spread < min_spread), or an estimate behind one of the bearings.
Result<BeaconEstimate> triangulate(std::span<const Bearing> bearings, const TriangulationConfig& config = {});

}  // namespace tbots::team
