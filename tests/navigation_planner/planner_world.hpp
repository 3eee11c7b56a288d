#pragma once
// A tiny truth world for the occupancy-grid and planner tests and benchmarks: rectangular walls, other
// robots as discs, the IR cone model of PROTOCOL.md 6.1 (three rays + wall corners in the cone, robots by
// the disc formula), value noise and 0.1 rounding, and exact unicycle kinematics with the wall-collision
// rule of 5.4 (a centre closer than 0.5 to a wall does not move). Written from the fact sheet.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "tbots/core/angles.hpp"
#include "tbots/core/rng.hpp"
#include "tbots/core/vec2.hpp"
#include "tbots/navigation/nav_types.hpp"
#include "tbots/navigation/occupancy_grid.hpp"

namespace tbots::navigation::planner_testing {

/// Axis-aligned wall block [x0, x1] x [y0, y1] (lab frame).
struct Box {
  double x0, y0, x1, y1;
};

struct Segment {
  Vec2 a;
  Vec2 b;
};

inline double point_segment_distance(Vec2 p, const Segment& s) {
  const Vec2 ab = s.b - s.a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(dot(p - s.a, ab) / len2, 0.0, 1.0) : 0.0;
  return distance(p, s.a + ab * t);
}

/// Distance along the ray (origin, unit u) to segment s, or +inf.
inline double ray_segment_distance(Vec2 origin, Vec2 u, const Segment& s) {
  const Vec2 e = s.b - s.a;
  const double den = cross(u, e);
  if (std::abs(den) < 1e-12) return std::numeric_limits<double>::infinity();
  const Vec2 w = s.a - origin;
  const double t = cross(w, e) / den;
  const double v = cross(w, u) / den;
  if (t < 0.0 || v < 0.0 || v > 1.0) return std::numeric_limits<double>::infinity();
  return t;
}

/// Walls of a lab (in the lab frame) and the IR model.
class World {
 public:
  explicit World(std::vector<Box> boxes) : boxes_(std::move(boxes)) {
    for (const Box& b : boxes_) {
      const Vec2 c[4] = {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}};
      for (int i = 0; i < 4; ++i) {
        segments_.push_back({c[i], c[(i + 1) % 4]});
        corners_.push_back(c[i]);
      }
    }
  }

  /// Distance from p to the nearest wall edge.
  [[nodiscard]] double wall_distance(Vec2 p) const {
    double d = std::numeric_limits<double>::infinity();
    for (const Segment& s : segments_) d = std::min(d, point_segment_distance(p, s));
    return d;
  }
  /// True if p lies inside a wall block.
  [[nodiscard]] bool inside_wall(Vec2 p) const {
    return std::any_of(boxes_.begin(), boxes_.end(),
                       [&](const Box& b) { return p.x > b.x0 && p.x < b.x1 && p.y > b.y0 && p.y < b.y1; });
  }
  /// The segment [a, b] keeps at least `clearance` from every wall (sampled every 0.02).
  [[nodiscard]] bool segment_clear(Vec2 a, Vec2 b, double clearance) const {
    const int n = std::max(1, static_cast<int>(std::ceil(distance(a, b) / 0.02)));
    for (int k = 0; k <= n; ++k) {
      const Vec2 p = a + (b - a) * (static_cast<double>(k) / n);
      if (inside_wall(p) || wall_distance(p) < clearance) return false;
    }
    return true;
  }

  /// Cone distance of a sensor at `sensor` looking along `phi` (PROTOCOL.md 6.1), robots as discs.
  [[nodiscard]] double ir_distance(Vec2 sensor, double phi, const std::vector<Vec2>& robots = {}) const {
    const double half = deg_to_rad(30.0);
    double d = std::numeric_limits<double>::infinity();
    for (const double a : {phi, phi + half, phi - half}) {
      for (const Segment& s : segments_) d = std::min(d, ray_segment_distance(sensor, unit(a), s));
    }
    for (const Vec2 c : corners_) {
      if (std::abs(wrap_pi(angle_of(c - sensor) - phi)) <= half) d = std::min(d, distance(sensor, c));
    }
    for (const Vec2 o : robots) {
      const double dd = distance(sensor, o);
      if (dd <= RobotRadius) return 0.0;
      const double delta = std::abs(wrap_pi(angle_of(o - sensor) - phi));
      const double m = std::asin(RobotRadius / dd);
      if (delta <= half) {
        d = std::min(d, dd - RobotRadius);
      } else if (delta <= half + m) {
        const double psi = delta - half;
        d = std::min(d,
                     dd * std::cos(psi) - std::sqrt(std::max(0.0, 0.25 - std::pow(dd * std::sin(psi), 2))));
      }
    }
    return d;
  }

