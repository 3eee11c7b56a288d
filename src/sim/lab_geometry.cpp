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

// Point to face distance, decided by the projections on the face direction as the official wall code does (so
// axis-aligned faces give |p.y - a.y| exactly).
double segment_distance(Vec2 p, const detail::WallFace& f) {
  if (f.ux * (p.x - f.a.x) + f.uy * (p.y - f.a.y) < 0.0) return point_distance(p, f.a);
  if (f.ux * (p.x - f.b.x) + f.uy * (p.y - f.b.y) > 0.0) return point_distance(p, f.b);
  return std::fabs(f.uy * (p.x - f.a.x) - f.ux * (p.y - f.a.y));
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
// tan_theta = std::tan(theta), computed once per ray by the callers.
Vec2 line_intersection(Vec2 p, double theta, double tan_theta, Vec2 a, Vec2 b) {
  if (theta == Pi / 2.0) {
    const double slope = (b.y - a.y) / (b.x - a.x);
    return {p.x, slope * (p.x - a.x) + a.y};
  }
  if (a.x == b.x) return {a.x, tan_theta * (a.x - p.x) + p.y};
  const double m1 = tan_theta;
  const double c1 = p.y - m1 * p.x;
  const double m2 = (b.y - a.y) / (b.x - a.x);
  const double c2 = a.y - m2 * a.x;
  return {(c1 - c2) / (m2 - m1), (m2 * c1 - m1 * c2) / (m2 - m1)};
}

// A face hit test with the directions and distances of its two ends already known.
std::optional<double> face_hit(Vec2 p, double theta, double tan_theta, Vec2 a, double alpha, double dist_a,
                               Vec2 b, double beta, double dist_b) {
  if (alpha == beta) {
    if (theta == alpha) return std::min(dist_a, dist_b);
    return std::nullopt;
  }
  if (!between(theta, alpha, beta)) return std::nullopt;
  return point_distance(p, line_intersection(p, theta, tan_theta, a, b));
}

std::optional<double> wall_ray_distance(const Wall& wall, Vec2 p, double theta, double tan_theta) {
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
    const std::optional<double> d = face_hit(p, theta, tan_theta, a, alpha, dist_a, b, beta, dist_b);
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

// One wall's part of the cone: its corner directions once, the three rays on each face, the corners
// inside the cone.
template <class Consider>
void cone_wall(const Wall& wall, Vec2 p, const double (&thetas)[3], const double (&tans)[3], double dir_rad,
               double half_angle_rad, Consider&& consider) {
  thread_local std::vector<double> dirs;
  thread_local std::vector<double> dists;
  const std::size_t n = wall.corners.size();
  if (n == 0) return;
  dirs.resize(n);
  dists.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    dirs[i] = direction_to(p, wall.corners[i]);
    dists[i] = point_distance(p, wall.corners[i]);
  }
  for (std::size_t k = 0; k < 3; ++k) {
    std::size_t a = n - 1;
    for (std::size_t b = 0; b < n; ++b) {
      consider(face_hit(p, thetas[k], tans[k], wall.corners[a], dirs[a], dists[a], wall.corners[b], dirs[b],
                        dists[b]));
      a = b;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    double delta = std::fabs(dirs[i] - dir_rad);
    if (delta > Pi) delta = 2.0 * Pi - delta;
    if (delta <= half_angle_rad) consider(dists[i]);
  }
}

// Culling: skip a wall when it provably yields nothing, or nothing below the best value so far. The bounds
// allow for rounding (why they hold: cone_distance); they assume moderate coordinates.
constexpr double CullBound = 1e6;           // |x|, |y| of corners and query points (no overflow in squares)
constexpr double AngleMargin = 1e-9;        // a skipped wall lies outside a cone by at least this angle (rad)
constexpr double ConditionRatio = 1e-3;     // face lines at least this times the far distance away from p
constexpr double MaxCulledHalfAngle = 1.5;  // the cone proof needs a half-angle below pi / 2

bool bounded(Vec2 p) {
  return std::fabs(p.x) <= CullBound && std::fabs(p.y) <= CullBound;
}

// A lower bound must exceed the best value by this before a wall is skipped; the rounding errors of the
// bounds and of the skipped values stay below 1e-11 * (1 + scale).
double distance_margin(double extent, Vec2 p) {
  return 1e-9 * (1.0 + extent + std::fabs(p.x) + std::fabs(p.y));
}

// Distance from p to the box, never above the computed distance to a corner in it (the per-axis gaps are
// rounded differences of the same kind, and rounding is monotonic).
double box_distance(const detail::WallBox& b, Vec2 p) {
  const double ex = p.x < b.min_x ? b.min_x - p.x : (p.x > b.max_x ? p.x - b.max_x : 0.0);
  const double ey = p.y < b.min_y ? b.min_y - p.y : (p.y > b.max_y ? p.y - b.max_y : 0.0);
  return std::sqrt(ex * ex + ey * ey);
}

// An upper bound of the distance from p to any point of the box (L1 to the farthest corner).
double box_far_distance(const detail::WallBox& b, Vec2 p) {
  return std::max(std::fabs(p.x - b.min_x), std::fabs(p.x - b.max_x)) +
         std::max(std::fabs(p.y - b.min_y), std::fabs(p.y - b.max_y));
}

// True if n . (c - p) > AngleMargin * far for every corner c of the box, n a unit vector and far >= |c - p|_1
// (box_far_distance): the whole box lies in the open half-plane on n's side of the line through p, at an
// angle of at least ~AngleMargin from it. The smallest n . (c - p) is at the corner picked by the signs of n.
bool box_beyond(const detail::WallBox& b, Vec2 p, Vec2 n, double far) {
  const double x = n.x >= 0.0 ? b.min_x : b.max_x;
  const double y = n.y >= 0.0 ? b.min_y : b.max_y;
  return n.x * (x - p.x) + n.y * (y - p.y) > AngleMargin * far;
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
  cull_ = true;
  for (const Wall& wall : walls_) {
    constexpr double Inf = std::numeric_limits<double>::infinity();
    detail::WallBox box{Inf, Inf, -Inf, -Inf};
    first_face_.push_back(faces_.size());
    const std::size_t n = wall.corners.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 c = wall.corners[i];
      box = {std::min(box.min_x, c.x), std::min(box.min_y, c.y), std::max(box.max_x, c.x),
             std::max(box.max_y, c.y)};
      if (!bounded(c)) cull_ = false;  // also NaN
      extent_ = std::max(extent_, std::fabs(c.x) + std::fabs(c.y));
      const Vec2 a = wall.corners[(i + n - 1) % n];
      const double len = point_distance(a, c);
      faces_.push_back({a, c, (c.x - a.x) / len, (c.y - a.y) / len});
    }
    boxes_.push_back(box);
  }
  first_face_.push_back(faces_.size());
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

bool LabGeometry::well_conditioned(std::size_t wall, Vec2 p) const {
  const double far = box_far_distance(boxes_[wall], p);
  for (std::size_t f = first_face_[wall]; f < first_face_[wall + 1]; ++f) {
    const detail::WallFace& face = faces_[f];
    const double h = std::fabs(face.uy * (p.x - face.a.x) - face.ux * (p.y - face.a.y));
    if (!(h >= ConditionRatio * far)) return false;  // also a zero-length face (NaN)
  }
  return true;
}

double LabGeometry::edge_distance(Vec2 p) const {
  // Walls in order (the border first gives a small bound early); a wall whose box is farther than the best
  // edge so far is skipped: its corner distances are >= the box distance, its perpendicular distances within
  // rounding of a point of the box.
  const bool cull = cull_ && bounded(p);
  const double margin = distance_margin(extent_, p);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    if (cull && box_distance(boxes_[w], p) > best + margin) continue;
    for (std::size_t f = first_face_[w]; f < first_face_[w + 1]; ++f) {
      const double d = segment_distance(p, faces_[f]);
      if (d < best) best = d;
    }
  }
  return best;
}

std::optional<double> LabGeometry::ray_distance(Vec2 p, double dir_rad, double min_height) const {
  const double theta = normalise(dir_rad);
  // A wall whose box lies wholly on one side of the ray's line or behind p (by an angle far above the
  // rounding of the corner directions) has no face whose end directions enclose theta: it yields nothing, so
  // skipping it cannot change the result in any order.
  const bool cull = cull_ && bounded(p) && std::isfinite(theta);
  const Vec2 u = cull ? Vec2{std::cos(theta), std::sin(theta)} : Vec2{};
  const double tan_theta = std::tan(theta);
  std::optional<double> best;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const Wall& wall = walls_[w];
    if (wall.height < min_height) continue;
    if (cull) {
      const detail::WallBox& box = boxes_[w];
      const double far = box_far_distance(box, p);
      if (box_beyond(box, p, {-u.y, u.x}, far) || box_beyond(box, p, {u.y, -u.x}, far) ||
          box_beyond(box, p, {-u.x, -u.y}, far))
        continue;
    }
    const auto d = wall_ray_distance(wall, p, theta, tan_theta);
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

// Why skipping walls leaves every bit of the cone distance as it was:
// * Outside the cone. If the box lies (by an angle >= ~AngleMargin) left of the ray dir + half, right of
//   dir - half, or behind p, every corner direction is that far from the cone (atan2 is off by ~1e-16 rad),
//   so no corner passes the angle test and no face's end directions enclose one of the three rays (both
//   ends lie in one open half-plane, and so does the shorter arc between them): the wall yields nothing.
// * Too far. A corner distance is >= the box distance (monotonic rounding). A face hit is the slope-intercept
//   intersection; its error grows as 1 / sin of the angle between ray and face, which is >= h / far when
//   the face line is h away from p. Where every face line is >= ConditionRatio * far away, each hit lies
//   within ~1e-12 * (1 + scale) of a point of the box (the end-direction test admits rays ~1e-16 rad
//   outside the face; the slope-intercept terms are ~1e-16 * scale / sin). Nearer to a face line the
//   computed hit may land anywhere along it (nearly parallel ray), so such a wall is always visited.
//   The border encloses p; its faces are axis-aligned, and its computed hits keep the face's x (vertical)
//   or y (horizontal, to 2 ulps), so they are >= p's distance to the nearest border line.
// * Order. Wall 0 (the border) comes first in the plain loop and, for p strictly inside, yields no NaN, so
//   the plain result is the minimum of the non-NaN candidates (a NaN later never wins a "<"). The culled loop
//   takes that minimum in any order, nearest bound first so that the skipping bites early. Elsewhere (p on
//   or outside the border, unusual angles) the plain loop runs.
std::optional<double> LabGeometry::cone_distance(Vec2 p, double dir_rad, double half_angle_rad) const {
  const double thetas[3] = {normalise(dir_rad), normalise(dir_rad + half_angle_rad),
                            normalise(dir_rad - half_angle_rad)};
  const double tans[3] = {std::tan(thetas[0]), std::tan(thetas[1]), std::tan(thetas[2])};
  const Vec2 top = walls_[0].corners[2];  // the border is (0, 0), (W, 0), (W, H), (0, H)
  const double margin = distance_margin(extent_, p);
  const double border_bound = std::min(std::min(p.x, top.x - p.x), std::min(p.y, top.y - p.y));
  const bool cull = cull_ && dir_rad >= -Pi && dir_rad <= Pi && half_angle_rad >= 0.0 &&
                    half_angle_rad <= MaxCulledHalfAngle && bounded(p) && border_bound > margin;
  if (!cull) {
    std::optional<double> best;
    const auto consider = [&best](std::optional<double> d) {
      if (d && (!best || *d < *best)) best = d;
    };
    for (const Wall& wall : walls_) cone_wall(wall, p, thetas, tans, dir_rad, half_angle_rad, consider);
    return best;
  }

  const Vec2 u{std::cos(dir_rad), std::sin(dir_rad)};
  thread_local double half = std::numeric_limits<double>::quiet_NaN(), ch, sh;  // callers use one half-angle
  if (!(half == half_angle_rad)) {
    half = half_angle_rad;
    ch = std::cos(half);
    sh = std::sin(half);
  }
  const Vec2 left{u.x * ch - u.y * sh, u.y * ch + u.x * sh};
  const Vec2 right{u.x * ch + u.y * sh, u.y * ch - u.x * sh};
  // (lower bound, wall) of the walls that may be seen; the border is bounded by its nearest line.
  thread_local std::vector<std::pair<double, std::size_t>> order;
  order.clear();
  order.emplace_back(border_bound, 0);
  for (std::size_t w = 1; w < walls_.size(); ++w) {
    const detail::WallBox& box = boxes_[w];
    const double far = box_far_distance(box, p);
    if (box_beyond(box, p, {-left.y, left.x}, far) || box_beyond(box, p, {right.y, -right.x}, far) ||
        box_beyond(box, p, {-u.x, -u.y}, far))
      continue;
    order.emplace_back(box_distance(box, p), w);
  }
  std::sort(order.begin(), order.end());

  std::optional<double> best;
  const auto consider = [&best](std::optional<double> d) {
    if (d && !std::isnan(*d) && (!best || *d < *best)) best = d;
  };
  for (const auto& [bound, w] : order) {
    if (best && bound > *best + margin && (w == 0 || well_conditioned(w, p))) continue;
    cone_wall(walls_[w], p, thetas, tans, dir_rad, half_angle_rad, consider);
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

bool LabGeometry::nodes_reachable(std::size_t i, std::size_t j) const {
  std::int8_t& known = node_reach_[i * path_nodes_.size() + j];
  if (known < 0) {
    known = robot_reachable(path_nodes_[i], path_nodes_[j]) ? 1 : 0;
    node_reach_[j * path_nodes_.size() + i] = known;
  }
  return known == 1;
}

std::optional<double> LabGeometry::path_distance(Vec2 a, Vec2 b) const {
  if (robot_reachable(a, b)) return point_distance(a, b);
  const std::size_t n = path_nodes_.size();
  if (node_reach_.size() != n * n) node_reach_.assign(n * n, -1);
  // A* from a over the nodes, the straight distance to b as the (consistent) heuristic; b joins from the
  // nodes that see it. An edge is tested (three segment tests against the walls) only when a node that could
  // lie on a shorter path needs it, and kept for later queries: building the whole graph took 188 M
  // instructions on CiberRato 2011 final (~50 ms in one step of the match) for the one query a match makes.
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<bool> closed(n, false);
  using Item = std::pair<double, std::size_t>;  // (g + h, node)
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (std::size_t i = 0; i < n; ++i) {
    if (!robot_reachable(a, path_nodes_[i])) continue;
    g[i] = point_distance(a, path_nodes_[i]);
    open.emplace(g[i] + point_distance(path_nodes_[i], b), i);
  }
  double best = std::numeric_limits<double>::infinity();
  while (!open.empty()) {
    const auto [f, u] = open.top();
    open.pop();
    if (closed[u]) continue;
    if (f >= best) break;  // every path still open is at least this long
    closed[u] = true;
    const Vec2 pu = path_nodes_[u];
    if (robot_reachable(pu, b)) best = std::min(best, g[u] + point_distance(pu, b));
    for (std::size_t v = 0; v < n; ++v) {
      if (closed[v] || v == u) continue;
      const double via = g[u] + point_distance(pu, path_nodes_[v]);
      if (via >= g[v]) continue;
      const double f_v = via + point_distance(path_nodes_[v], b);
      if (f_v >= best || !nodes_reachable(u, v)) continue;
      g[v] = via;
      open.emplace(f_v, v);
    }
  }
  if (best == std::numeric_limits<double>::infinity()) return std::nullopt;
  return best;
}

}  // namespace tbots::sim
