#pragma once
// Making space inside the target area (paper section 2, GROUND ACCESS): followers sit on a ring around the
// centre; each one turns along the ring away from teammates on the ring that are too close and away from
// teammates still outside that wait at the border, clockwise or counter-clockwise by the sign of the
// angular displacement. The paper applied this only to the first two robots; here every follower does it.
#include <span>

namespace tbots::behaviour {

struct RingConfig {
  double min_separation_rad = 1.25;  ///< two followers on the ring closer than this push apart
  double clear_angle_rad = 1.2;      ///< keep this much angle from a waiting teammate's direction
  double max_step_rad = 0.06;        ///< largest change of the ring angle per cycle
};

/// The next ring angle (radians, wrapped) of a follower at `own_rad`, given the angles of the other
/// followers on the ring and the angles (seen from the centre) of teammates waiting outside.
double ring_angle_step(double own_rad, std::span<const double> followers_rad, std::span<const double> waiting_rad,
                       const RingConfig& config);

}  // namespace tbots::behaviour
