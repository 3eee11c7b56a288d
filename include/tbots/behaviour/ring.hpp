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
  double max_lead_rad = 0.4;         ///< how far the spot may run ahead of the robot's own angle
};

/// The next ring angle (radians, wrapped) of a follower at `own_rad`, given the angles of the other
/// followers on the ring and the angles (seen from the centre) of teammates waiting outside.
double ring_angle_step(double own_rad, std::span<const double> followers_rad, std::span<const double> waiting_rad,
                       const RingConfig& config);

/// The spot angle brought back to within max_lead_rad of the robot's actual angle round the centre. A
/// follower blocked on its way (by the leader, by a teammate) must not let its spot run on round the ring:
/// the straight line to a spot far round the ring crosses the centre, where the leader stands.
double keep_spot_near(double spot_rad, double actual_rad, double max_lead_rad);

}  // namespace tbots::behaviour
