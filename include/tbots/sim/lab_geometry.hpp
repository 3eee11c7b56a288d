#pragma once
// Geometry queries on a lab, with the numerical conventions of the official simulator (PROTOCOL.md 5.4,
// 6.1, 6.2, 9.7): distances to wall edges, rays to the first wall face, wall corners inside a cone, and an
// approximate shortest robot path. Pure: no I/O. The outer border is wall 0 (height 4).
// The distance and ray queries skip walls that provably cannot change the result (bounding boxes); every
// value that is computed is computed as the official code does, so the results are the same bits as without
// the skipping (tests/sim/geometry_culling_test.cpp compares them with the plain loops).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "tbots/core/lab.hpp"
#include "tbots/core/vec2.hpp"

namespace tbots::sim {

/// Distance between two points as sqrt(dx*dx + dy*dy) (not hypot: the replay must match bit for bit).
double point_distance(Vec2 a, Vec2 b);

/// Direction from a to b in radians; when a.x == b.x it is +pi/2 if b.y > a.y and -pi/2 otherwise (also when
/// a == b), as the official point class does.
double direction_to(Vec2 a, Vec2 b);

namespace detail {
/// Axis-aligned bounding box of a wall's corners (empty wall: min +inf, max -inf).
struct WallBox {
  double min_x, min_y, max_x, max_y;
};
/// A wall face a -> b with its unit direction (computed once, as the per-call code computed it).
struct WallFace {
  Vec2 a, b;
  double ux, uy;
};
}  // namespace detail

class LabGeometry {
 public:
  /// Walls = the border (index 0) followed by the lab's walls.
  explicit LabGeometry(const Lab& lab);

  /// Minimum distance from p to any wall edge (all walls incl. the border, any height); not "inside" tests.
  [[nodiscard]] double edge_distance(Vec2 p) const;

  /// Distance from p along dir_rad (any angle, normalised inside) to the nearest wall face whose height is
  /// >= min_height; nullopt when no face lies in that direction.
  [[nodiscard]] std::optional<double> ray_distance(Vec2 p, double dir_rad, double min_height) const;
  /// Same, walls of every height.
  [[nodiscard]] std::optional<double> ray_distance(Vec2 p, double dir_rad) const;

  /// Distance from p to the nearest wall corner whose direction is within half_angle_rad of dir_rad.
  [[nodiscard]] std::optional<double> corner_distance(Vec2 p, double dir_rad, double half_angle_rad) const;

  /// The wall part of an IR reading (PROTOCOL.md 6.1): the minimum of the three rays dir_rad and
  /// dir_rad +- half_angle_rad to faces of any height and of the corners within half_angle_rad of dir_rad
  /// (dir_rad in [-pi, pi]). Same values as those four queries, with the corner directions computed once.
  [[nodiscard]] std::optional<double> cone_distance(Vec2 p, double dir_rad, double half_angle_rad) const;

  /// True if a robot (radius 0.5) can slide straight from a to b: both ends clear of walls and the centre
  /// line and the two lines offset by +-0.4995 free of wall faces (PROTOCOL.md 9.7).
  [[nodiscard]] bool robot_reachable(Vec2 a, Vec2 b) const;

  /// Approximate shortest robot path length from a to b: A* on a visibility graph whose nodes sit
  /// diagonally 0.51 away from every corner of every wall (robot_reachable edges, tested when first needed
  /// and cached). nullopt if unreachable.
  /// Simplified version of the official graph (which uses tangent points and arcs); used only by score terms.
  [[nodiscard]] std::optional<double> path_distance(Vec2 a, Vec2 b) const;

  [[nodiscard]] const std::vector<Wall>& walls() const { return walls_; }

 private:
  [[nodiscard]] bool well_conditioned(std::size_t wall, Vec2 p) const;

  std::vector<Wall> walls_;
  std::vector<detail::WallBox> boxes_;   ///< per wall, the bounding box of its corners
  std::vector<detail::WallFace> faces_;  ///< all faces, wall by wall
  std::vector<std::size_t> first_face_;  ///< faces of wall w: [first_face_[w], first_face_[w + 1])
  bool cull_ = false;             ///< culling on: every corner finite and within the bound of its proofs
  double extent_ = 0.0;           ///< largest |x| + |y| of a corner (scale of the rounding errors)
  std::vector<Vec2> path_nodes_;  ///< candidate path nodes, clear of walls
  /// robot_reachable between path nodes i and j, cached in node_reach_[i * n + j].
  [[nodiscard]] bool nodes_reachable(std::size_t i, std::size_t j) const;
  /// -1 not tested yet, 0 / 1 (mutable cache of a pure function, filled by path queries).
  mutable std::vector<std::int8_t> node_reach_;
};

}  // namespace tbots::sim