  /// The four IR values of a robot at `pose` (lab frame): 1/d, plus N(0, noise) and 0.1 rounding if noisy.
  /// `angles`: the sensors' directions relative to the heading (the simulator's defaults unless given).
  IrReadings ir(const Pose2& pose, Rng* rng, double noise, const std::vector<Vec2>& robots = {},
                unsigned mask = 0xF, const std::array<double, NumIr>& angles = DefaultIrAnglesRad) const {
    IrReadings out{};
    for (int i = 0; i < NumIr; ++i) {
      if ((mask & (1U << i)) == 0U) continue;
      const double phi = pose.heading_rad + angles[static_cast<std::size_t>(i)];
      const Vec2 p = pose.position + unit(phi) * RobotRadius;
      const double d = ir_distance(p, phi, robots);
      double v = (d > 0.01 && std::isfinite(d)) ? 1.0 / d : 100.0;
      if (rng != nullptr) {
        v += rng->normal(0.0, noise);
        v = std::floor(10.0 * v + 0.5) / 10.0;
      }
      out[static_cast<std::size_t>(i)] = v;
    }
    return out;
  }

  /// Write the truth into a grid (lab + offset = GPS frame): cells overlapping a wall get `occupied`, the
  /// others `free_value` (0 leaves them Unknown).
  void rasterise(OccupancyGrid& grid, Vec2 offset, float occupied = 3.0F, float free_value = 0.0F) const {
    const double h = 0.5 * grid.resolution();
    for (int y = 0; y < grid.height(); ++y) {
      for (int x = 0; x < grid.width(); ++x) {
        const Vec2 c = grid.centre({x, y}) - offset;
        const bool hit = std::any_of(boxes_.begin(), boxes_.end(), [&](const Box& b) {
          return c.x + h > b.x0 && c.x - h < b.x1 && c.y + h > b.y0 && c.y - h < b.y1;
        });
        if (hit) {
          grid.set_log_odds({x, y}, occupied);
        } else if (free_value != 0.0F && c.x > 0.0 && c.y > 0.0 && c.x < width_ && c.y < height_) {
          grid.set_log_odds({x, y}, free_value);
        }
      }
    }
  }

  void set_arena(double width, double height) {
    width_ = width;
    height_ = height;
  }
  [[nodiscard]] const std::vector<Box>& boxes() const { return boxes_; }

 private:
  std::vector<Box> boxes_;
  std::vector<Segment> segments_;
  std::vector<Vec2> corners_;
  double width_ = 0.0;
  double height_ = 0.0;
};

/// The border of a w x h arena as four thin blocks just outside it.
inline std::vector<Box> border(double w, double h) {
  return {{-0.2, -0.2, w + 0.2, 0.0}, {-0.2, h, w + 0.2, h + 0.2}, {-0.2, 0.0, 0.0, h}, {w, 0.0, w + 0.2, h}};
}

/// A 28 x 14 maze of rooms (lab frame), walls 0.2 thick:
///   west room x in [0, 7] | door 1.6 at y in [9.2, 10.8] | middle room [7, 14] with a block in it |
///   door 1.6 at y in [2, 3.6] | east half split at y = 7 (door 2 at x in [25.5, 27.5]) and the upper
///   east part split at x = 21 (door 1.6 at y in [11, 12.6]); a low wall in the lower east part.
inline World maze28x14() {
  std::vector<Box> b = border(28.0, 14.0);
  b.push_back({6.9, 0.0, 7.1, 9.2});
  b.push_back({6.9, 10.8, 7.1, 14.0});
  b.push_back({13.9, 0.0, 14.1, 2.0});
  b.push_back({13.9, 3.6, 14.1, 14.0});
  b.push_back({9.5, 5.5, 11.5, 8.5});
  b.push_back({14.1, 6.9, 25.5, 7.1});
  b.push_back({27.5, 6.9, 28.0, 7.1});
  b.push_back({20.9, 7.1, 21.1, 11.0});
  b.push_back({20.9, 12.6, 21.1, 14.0});
  b.push_back({19.0, 2.5, 19.5, 5.5});
  World w(b);
  w.set_arena(28.0, 14.0);
  return w;
}

/// Exact unicycle with the simulator's limits: v in [-0.15, 0.15] per cycle, omega in [-0.3, 0.3] per cycle;
/// translation with the old heading, cancelled when the new centre would be closer than 0.5 to a wall (or
/// than 1.0 to another robot it moves towards).
struct Unicycle {
  Pose2 pose;
  bool collided = false;
  int collisions = 0;
  void step(const World& world, double v, double omega, const std::vector<Vec2>& robots = {}) {
    v = std::clamp(v, -0.15, 0.15);
    omega = std::clamp(omega, -0.3, 0.3);
    const Vec2 next = pose.position + unit(pose.heading_rad) * v;
    bool hit = world.wall_distance(next) < RobotRadius || world.inside_wall(next);
    for (const Vec2 o : robots) {
      // Robot contact counts only when moving towards the other (PROTOCOL.md 5.4).
      if (distance(next, o) < 2.0 * RobotRadius && v != 0.0 &&
          dot(o - pose.position, unit(pose.heading_rad)) * v > 0.0)
        hit = true;
    }
    if (!hit) pose.position = next;
    pose.heading_rad = wrap_pi(pose.heading_rad + omega);
    if (hit && !collided) ++collisions;
    collided = hit;
  }
};

}  // namespace tbots::navigation::planner_testing
