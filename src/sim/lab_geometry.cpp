#include "tbots/sim/lab_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

#include "tbots/core/angles.hpp"

namespace tbots::sim {
namespace {

constexpr double Clearance = 0.5 * 0.999;  // robot radius with the official 0.1 % tolerance

// Point to segment [a, b] distance, decided by the projections on the segment direction as the official
// wall code does (so axis-aligned faces give |p.y - a.y| exactly).
double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const double len = point_distance(a, b);
  const double ux = (b.x - a.x) / len;
  const double uy = (b.y - a.y) / len;
  if (ux * (p.x - a.x) + uy * (p.y - a.y) < 0.0) return point_distance(p, a);
  if (ux * (p.x - b.x) + uy * (p.y - b.y) > 0.0) return point_distance(p, b);
  return std::fabs(uy * (p.x - a.x) - ux * (p.y - a.y));
}

// Whether the direction theta (in [-pi, pi]) from p passes between the directions alpha and beta of the two
// ends of a face. The face spans the shorter angular interval between its ends; equality counts as a hit.
bool between(double theta, double alpha, double beta) {
  const double span = beta - alpha;
  if (span > Pi) return !(theta > alpha && theta < beta);
  if (span < -Pi) return !(theta > beta && theta < alpha);
  if (span > 0.0) return theta >= alpha && theta <= beta;
  if (span < 0.0) return theta >= beta && theta <= alpha;
  return true;  // span 0: handled by the caller (coincident directions)
}

// Where the line through p with direction theta meets the line through a and b (slope-intercept form, with
// the vertical cases separately, as the official simulator computes it: the replay depends on these bits).
Vec2 line_intersection(Vec2 p, double theta, Vec2 a, Vec2 b) {
  if (theta == Pi / 2.0) {
    const double slope = (b.y - a.y) / (b.x - a.x);
    return {p.x, slope * (p.x - a.x) + a.y};
  }
  if (a.x == b.x) return {a.x, std::tan(theta) * (a.x - p.x) + p.y};
  const double m1 = std::tan(theta);
  const double c1 = p.y - m1 * p.x;
  const double m2 = (b.y - a.y) / (b.x - a.x);
  const double c2 = a.y - m2 * a.x;
  return {(c1 - c2) / (m2 - m1), (m2 * c1 - m1 * c2) / (m2 - m1)};
}

// A face hit test with the directions and distances of its two ends already known.
std::optional<double> face_hit(Vec2 p, double theta, Vec2 a, double alpha, double dist_a, Vec2 b, double beta,
                               double dist_b) {
  if (alpha == beta) {
    if (theta == alpha) return std::min(dist_a, dist_b);
    return std::nullopt;
  }
  if (!between(theta, alpha, beta)) return std::nullopt;
  return point_distance(p, line_intersection(p, theta, a, b));
}

std::optional<double> wall_ray_distance(const Wall& wall, Vec2 p, double theta) {
  std::optional<double> best;
  const std::size_t n = wall.corners.size();
  if (n == 0) return best;
  Vec2 a = wall.corners[n - 1];
  double alpha = direction_to(p, a);
  double dist_a = point_distance(p, a);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 b = wall.corners[i];
    const double beta = direction_to(p, b);
    const double dist_b = point_distance(p, b);
    const std::optional<double> d = face_hit(p, theta, a, alpha, dist_a, b, beta, dist_b);
    if (d && (!best || *d < *best)) best = d;
    a = b;
    alpha = beta;
    dist_a = dist_b;
  }
  return best;
}

double normalise(double theta) {
  while (theta > Pi) theta -= 2.0 * Pi;
  while (theta < -Pi) theta += 2.0 * Pi;
  return theta;
}

}  // namespace

double point_distance(Vec2 a, Vec2 b) {
  const double dx = a.x - b.x;
  const double dy = a.y - b.y;
  return std::sqrt(dx * dx + dy * dy);
}

double direction_to(Vec2 a, Vec2 b) {
  if (a.x == b.x) return b.y > a.y ? Pi / 2.0 : -Pi / 2.0;
  return std::atan2(b.y - a.y, b.x - a.x);
}

LabGeometry::LabGeometry(const Lab& lab) {
  walls_.push_back(border_wall(lab));
  walls_.insert(walls_.end(), lab.walls.begin(), lab.walls.end());
  constexpr double Offset = 0.51;
  for (std::size_t w = 1; w < walls_.size(); ++w) {
    for (const Vec2 c : walls_[w].corners) {
      for (const double sx : {-Offset, Offset}) {
        for (const double sy : {-Offset, Offset}) {
          const Vec2 node{c.x + sx, c.y + sy};
          if (node.x <= 0.0 || node.y <= 0.0 || node.x >= lab.width || node.y >= lab.height) continue;
          if (edge_distance(node) >= 0.5) path_nodes_.push_back(node);
        }
      }
    }
  }
}

