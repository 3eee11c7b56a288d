#include "tbots/behaviour/ground_fixes.hpp"

#include <algorithm>

namespace tbots::behaviour {

void GroundFixes::add_to(std::vector<Vec2>& fixes, Vec2 position, const GroundFixesConfig& config) {
  const auto near = std::find_if(fixes.begin(), fixes.end(),
                                 [&](Vec2 f) { return distance(f, position) < config.merge_distance; });
  if (near != fixes.end()) fixes.erase(near);
  if (fixes.size() >= config.max_fixes) fixes.erase(fixes.begin());
  fixes.push_back(position);
}

void GroundFixes::add(Vec2 position, bool inside) {
  add_to(inside ? inside_ : outside_, position, config_);
}

void GroundFixes::clear() {
  inside_.clear();
  outside_.clear();
}

Vec2 GroundFixes::correct(Vec2 estimate) const {
  const double near_limit = config_.inside_radius - config_.margin;
  const double far_limit = config_.inside_radius + config_.margin;
  Vec2 centre = estimate;
  // Projections onto the rings the fixes allow, in turn: a few rounds settle the usual handful of fixes.
  for (int round = 0; round < 6; ++round) {
    bool moved = false;
    for (const Vec2 q : outside_) {
      const double d = distance(q, centre);
      if (d >= near_limit || d < 1e-9) continue;
      centre = q + (centre - q) * (near_limit / d);
      moved = true;
    }
    for (const Vec2 q : inside_) {
      const double d = distance(q, centre);
      if (d <= far_limit) continue;
      centre = q + (centre - q) * (far_limit / d);
      moved = true;
    }
    if (!moved) break;
  }
  const Vec2 shift = centre - estimate;
  const double length = norm(shift);
  return length <= config_.max_correction ? centre : estimate + shift * (config_.max_correction / length);
}

}  // namespace tbots::behaviour
