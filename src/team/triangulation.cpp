#include "tbots/team/triangulation.hpp"

#include <cmath>
#include <string>

namespace tbots::team {

Result<BeaconEstimate> triangulate(std::span<const Bearing> bearings, const TriangulationConfig& config) {
  if (bearings.size() < 2) return Error{"triangulation", "needs at least 2 bearings"};
  // Normal equations of sum_i (n_i . (x - p_i))^2 with n_i the unit normal of line i: A x = b,
  // A = sum n n^T, b = sum n n^T p.
  double a11 = 0.0;
  double a12 = 0.0;
  double a22 = 0.0;
  double b1 = 0.0;
  double b2 = 0.0;
  for (const Bearing& l : bearings) {
    const double nx = -std::sin(l.dir_rad);
    const double ny = std::cos(l.dir_rad);
    const double np = nx * l.from.x + ny * l.from.y;
    a11 += nx * nx;
    a12 += nx * ny;
    a22 += ny * ny;
    b1 += nx * np;
    b2 += ny * np;
  }
  const auto n = static_cast<double>(bearings.size());
  // Eigenvalues of the symmetric 2x2 A; its trace is n (unit normals), so 2*lambda_min/n lies in [0, 1].
  const double half_trace = 0.5 * (a11 + a22);
  const double root = std::hypot(0.5 * (a11 - a22), a12);
  const double lambda_min = half_trace - root;
  const double spread = 2.0 * lambda_min / n;
  if (!(spread >= config.min_spread)) {
    return Error{"triangulation", "near-parallel bearings (spread " + std::to_string(spread) + ")"};
  }
  const double det = a11 * a22 - a12 * a12;
  const Vec2 x{(a22 * b1 - a12 * b2) / det, (a11 * b2 - a12 * b1) / det};
  double sq = 0.0;
  for (const Bearing& l : bearings) {
    const Vec2 u = unit(l.dir_rad);
    const Vec2 d = x - l.from;
    if (dot(d, u) < -config.max_behind) return Error{"triangulation", "estimate lies behind a bearing"};
    const double perp = cross(u, d);
    sq += perp * perp;
  }
  return BeaconEstimate{x, spread, std::sqrt(sq / n), static_cast<int>(bearings.size())};
}

}  // namespace tbots::team
