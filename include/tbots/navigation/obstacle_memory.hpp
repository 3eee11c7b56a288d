#pragma once
// A short local memory of obstacle points in the GPS frame, built from IR readings (PROTOCOL.md 6.1).
// A reading v says: the nearest obstacle inside the sensor's +-30 degree cone is at d = 1/v from the sensor
// on the perimeter. The point is placed on the sensor axis (or on a small arc across the cone), which is
// conservative along the axis; only near readings place points (see min_value). Points age out (other robots
// move), and a new reading clears older points it proves absent: nothing in its cone is closer than d.
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "tbots/core/result.hpp"
#include "tbots/core/tick.hpp"
#include "tbots/navigation/nav_types.hpp"

namespace tbots::navigation {

struct ObstacleMemoryConfig {
  std::array<double, NumIr> ir_angles_rad = DefaultIrAnglesRad;  ///< sensor directions relative to heading
  double sensor_offset = RobotRadius;                            ///< sensors sit on the perimeter
  /// Per sensor, values at or below place no point (front: d >= 0.5, others: d >= 1.25). Why so high: the
  /// cone is +-30 degrees wide, so a wall parallel to the path at lateral distance L shows up on the front
  /// sensor at d = 2 L (less when oblique); far front readings put on the axis would invent obstacles on a
  /// free path (a corridor). At d < 0.5 that phantom is within the robot's own clearance anyway. The side and
  /// back axes point away from the path, so they may place farther points. Far readings still clear.
  std::array<double, NumIr> min_value = {2.0, 0.8, 0.8, 0.8};
  /// Default layout only (0 front, 1 left, 2 right): put a front reading on the cone edge of the side whose
  /// sensor reads closer, when the two side values differ by more than front_edge_min_difference. Off by
  /// default: at corners the side readings point the wrong way (tried, it added phantoms in a corridor).
  bool front_edge_placement = false;
  double front_edge_min_difference = 0.15;
  Tick side_value_max_age = 2;                ///< cycles a side value stays usable for that decision
  double front_ambiguous_max_distance = 0.5;  ///< without side values, only nearer front readings place
  double cone_half_angle_rad = deg_to_rad(30.0);
  double clear_floor_value = 0.3;  ///< values below count as this for clearing (d <= 3.3)
  double max_value = 20.0;         ///< values above are clipped (d >= 0.05)
  Tick max_age = 150;              ///< cycles a point is kept
  /// Cycles a point is kept when its reading is a teammate's body (it moves on: an older point is a phantom).
  Tick teammate_max_age = 150;
  double merge_radius = 0.1;     ///< a new point this close to a kept one refreshes it instead
  std::size_t max_points = 400;  ///< the oldest points go first beyond this
  int arc_points = 1;            ///< points per reading: 1 = on the axis; 3 = axis and +-20 degrees
  double arc_half_angle_rad = deg_to_rad(20.0);
  bool clear_free_space = true;  ///< readings remove older points their cone proves absent
  double clear_half_angle_rad = deg_to_rad(25.0);
  /// A reading v clears older points in its cone closer than 1 / (v + clear_value_margin) - clear_margin
  /// (the value noise is 0.1; the margin also covers the pose error between the two readings).
  double clear_value_margin = 0.2;
  double clear_margin = 0.1;
  double body_clear_radius = 0.45;  ///< points this close to the centre are impossible: dropped
  double clear_max_range = 2.5;     ///< from the sensor, units
  /// Ranges: 0 < clear_floor_value <= min_value < max_value, max_age >= 0, max_points >= 1, arc_points in {1,
  /// 3}, margins >= 0.
  [[nodiscard]] Status validate() const;
};

struct ObstaclePoint {
  Vec2 position;     ///< GPS frame
  Tick seen = 0;     ///< tick of the last reading that placed or refreshed it
  int sensor = 0;    ///< IR id that placed it
  Tick max_age = 0;  ///< cycles it is kept after `seen` (the config's max_age or teammate_max_age)
};

class ObstacleMemory {
 public:
  /// Precondition: config.validate() is ok.
  explicit ObstacleMemory(ObstacleMemoryConfig config = {});

  /// Add one cycle's IR readings taken at `pose` (estimated, GPS frame) and drop expired points.
  /// `teammate[i]`: reading i is a teammate's body (kept teammate_max_age cycles only).
  void add_readings(const Pose2& pose, const IrReadings& ir, Tick tick,
                    const std::array<bool, NumIr>& teammate = {});
  /// Drop the points older than their max_age at `now`.
  void expire(Tick now);
  /// Forget everything.
  void clear() { points_.clear(); }

  [[nodiscard]] const std::vector<ObstaclePoint>& points() const { return points_; }
  /// Points within `radius` of `origin`.
  [[nodiscard]] std::vector<Vec2> points_within(Vec2 origin, double radius) const;
  /// The point nearest to `origin` within `max_distance`, if any.
  [[nodiscard]] std::optional<ObstaclePoint> nearest(Vec2 origin, double max_distance = 1e9) const;
  /// How far a disc of radius `clearance` can move from `origin` along `direction_rad` before touching a
  /// point, capped at `range` (points behind the origin are ignored).
  [[nodiscard]] double free_distance(Vec2 origin, double direction_rad, double range, double clearance) const;
  /// free_distance(...) >= range.
  [[nodiscard]] bool is_free(Vec2 origin, double direction_rad, double range, double clearance) const {
    return free_distance(origin, direction_rad, range, clearance) >= range;
  }
  [[nodiscard]] const ObstacleMemoryConfig& config() const { return config_; }

 private:
  void place(Vec2 p, Tick tick, int sensor, Tick max_age);
  void clear_cone(Vec2 sensor, double direction_rad, double value, Tick tick);

  struct Recent {
    double value = 0.0;
    Tick tick = 0;
  };

  ObstacleMemoryConfig config_;
  std::vector<ObstaclePoint> points_;
  std::array<std::optional<Recent>, NumIr> recent_{};
};

/// Free distance along `direction_rad` for a disc of radius `clearance` among `points` given relative to
/// the origin; capped at `range`. Shared by the memory and the planner's scan.
double free_distance_among(const std::vector<Vec2>& relative_points, double direction_rad, double range,
                           double clearance);

}  // namespace tbots::navigation
