#include "tbots/oracle/oracle.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <limits>
#include <queue>

#include "tbots/core/angles.hpp"
#include "tbots/core/geometry.hpp"

namespace tbots::oracle {
namespace {

struct Segment {
  Vec2 a;
  Vec2 b;
};

// The free space for the robot centre: at least robot_radius from every wall edge (border included),
// outside every wall polygon. Edge tests allow the chord sagitta of the corner discretisation, so the
// graph never misses the true tangent path (the bound stays a lower bound up to that tolerance).
class FreeSpace {
 public:
  FreeSpace(const Lab& lab, const OracleOptions& options) : lab_(lab), radius_(options.robot_radius) {
    std::vector<Wall> walls = lab.walls;
    walls.push_back(border_wall(lab));
    for (const Wall& w : walls) {
      const std::size_t n = w.corners.size();
      for (std::size_t i = 0; i < n; ++i) edges_.push_back({w.corners[i], w.corners[(i + 1) % n]});
    }
    polygons_ = lab.walls;
    tolerance_ = radius_ * (1.0 - std::cos(Pi / options.arc_points)) + 1e-9;
  }

  [[nodiscard]] bool point_free(Vec2 p) const {
    if (p.x < radius_ || p.y < radius_ || p.x > lab_.width - radius_ || p.y > lab_.height - radius_) return false;
    for (const Wall& w : polygons_) {
      if (point_in_polygon(p, w.corners)) return false;
    }
    for (const Segment& e : edges_) {
      if (point_segment_distance(p, e.a, e.b) < radius_ - 1e-9) return false;
    }
    return true;
  }

  [[nodiscard]] bool segment_free(Vec2 a, Vec2 b) const {
    for (const Segment& e : edges_) {
      if (segment_segment_distance(a, b, e.a, e.b) < radius_ - tolerance_) return false;
    }
    return true;
  }

  [[nodiscard]] const std::vector<Wall>& polygons() const { return polygons_; }

 private:
  const Lab& lab_;
  double radius_;
  double tolerance_ = 0.0;
  std::vector<Segment> edges_;
  std::vector<Wall> polygons_;
};

}  // namespace

RobotBound robot_lower_bound(const Lab& lab, Vec2 start, double start_dir_rad, const Target& target,
                             const OracleOptions& options) {
  const FreeSpace free(lab, options);
  const double goal_radius = target.radius - options.robot_radius;
  RobotBound bound;
  if (goal_radius < 0.0) return bound;

  // Nodes: 0 = start, then corner nodes, then goal nodes (flagged).
  std::vector<Vec2> nodes{start};
  const double node_radius = options.robot_radius + 1e-6;
  for (const Wall& w : free.polygons()) {
    for (const Vec2 c : w.corners) {
      for (int k = 0; k < options.arc_points; ++k) {
        const Vec2 p = c + unit(2.0 * Pi * k / options.arc_points) * node_radius;
        if (free.point_free(p)) nodes.push_back(p);
      }
    }
  }
  const std::size_t first_goal = nodes.size();
  if (distance(start, target.position) <= goal_radius) {
    bound.reachable = true;
    bound.path = {start};
    return bound;
  }
  if (free.point_free(target.position)) nodes.push_back(target.position);
  for (int k = 0; k < options.goal_points; ++k) {
    const Vec2 p = target.position + unit(2.0 * Pi * k / options.goal_points) * goal_radius;
    if (free.point_free(p)) nodes.push_back(p);
  }

  // Dijkstra on the visibility graph (edges tested lazily: the graphs are a few hundred nodes).
  const std::size_t n = nodes.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> previous(n, n);
  std::vector<bool> done(n, false);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[0] = 0.0;
  queue.emplace(0.0, 0);
  std::size_t reached = n;
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (done[u]) continue;
    done[u] = true;
    if (u >= first_goal) {
      reached = u;
      break;
    }
    for (std::size_t v = 1; v < n; ++v) {
      if (done[v]) continue;
      const double w = distance(nodes[u], nodes[v]);
      if (d + w >= dist[v]) continue;
      if (!free.segment_free(nodes[u], nodes[v])) continue;
      dist[v] = d + w;
      previous[v] = u;
      queue.emplace(dist[v], v);
    }
  }
  if (reached == n) return bound;

  for (std::size_t v = reached; v != n; v = previous[v]) bound.path.push_back(nodes[v]);
  std::reverse(bound.path.begin(), bound.path.end());
  bound.reachable = true;
  bound.path_length = dist[reached];
  if (bound.path.size() >= 2) {
    bound.initial_turn_rad = std::abs(wrap_pi(angle_of(bound.path[1] - bound.path[0]) - start_dir_rad));
  }
  bound.cycles = static_cast<Tick>(std::ceil(bound.path_length / options.max_speed +
                                             bound.initial_turn_rad / options.max_turn_rate - 1e-9));
  return bound;
}

TeamBound team_lower_bound(const Lab& lab, const Grid& grid, int robots, const OracleOptions& options) {
  assert(!lab.targets.empty() && "team_lower_bound needs a target");
  TeamBound team;
  const std::size_t count =
      robots <= 0 ? grid.positions.size() : std::min<std::size_t>(grid.positions.size(), robots);
  Tick worst = 0;
  bool all = true;
  for (std::size_t i = 0; i < count; ++i) {
    const GridPosition& g = grid.positions[i];
    team.robots.push_back(robot_lower_bound(lab, g.position, deg_to_rad(g.dir_deg), lab.targets[0], options));
    all = all && team.robots.back().reachable;
    worst = std::max(worst, team.robots.back().cycles);
  }
  if (all) team.team_cycles = worst;
  return team;
}

}  // namespace tbots::oracle
