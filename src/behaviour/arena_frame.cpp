#include "tbots/behaviour/arena_frame.hpp"

#include <algorithm>

namespace tbots::behaviour {

void Extent::include(Vec2 p) {
  min = {std::min(min.x, p.x), std::min(min.y, p.y)};
  max = {std::max(max.x, p.x), std::max(max.y, p.y)};
}

void Extent::include(const Extent& other) {
  include(other.min);
  include(other.max);
}

ArenaFrame::ArenaFrame(Vec2 size) : size_(size) {}

void ArenaFrame::observe(Vec2 gps_point) {
  if (!extent_) {
    extent_ = Extent{gps_point, gps_point};
  } else {
    extent_->include(gps_point);
  }
}

void ArenaFrame::observe(const Extent& extent) {
  observe(extent.min);
  observe(extent.max);
}

Vec2 ArenaFrame::offset_estimate() const {
  if (!extent_) return {};
  // offset in [max - size, min] per axis; a spread larger than the arena (noise) collapses to its middle.
  const Vec2 lo = extent_->max - size_;
  const Vec2 hi = extent_->min;
  return (lo + hi) / 2.0;
}

Vec2 ArenaFrame::offset_uncertainty() const {
  if (!extent_) return size_;
  const Vec2 spread = extent_->max - extent_->min;
  return {std::max(0.0, (size_.x - spread.x) / 2.0), std::max(0.0, (size_.y - spread.y) / 2.0)};
}

}  // namespace tbots::behaviour