double LabGeometry::edge_distance(Vec2 p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Wall& wall : walls_) {
    const std::size_t n = wall.corners.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double d = segment_distance(p, wall.corners[(i + n - 1) % n], wall.corners[i]);
      if (d < best) best = d;
    }
  }
  return best;
}

std::optional<double> LabGeometry::ray_distance(Vec2 p, double dir_rad, double min_height) const {
  const double theta = normalise(dir_rad);
  std::optional<double> best;
  for (const Wall& wall : walls_) {
    if (wall.height < min_height) continue;
    const auto d = wall_ray_distance(wall, p, theta);
    if (d && (!best || *d < *best)) best = d;
  }
  return best;
}

std::optional<double> LabGeometry::ray_distance(Vec2 p, double dir_rad) const {
  return ray_distance(p, dir_rad, -std::numeric_limits<double>::infinity());
}

std::optional<double> LabGeometry::corner_distance(Vec2 p, double dir_rad, double half_angle_rad) const {
  std::optional<double> best;
  for (const Wall& wall : walls_) {
    for (const Vec2 c : wall.corners) {
      double delta = std::fabs(direction_to(p, c) - dir_rad);
      if (delta > Pi) delta = 2.0 * Pi - delta;
      if (delta > half_angle_rad) continue;
      const double d = point_distance(p, c);
      if (!best || d < *best) best = d;
    }
  }
  return best;
}

std::optional<double> LabGeometry::cone_distance(Vec2 p, double dir_rad, double half_angle_rad) const {
  const double thetas[3] = {normalise(dir_rad), normalise(dir_rad + half_angle_rad),
                            normalise(dir_rad - half_angle_rad)};
  thread_local std::vector<double> dirs;
  thread_local std::vector<double> dists;
  std::optional<double> best;
  const auto consider = [&best](std::optional<double> d) {
    if (d && (!best || *d < *best)) best = d;
  };
  for (const Wall& wall : walls_) {
    const std::size_t n = wall.corners.size();
    if (n == 0) continue;
    dirs.resize(n);
    dists.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      dirs[i] = direction_to(p, wall.corners[i]);
      dists[i] = point_distance(p, wall.corners[i]);
    }
    for (const double theta : thetas) {
      std::size_t a = n - 1;
      for (std::size_t b = 0; b < n; ++b) {
        consider(face_hit(p, theta, wall.corners[a], dirs[a], dists[a], wall.corners[b], dirs[b], dists[b]));
        a = b;
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      double delta = std::fabs(dirs[i] - dir_rad);
      if (delta > Pi) delta = 2.0 * Pi - delta;
      if (delta <= half_angle_rad) consider(dists[i]);
    }
  }
  return best;
}

bool LabGeometry::robot_reachable(Vec2 a, Vec2 b) const {
  if (edge_distance(a) < Clearance || edge_distance(b) < Clearance) return false;
  const double length = point_distance(a, b);
  if (length == 0.0) return true;
  const auto line_free = [&](Vec2 from, Vec2 to) {
    const auto hit = ray_distance(from, direction_to(from, to));
    return !(hit && *hit < length);
  };
  const Vec2 side = Vec2{-(b.y - a.y), b.x - a.x} * (Clearance / length);
  return line_free(a, b) && line_free(a + side, b + side) && line_free(a - side, b - side);
}

std::optional<double> LabGeometry::path_distance(Vec2 a, Vec2 b) const {
  if (robot_reachable(a, b)) return point_distance(a, b);
  const std::size_t n = path_nodes_.size();
  if (!node_edges_built_) {
    node_edges_.assign(n, {});
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        if (!robot_reachable(path_nodes_[i], path_nodes_[j])) continue;
        const double d = point_distance(path_nodes_[i], path_nodes_[j]);
        node_edges_[i].emplace_back(j, d);
        node_edges_[j].emplace_back(i, d);
      }
    }
    node_edges_built_ = true;
  }
  // Dijkstra from a over the nodes; b is connected to the nodes that see it.
  std::vector<double> to_b(n, -1.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (robot_reachable(path_nodes_[i], b)) to_b[i] = point_distance(path_nodes_[i], b);
  }
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (std::size_t i = 0; i < n; ++i) {
    if (!robot_reachable(a, path_nodes_[i])) continue;
    dist[i] = point_distance(a, path_nodes_[i]);
    open.emplace(dist[i], i);
  }
  double best = std::numeric_limits<double>::infinity();
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist[u] || d >= best) continue;
    if (to_b[u] >= 0.0) best = std::min(best, d + to_b[u]);
    for (const auto& [v, len] : node_edges_[u]) {
      if (d + len < dist[v]) {
        dist[v] = d + len;
        open.emplace(dist[v], v);
      }
    }
  }
  if (best == std::numeric_limits<double>::infinity()) return std::nullopt;
  return best;
}

}  // namespace tbots::sim
