#include "tbots/behaviour/ring.hpp"

#include <algorithm>
#include <cmath>

#include "tbots/core/angles.hpp"

namespace tbots::behaviour {
namespace {

// Push away from `other` if closer than `keep`: positive = counter-clockwise. An exact tie turns
// counter-clockwise so that two robots never wait for each other.
double push(double own, double other, double keep) {
  const double delta = wrap_pi(own - other);
  const double gap = keep - std::abs(delta);
  if (gap <= 0.0) return 0.0;
  return delta >= 0.0 ? gap : -gap;
}

}  // namespace

double ring_angle_step(double own_rad, std::span<const double> followers_rad, std::span<const double> waiting_rad,
                       const RingConfig& config) {
  double shift = 0.0;
  for (const double a : followers_rad) shift += 0.5 * push(own_rad, a, config.min_separation_rad);
  // Waiting teammates weigh more: the team is not complete until they are in.
  for (const double a : waiting_rad) shift += push(own_rad, a, config.clear_angle_rad);
  shift = std::clamp(shift, -config.max_step_rad, config.max_step_rad);
  return wrap_pi(own_rad + shift);
}

double keep_spot_near(double spot_rad, double actual_rad, double max_lead_rad) {
  const double lead = wrap_pi(spot_rad - actual_rad);
  if (std::abs(lead) <= max_lead_rad) return spot_rad;
  return wrap_pi(actual_rad + std::copysign(max_lead_rad, lead));
}

}  // namespace tbots::behaviour
