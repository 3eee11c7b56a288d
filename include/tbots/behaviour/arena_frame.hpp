#pragma once
// Where the lab is in the GPS frame. GPS = lab position + an unknown offset shared by all robots
// (PROTOCOL.md 6.4), so lab-fixed places (the QUEST key points) need that offset. Every point ever known to
// be inside the arena (own positions, obstacle points, teammates' extents) bounds it: for each axis,
// offset in [max_seen - size, min_seen]. The estimate is the middle of that interval; it tightens as the
// team explores, and is exact once two opposite borders have been seen.
#include <optional>

#include "tbots/core/vec2.hpp"

namespace tbots::behaviour {

/// Axis-aligned box in the GPS frame.
struct Extent {
  Vec2 min;
  Vec2 max;
  /// Grows the box to contain p.
  void include(Vec2 p);
  /// Grows the box to contain other.
  void include(const Extent& other);
  bool operator==(const Extent&) const = default;
};

class ArenaFrame {
 public:
  /// size: the arena's width and height (lab units, 28 x 14 in every contest maze).
  explicit ArenaFrame(Vec2 size);

  /// A point known to lie inside the arena (GPS frame).
  void observe(Vec2 gps_point);
  /// A teammate's extent (from its team message).
  void observe(const Extent& extent);

  /// Everything seen so far; nullopt before the first observation.
  [[nodiscard]] const std::optional<Extent>& extent() const { return extent_; }
  /// Estimated offset (GPS - lab); the middle of the feasible interval per axis.
  [[nodiscard]] Vec2 offset_estimate() const;
  /// Half-width of the feasible interval per axis (0 = exact).
  [[nodiscard]] Vec2 offset_uncertainty() const;
  /// Lab point -> GPS frame with the current estimate.
  [[nodiscard]] Vec2 to_gps(Vec2 lab_point) const { return lab_point + offset_estimate(); }
  /// GPS point -> lab frame with the current estimate.
  [[nodiscard]] Vec2 to_lab(Vec2 gps_point) const { return gps_point - offset_estimate(); }
  [[nodiscard]] Vec2 size() const { return size_; }

 private:
  Vec2 size_;
  std::optional<Extent> extent_;
};

}  // namespace tbots::behaviour
