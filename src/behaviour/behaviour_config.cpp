#include "tbots/behaviour/behaviour_config.hpp"

#include <string>

namespace tbots::behaviour {

Status BehaviourConfig::validate() const {
  if (arena_size.x <= 0.0 || arena_size.y <= 0.0) return Error{"arena_size", "must be positive"};
  if (quest_sequence.empty()) return Error{"quest_sequence", "must not be empty"};
  for (const int k : quest_sequence) {
    if (k < 1 || k > 6) return Error{"quest_sequence", "key point " + std::to_string(k) + " not in 1..6"};
  }
  for (const int i : quest_start_index) {
    if (i < 0) return Error{"quest_start_index", "must be >= 0"};
  }
  for (const Vec2 p : key_points) {
    if (p.x < 0.0 || p.x > 1.0 || p.y < 0.0 || p.y > 1.0) return Error{"key_point", "fractions must be in [0, 1]"};
  }
  if (!(key_point_explore >= 0.0)) return Error{"key_point_explore", "must be >= 0"};
  if (!(key_point_covered >= 0.0 && key_point_covered <= 100.0)) {
    return Error{"key_point_covered", "must be in [0, 100]"};
  }
  if (!(key_point_explore_late >= 0.0)) return Error{"key_point_explore_late", "must be >= 0"};
  if (!(border_hint_run >= 0.0)) return Error{"border_hint_run", "must be >= 0"};
  if (!(border_hint_single_run >= 0.0)) return Error{"border_hint_single_run", "must be >= 0"};
  if (!(border_hint_span >= 0.0)) return Error{"border_hint_span", "must be >= 0"};
  if (!(border_hint_span_reach >= 0.0)) return Error{"border_hint_span_reach", "must be >= 0"};
  if (key_point_explore_late_after < 0) return Error{"key_point_explore_late_after", "must be >= 0"};
  const double positives[] = {key_point_reached, start_speed, beacon_goal_distance, beacon_range, target_radius,
                              ring_radius, hold_tolerance, access_speed, visit_max_centre_distance,
                              space_clear_angle_rad, blocked_distance};
  for (const double v : positives) {
    if (!(v > 0.0)) return Error{"behaviour", "distances, speeds and angles must be > 0"};
  }
  if (key_point_timeout <= 0 || key_point_follow_limit <= 0 || key_point_unreachable_cycles < 0 ||
      key_point_jam_cycles < 0 ||
      rim_blocked_cycles < 0 || messenger_wait_cycles < 0 || messenger_max_cycles < 1 ||
      beacon_lost_timeout <= 0 || fallback_cooldown < 0 || slow_start_cycles < 0 ||
      start_stagger_cycles < 0 || visit_ground_streak < 1 || ground_report_fresh < 1 || absent_teammate_cycles < 0) {
    return Error{"behaviour", "cycle counts out of range"};
  }
  if (ring_radius + 0.5 > target_radius) return Error{"ring_radius", "must leave the body inside the target"};
  return ok_status();
}

}  // namespace tbots::behaviour
