#pragma once
// Segment and polygon primitives shared by the simulator, the oracle and navigation.
#include <vector>

#include "tbots/core/vec2.hpp"

namespace tbots {

/// Distance from point p to segment [a, b].
double point_segment_distance(Vec2 p, Vec2 a, Vec2 b);
/// Distance between segments [a, b] and [c, d] (0 if they intersect).
double segment_segment_distance(Vec2 a, Vec2 b, Vec2 c, Vec2 d);
/// True if p is strictly inside the simple polygon (even-odd rule).
bool point_in_polygon(Vec2 p, const std::vector<Vec2>& polygon);
/// Signed area (positive when counter-clockwise).
double signed_area(const std::vector<Vec2>& polygon);

}  // namespace tbots
