#pragma once
// A tiny deterministic truth simulator for the navigation tests: walls as segments, the simulator's motor
// filter and kinematics (PROTOCOL.md 5.2-5.4), its IR cone model (6.1), delayed compass (6.3, 6.7) and GPS
// with offset (6.4). Written from the fact sheet; no code of the official simulator.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <vector>

#include "tbots/core/angles.hpp"
#include "tbots/core/rng.hpp"
#include "tbots/core/vec2.hpp"
#include "tbots/navigation/nav_types.hpp"

namespace tbots::navigation::testing {

struct Segment {
  Vec2 a;
  Vec2 b;
};

/// Distance from point p to segment s.
inline double point_segment_distance(Vec2 p, const Segment& s) {
  const Vec2 ab = s.b - s.a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(dot(p - s.a, ab) / len2, 0.0, 1.0) : 0.0;
  return distance(p, s.a + ab * t);
}

/// Distance along the ray (origin, unit direction u) to segment s, or +inf.
inline double ray_segment_distance(Vec2 origin, Vec2 u, const Segment& s) {
  const Vec2 e = s.b - s.a;
  const double den = cross(u, e);
  if (std::abs(den) < 1e-12) return std::numeric_limits<double>::infinity();
  const Vec2 w = s.a - origin;
  const double t = cross(w, e) / den;  // along the ray
  const double v = cross(w, u) / den;  // along the segment
  if (t < 0.0 || v < 0.0 || v > 1.0) return std::numeric_limits<double>::infinity();
  return t;
}

/// Closed polygon (corners in order) as segments.
inline std::vector<Segment> polygon(const std::vector<Vec2>& corners) {
  std::vector<Segment> out;
  for (std::size_t i = 0; i < corners.size(); ++i)
    out.push_back({corners[i], corners[(i + 1) % corners.size()]});
  return out;
}

/// A rectangular wall block [x0,x1] x [y0,y1] as four segments.
inline std::vector<Segment> block(double x0, double y0, double x1, double y1) {
  return polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

struct WorldConfig {
  double motor_noise = 0.0;  ///< relative
  double gps_sigma = 0.0;    ///< per axis
  Vec2 gps_offset{0.0, 0.0};
  bool gps_round = false;  ///< round GPS to 0.1
  double ir_noise = 0.0;   ///< additive on the value
  bool ir_round = false;   ///< round IR values to 0.1
  double compass_sigma_deg = 0.0;
  bool compass_round = false;  ///< whole degrees
  int compass_latency = 0;     ///< cycles
};

/// The simulator's noisy world with the robot's true state.
class TestWorld {
 public:
  TestWorld(std::vector<Segment> walls, Pose2 start, WorldConfig config, std::uint64_t seed)
      : walls_(std::move(walls)),
        config_(config),
        pose_(start),
        motor_rng_(Rng::derive(seed, "motor")),
        gps_rng_(Rng::derive(seed, "gps")),
        ir_rng_(Rng::derive(seed, "ir")),
        compass_rng_(Rng::derive(seed, "compass")) {}

  /// One RUNNING motion step with the inputs in force; returns the collision flag.
  bool step(MotorCommand command) {
    const MotorCommand in = clamped(command);
    out_l_ = (0.5 * in.left + 0.5 * out_l_) * motor_rng_.normal(1.0, config_.motor_noise);
    out_r_ = (0.5 * in.right + 0.5 * out_r_) * motor_rng_.normal(1.0, config_.motor_noise);
    const double v = 0.5 * (out_l_ + out_r_);
    const double w = out_r_ - out_l_;
    const Vec2 next = pose_.position + unit(pose_.heading_rad) * v;
    const bool hit = wall_distance(next) < RobotRadius;
    if (!hit) pose_.position = next;
    pose_.heading_rad = wrap_once(pose_.heading_rad + w);
    if (hit && !collided_) ++collisions_;
    collided_ = hit;
    ++steps_;
    return hit;
  }

  /// Sensor update of one cycle (called once per cycle, after the motion): advances the compass FIFO.
  void update_sensors() {
    const double c = rad_to_deg(
        wrap_pi(pose_.heading_rad + compass_rng_.normal(0.0, deg_to_rad(config_.compass_sigma_deg))));
    compass_fifo_.push_back(config_.compass_round ? std::floor(c + 0.5) : c);
    while (static_cast<int>(compass_fifo_.size()) > config_.compass_latency + 1) compass_fifo_.pop_front();
  }

  /// Compass value (radians) as the Measures would carry it: default 0 until the FIFO has aged.
  [[nodiscard]] double compass_rad() const {
    if (static_cast<int>(compass_fifo_.size()) < config_.compass_latency + 1) return 0.0;
    return deg_to_rad(compass_fifo_.front());
  }

  /// Noisy GPS of the current position.
  Vec2 gps() {
    Vec2 g{pose_.position.x + gps_rng_.normal(0.0, config_.gps_sigma) + config_.gps_offset.x,
           pose_.position.y + gps_rng_.normal(0.0, config_.gps_sigma) + config_.gps_offset.y};
    if (config_.gps_round) g = {std::floor(10.0 * g.x + 0.5) / 10.0, std::floor(10.0 * g.y + 0.5) / 10.0};
    return g;
  }

  /// Cone distance of IR sensor i from the sensor on the perimeter (3 rays + wall corners within 30 degrees).
  [[nodiscard]] double ir_distance(int i) const {
    const double phi = pose_.heading_rad + DefaultIrAnglesRad[static_cast<std::size_t>(i)];
    const Vec2 p = pose_.position + unit(phi) * RobotRadius;
    const double half = deg_to_rad(30.0);
    double d = std::numeric_limits<double>::infinity();
    for (const double a : {phi, phi + half, phi - half}) {
      for (const Segment& s : walls_) d = std::min(d, ray_segment_distance(p, unit(a), s));
    }
    for (const Segment& s : walls_) {
      for (const Vec2 c : {s.a, s.b}) {
        if (std::abs(wrap_pi(angle_of(c - p) - phi)) <= half) d = std::min(d, distance(p, c));
      }
    }
    return d;
  }

  /// IR value as the simulator reports it.
  double ir_value(int i) {
    const double d = ir_distance(i);
    double v = (d > 0.01 && std::isfinite(d)) ? 1.0 / d : 100.0;
    v += ir_rng_.normal(0.0, config_.ir_noise);
    if (config_.ir_round) v = std::floor(10.0 * v + 0.5) / 10.0;
    return v;
  }

  [[nodiscard]] double wall_distance(Vec2 p) const {
    double d = std::numeric_limits<double>::infinity();
    for (const Segment& s : walls_) d = std::min(d, point_segment_distance(p, s));
    return d;
  }

  /// True pose in the GPS frame (lab pose + offset).
  [[nodiscard]] Pose2 truth_gps_frame() const {
    return {pose_.position + config_.gps_offset, pose_.heading_rad};
  }
  [[nodiscard]] const Pose2& truth() const { return pose_; }
  [[nodiscard]] const WorldConfig& config() const { return config_; }
  [[nodiscard]] int collisions() const { return collisions_; }
  [[nodiscard]] bool collided() const { return collided_; }
  [[nodiscard]] int steps() const { return steps_; }
  [[nodiscard]] const std::vector<Segment>& walls() const { return walls_; }

 private:
  std::vector<Segment> walls_;
  WorldConfig config_;
  Pose2 pose_;
  double out_l_ = 0.0;
  double out_r_ = 0.0;
  bool collided_ = false;
  int collisions_ = 0;
  int steps_ = 0;
  std::deque<double> compass_fifo_;
  Rng motor_rng_;
  Rng gps_rng_;
  Rng ir_rng_;
  Rng compass_rng_;
};

/// The project's default noise (V22 defaults): motor 1.5 %, GPS 0.5 + offset, IR 0.1, compass 2 deg / 4
/// cycles.
inline WorldConfig noisy_world_config() {
  WorldConfig c;
  c.motor_noise = 0.015;
  c.gps_sigma = 0.5;
  c.gps_offset = {840.19, 394.38};
  c.gps_round = true;
  c.ir_noise = 0.1;
  c.ir_round = true;
  c.compass_sigma_deg = 2.0;
  c.compass_round = true;
  c.compass_latency = 4;
  return c;
}

}  // namespace tbots::navigation::testing
