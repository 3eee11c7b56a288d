#include "tbots/navigation/obstacle_memory.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace tbots::navigation {

Status ObstacleMemoryConfig::validate() const {
  for (const double m : min_value) {
    if (!(clear_floor_value > 0.0) || clear_floor_value > m || !(max_value > m))
      return Error{"ObstacleMemoryConfig", "need 0 < clear_floor_value <= min_value < max_value"};
  }
  if (max_age < 0 || teammate_max_age < 0)
    return Error{"ObstacleMemoryConfig", "max_age and teammate_max_age must be >= 0"};
  if (max_points < 1) return Error{"ObstacleMemoryConfig", "max_points must be >= 1"};
  if (arc_points != 1 && arc_points != 3) return Error{"ObstacleMemoryConfig", "arc_points must be 1 or 3"};
  if (merge_radius < 0.0 || clear_margin < 0.0 || clear_value_margin < 0.0 || clear_max_range < 0.0 ||
      body_clear_radius < 0.0 || sensor_offset < 0.0)
    return Error{"ObstacleMemoryConfig", "margins and ranges must be >= 0"};
  return ok_status();
}

double free_distance_among(const std::vector<Vec2>& relative_points, double direction_rad, double range,
                           double clearance) {
  const Vec2 u = unit(direction_rad);
  const double c2 = clearance * clearance;
  double free = range;
  for (const Vec2 r : relative_points) {
    const double along = dot(r, u);
    if (along <= 0.0) continue;  // moving away from it
    const double lateral = cross(u, r);
    const double l2 = lateral * lateral;
    if (l2 >= c2) continue;
    const double hit = along - std::sqrt(c2 - l2);
    free = std::min(free, std::max(0.0, hit));
  }
  return free;
}

ObstacleMemory::ObstacleMemory(ObstacleMemoryConfig config) : config_(config) {
  assert(config_.validate().ok() && "ObstacleMemoryConfig invalid");
  points_.reserve(config_.max_points + 8);
}

void ObstacleMemory::place(Vec2 p, Tick tick, int sensor, Tick max_age) {
  const double m2 = config_.merge_radius * config_.merge_radius;
  for (ObstaclePoint& q : points_) {
    const Vec2 d = q.position - p;
    if (dot(d, d) <= m2) {
      q.seen = tick;
      q.sensor = sensor;
      q.max_age = max_age;
      return;
    }
  }
  if (points_.size() >= config_.max_points) {
    const auto oldest =
        std::min_element(points_.begin(), points_.end(),
                         [](const ObstaclePoint& a, const ObstaclePoint& b) { return a.seen < b.seen; });
    points_.erase(oldest);
  }
  points_.push_back({p, tick, sensor, max_age});
}

void ObstacleMemory::clear_cone(Vec2 sensor, double direction_rad, double value, Tick tick) {
  const double v = std::max(value, config_.clear_floor_value);
  const double reach =
      std::min(config_.clear_max_range, 1.0 / (v + config_.clear_value_margin) - config_.clear_margin);
  if (reach <= 0.0) return;
  const double cos_half = std::cos(config_.clear_half_angle_rad);
  const Vec2 u = unit(direction_rad);
  std::erase_if(points_, [&](const ObstaclePoint& q) {
    if (q.seen >= tick) return false;
    const Vec2 r = q.position - sensor;
    const double d = norm(r);
    return d < reach && dot(r, u) >= cos_half * d;
  });
}

void ObstacleMemory::add_readings(const Pose2& pose, const IrReadings& ir, Tick tick,
                                  const std::array<bool, NumIr>& teammate) {
  for (int i = 0; i < NumIr; ++i) {
    if (ir[static_cast<std::size_t>(i)])
      recent_[static_cast<std::size_t>(i)] = Recent{*ir[static_cast<std::size_t>(i)], tick};
  }
  // Side values of this or the last cycles decide where a front reading goes (requests rotate, so a side
  // sensor is often missing in a given cycle).
  const auto side = [&](std::size_t k) -> std::optional<double> {
    const auto& r = recent_[k];
    if (!r || tick - r->tick > config_.side_value_max_age) return std::nullopt;
    return r->value;
  };
  for (int i = 0; i < NumIr; ++i) {
    const auto& value = ir[static_cast<std::size_t>(i)];
    if (!value) continue;
    const double phi = pose.heading_rad + config_.ir_angles_rad[static_cast<std::size_t>(i)];
    const Vec2 sensor = pose.position + unit(phi) * config_.sensor_offset;
    const double v = std::min(*value, config_.max_value);
    // A low (even negative, by noise) value means nothing near: only free space.
    if (config_.clear_free_space) clear_cone(sensor, phi, v, tick);
    if (v <= config_.min_value[static_cast<std::size_t>(i)]) continue;
    const double measured = 1.0 / v;
    // The cone reports the nearest obstacle anywhere within +-30 degrees. For the front sensor on an oblique
    // wall that is the cone edge on the wall's side (the side whose sensor reads closer); on the axis it
    // would be a phantom straight ahead. Similar side readings mean a wall ahead: keep the axis.
    double at = phi;
    if (i == 0 && config_.front_edge_placement) {
      const std::optional<double> left = side(1);
      const std::optional<double> right = side(2);
      if (!left || !right) {
        if (measured > config_.front_ambiguous_max_distance) continue;  // no side evidence: only if near
      } else if (std::abs(*left - *right) > config_.front_edge_min_difference) {
        at = phi + (*left > *right ? 1.0 : -1.0) * config_.cone_half_angle_rad;
      }
    }
    const Tick age = teammate[static_cast<std::size_t>(i)] ? config_.teammate_max_age : config_.max_age;
    place(sensor + unit(at) * measured, tick, i, age);
    if (config_.arc_points == 3) {
      place(sensor + unit(phi + config_.arc_half_angle_rad) * measured, tick, i, age);
      place(sensor + unit(phi - config_.arc_half_angle_rad) * measured, tick, i, age);
    }
  }
  const double body2 = config_.body_clear_radius * config_.body_clear_radius;
  std::erase_if(points_, [&](const ObstaclePoint& q) {
    const Vec2 d = q.position - pose.position;
    return dot(d, d) < body2;
  });
  expire(tick);
}

void ObstacleMemory::expire(Tick now) {
  std::erase_if(points_, [&](const ObstaclePoint& q) { return now - q.seen > q.max_age; });
}

std::vector<Vec2> ObstacleMemory::points_within(Vec2 origin, double radius) const {
  std::vector<Vec2> out;
  const double r2 = radius * radius;
  for (const ObstaclePoint& q : points_) {
    const Vec2 d = q.position - origin;
    if (dot(d, d) <= r2) out.push_back(q.position);
  }
  return out;
}

std::optional<ObstaclePoint> ObstacleMemory::nearest(Vec2 origin, double max_distance) const {
  std::optional<ObstaclePoint> best;
  double best2 = max_distance * max_distance;
  for (const ObstaclePoint& q : points_) {
    const Vec2 d = q.position - origin;
    const double d2 = dot(d, d);
    if (d2 <= best2) {
      best2 = d2;
      best = q;
    }
  }
  return best;
}

double ObstacleMemory::free_distance(Vec2 origin, double direction_rad, double range,
                                     double clearance) const {
  std::vector<Vec2> rel;
  const double lim = range + clearance;
  for (const ObstaclePoint& q : points_) {
    const Vec2 r = q.position - origin;
    if (dot(r, r) <= lim * lim) rel.push_back(r);
  }
  return free_distance_among(rel, direction_rad, range, clearance);
}

}  // namespace tbots::navigation
